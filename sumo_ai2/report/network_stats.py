"""``network.parquet``: per edge, lane and time bin exposure and conflict counts, accumulated as the run goes.

Per analysis step the loop hands over arrays over the N vehicles on the network (:meth:`NetworkStats.add_step`);
closed conflict events are added as they are merged (:meth:`NetworkStats.add_conflicts`). Memory is bounded
by the number of (edge, lane, bin) keys: a set of vehicle ids is kept only for bins still open (time bins end
as simulated time passes them).

Exposure measures (Minderhoud & Bovy 2001), summed over vehicles i and steps t of length dt::

    TET = sum_i sum_t 1[0 <= TTC_i(t) <= TTC*] dt                      [s]
    TIT = sum_i sum_t 1[0 <= TTC_i(t) <= TTC*] (TTC* - TTC_i(t)) dt    [s^2]
    expected TET = sum_i sum_t P(0 <= HF-TTC_i(t) <= TTC*) dt          [s]
    distance     = sum_i sum_t v_i(t) dt                                  [m] (``vehicle_metres``)


where the probability comes from the HF-TTC distribution: P = sum_m p_m 1[HF-TTC_m <= TTC*]. The sums
use :mod:`sumo_ai2.safety.exposure`, each vehicle-step being a one-sample series.
"""

from __future__ import annotations

import dataclasses
import math
from collections import defaultdict
from collections.abc import Iterable, Sequence

import numpy as np
import pandas as pd

from sumo_ai2.records.schema import ConflictEvent, ConflictType
from sumo_ai2.safety import exposure
from sumo_ai2.records.ssam import SEVERITY_TTC_S, event_conflict_type

#: Column per conflict type.
TYPE_COLUMNS = {t.value: "conflicts_" + t.value.replace("-", "_") for t in ConflictType}


def severity_column(threshold_s: float) -> str:
    """Column name of the count of conflicts with minimum TTC <= ``threshold_s``."""
    return f"conflicts_ttc_le_{threshold_s:g}s"


@dataclasses.dataclass(frozen=True)
class NetworkStatsConfig:
    """How network statistics are binned.

    Attributes:
        bin_s: length of a time bin [s]; bin k covers [k * bin_s, (k + 1) * bin_s).
        ttc_star_s: TTC* of TET and TIT [s] (default 3 s, the SUMO SSM device's TTC threshold).
        severity_ttc_s: thresholds of the cumulative severity counts [s] (SSAM: 0.5, 1.0, 1.5 s).
    """

    bin_s: float = 300.0
    ttc_star_s: float = 3.0
    severity_ttc_s: tuple[float, ...] = SEVERITY_TTC_S

    def __post_init__(self) -> None:
        if not self.bin_s > 0 or not self.ttc_star_s > 0:
            raise ValueError("bin_s and ttc_star_s must be positive")


_SUMS = ("vehicle_seconds", "vehicle_metres", "tet_s", "tit_s2", "expected_tet_s")


def _zero_sums() -> np.ndarray:  # module functions, not lambdas: an accumulator pickles (a window's, to merge)
    return np.zeros(len(_SUMS))


def _counts() -> defaultdict:
    return defaultdict(int)


class NetworkStats:
    """Streaming accumulator of :mod:`network.parquet <sumo_ai2.report.network_stats>` rows.

    ``keep_open``: keep every bin's vehicle ids (no bin is closed), so that accumulators of parts of a run (its
    time windows) can be merged exactly (:meth:`merge`: a bin cut by a window's edge counts each vehicle once).
    """

    def __init__(self, config: NetworkStatsConfig = NetworkStatsConfig(), keep_open: bool = False):
        self.config = config
        self.keep_open = keep_open
        self._sums: dict[tuple[str, str, int], np.ndarray] = defaultdict(_zero_sums)
        self._conflicts: dict[tuple[str, str, int], dict[str, int]] = defaultdict(_counts)
        self._open: dict[tuple[str, str, int], set[str]] = defaultdict(set)
        self._open_bin: dict[int, set[str]] = defaultdict(set)
        self._vehicles: dict[tuple[str, str, int], int] = {}
        self._bin_vehicles: dict[int, int] = {}
        self._current_bin = -1

    def _bin(self, time_s: float) -> int:
        return int(math.floor(time_s / self.config.bin_s))

    def _close_bins_before(self, b: int) -> None:
        for key in [k for k in self._open if k[2] < b]:
            self._vehicles[key] = len(self._open.pop(key))
        for k in [k for k in self._open_bin if k < b]:
            self._bin_vehicles[k] = len(self._open_bin.pop(k))

    def add_step(
        self,
        time_s: float,
        dt_s: float,
        vehicle_ids: Sequence[str],
        edge: Sequence[str],
        lane: Sequence[str],
        ttc_s: np.ndarray,
        p_exposed: np.ndarray | None = None,
        speed_mps: np.ndarray | None = None,
    ) -> None:
        """Add one analysis step.

        Args:
            time_s: simulation time of the step [s] (non-decreasing over calls).
            dt_s: time this step stands for (the analysis interval) [s].
            vehicle_ids, edge, lane: (N,) per vehicle.
            ttc_s: (N,) each vehicle's TTC to its leader [s]; NaN or inf when undefined.
            p_exposed: (N,) P(0 <= HF-TTC <= TTC*) per vehicle (NaN = none); None = no distributions.
            speed_mps: (N,) speeds [m/s] for the distance travelled; None = unknown (``vehicle_metres`` NaN).
        """
        b = self._bin(time_s)
        if b < self._current_bin:
            raise ValueError(f"time {time_s} s falls in bin {b}, which is already closed")
        if b > self._current_bin:
            if not self.keep_open:
                self._close_bins_before(b)
            self._current_bin = b
        ids = np.asarray(vehicle_ids, dtype=object)
        lanes = np.asarray(lane, dtype=object)
        edges = np.asarray(edge, dtype=object)
        ttc = np.asarray(ttc_s, dtype=float)
        n = ids.shape[0]
        if not (lanes.shape == edges.shape == ttc.shape == (n,)):
            raise ValueError(f"vehicle_ids, edge, lane and ttc_s must all have shape ({n},)")
        p = np.zeros(n) if p_exposed is None else np.nan_to_num(np.asarray(p_exposed, dtype=float), nan=0.0)
        v = np.full(n, np.nan) if speed_mps is None else np.asarray(speed_mps, dtype=float)
        star = self.config.ttc_star_s
        per_vehicle = ttc[:, None]  # (N, 1): each vehicle-step is a one-sample series
        contrib = np.stack([
            np.full(n, dt_s),
            v * dt_s,
            exposure.tet(per_vehicle, dt_s, star),
            exposure.tit(per_vehicle, dt_s, star),
            exposure.expected_tet(p[:, None], dt_s),
        ], axis=1)  # (N, 5)
        uniq, first, inverse = np.unique(lanes.astype(str), return_index=True, return_inverse=True)
        sums = np.zeros((uniq.size, len(_SUMS)))
        np.add.at(sums, inverse, contrib)
        order = np.argsort(inverse, kind="stable")
        splits = np.split(ids[order], np.cumsum(np.bincount(inverse, minlength=uniq.size))[:-1])
        for k in range(uniq.size):
            key = (str(edges[first[k]]), str(uniq[k]), b)
            self._sums[key] += sums[k]
            self._open[key].update(splits[k])
        self._open_bin[b].update(ids)

    def merge(self, other: NetworkStats) -> None:
        """Add the exposure of ``other``, an accumulator of another part of the same run made with
        ``keep_open`` (its conflicts are not taken: count the merged events with :meth:`add_conflicts`)."""
        if not other.keep_open or other._vehicles or other.config != self.config:
            raise ValueError("merge needs an accumulator with the same bins made with keep_open=True")
        for key, sums in other._sums.items():
            self._sums[key] += sums
        for key, ids in other._open.items():
            self._open[key].update(ids)
        for b, ids in other._open_bin.items():
            self._open_bin[b].update(ids)
        self._current_bin = max(self._current_bin, other._current_bin)

    def add_conflicts(self, events: Iterable[ConflictEvent]) -> None:
        """Count conflict events in the (edge, lane, bin) of their minimum TTC (of ``begin_s`` if undefined)."""
        for e in events:
            t = e.min_ttc.time_s if e.min_ttc.defined else e.begin_s
            counts = self._conflicts[(e.edge, e.lane, self._bin(t))]
            counts["conflicts"] += 1
            kind = event_conflict_type(e)
            if kind is not None:
                counts[TYPE_COLUMNS[kind]] += 1
            ttc = e.min_ttc.value if e.min_ttc.defined else math.inf
            for x in self.config.severity_ttc_s:
                counts[severity_column(x)] += int(ttc <= x)

    def _count_columns(self) -> list[str]:
        return ["conflicts", *TYPE_COLUMNS.values(), *map(severity_column, self.config.severity_ttc_s)]

    def to_frame(self) -> pd.DataFrame:
        """One row per (edge, lane, bin), sorted by bin, edge, lane.

        Columns: ``edge, lane, bin, t_begin_s, t_end_s, vehicles`` (distinct vehicles), ``vehicle_seconds``,
        ``conflicts``, ``conflicts_<type>``, ``conflicts_ttc_le_<x>s``, ``tet_s``, ``tit_s2``, ``expected_tet_s``.
        """
        keys = sorted(set(self._sums) | set(self._conflicts), key=lambda k: (k[2], k[0], k[1]))
        counts = self._count_columns()
        rows = []
        for key in keys:
            sums = self._sums.get(key, np.zeros(len(_SUMS)))
            seen = self._vehicles.get(key, len(self._open.get(key, ())))
            c = self._conflicts.get(key, {})
            rows.append((*key, seen, *sums, *(c.get(name, 0) for name in counts)))
        frame = pd.DataFrame(rows, columns=["edge", "lane", "bin", "vehicles", *_SUMS, *counts])
        frame.insert(3, "t_begin_s", frame["bin"] * self.config.bin_s)
        frame.insert(4, "t_end_s", (frame["bin"] + 1) * self.config.bin_s)
        types = {"edge": "string", "lane": "string", "bin": "int64", "vehicles": "int64",
                 **{c: "int64" for c in counts}, **{s: "float64" for s in _SUMS}}
        return frame.astype(types)[["edge", "lane", "bin", "t_begin_s", "t_end_s", "vehicles", "vehicle_seconds",
                                     "vehicle_metres", *counts, "tet_s", "tit_s2", "expected_tet_s"]]

    def timeline_frame(self) -> pd.DataFrame:
        """Network-wide per bin: ``bin, t_begin_s, vehicles`` (distinct over the network) and summed columns."""
        per_lane = self.to_frame()
        sums = per_lane.drop(columns=["edge", "lane", "t_begin_s", "t_end_s", "vehicles"]).groupby("bin").sum()
        bins = sorted(set(sums.index) | set(self._bin_vehicles) | set(self._open_bin))
        frame = sums.reindex(bins, fill_value=0)
        seen = {**self._bin_vehicles, **{k: len(v) for k, v in self._open_bin.items()}}
        frame.insert(0, "vehicles", [seen.get(b, 0) for b in bins])
        frame.insert(0, "t_begin_s", np.asarray(bins, dtype=float) * self.config.bin_s)
        return frame.reset_index().rename(columns={"index": "bin"})
