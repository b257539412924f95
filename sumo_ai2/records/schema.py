"""What the analysis hands to the report writers: the one place where output records are defined.

The analysis loop fills these records; the writers in :mod:`sumo_ai2.report` turn them into files:

- :class:`ConflictEvent` (one merged host-ambient encounter) -> ``ssm.xml``, ``conflicts.parquet/csv``;
- HF-TTC arrays per analysis step -> ``hfttc.parquet`` (:data:`HFTTC_COLUMNS`);
- per-vehicle step arrays -> ``network.parquet`` (:class:`~sumo_ai2.report.network_stats.NetworkStats`);
- :class:`RunSummary` -> ``summary.json``; :class:`CriticalPairSnapshot` -> the paper plots in ``report.html``.

Units are SI (m, s, m/s, m/s^2, rad) except where a name says ``_deg``. Undefined values are ``None`` or NaN
(written ``NA`` in XML and CSV, as SUMO does). "No collision within the horizon" is ``inf`` (HF-ITTC 0).
"""

from __future__ import annotations

import dataclasses
import enum
import math
from collections.abc import Mapping, Sequence

import numpy as np

#: Parquet file-level metadata key and values naming each file's format.
FORMAT_KEY = "sumo_ai2_format"
HFTTC_FORMAT = "hfttc/1"
CONFLICTS_FORMAT = "conflicts/1"
NETWORK_FORMAT = "network/1"


class ConflictType(str, enum.Enum):
    """SSAM conflict type by conflict angle (see :func:`sumo_ai2.report.tables.ssam_conflict_type`)."""

    REAR_END = "rear-end"
    LANE_CHANGE = "lane-change"
    CROSSING = "crossing"


class Criterion(str, enum.Enum):
    """Which conflict definition flagged an encounter (:attr:`ConflictEvent.criterion`; its value is what the
    tables and ``ssm.xml`` write)."""

    HFTTC = "hfttc"  # P(conflict) above the level at some analysis step
    CLASSIC = "classic"  # only SUMO's device rule (lane TTC, DRAC or PET past its threshold)
    BOTH = "both"

    @classmethod
    def of(cls, hf: bool, classic: bool) -> "Criterion":
        """The criterion of an encounter flagged by the HF-TTC rule (``hf``) and/or the classic one."""
        return cls.BOTH if hf and classic else cls.CLASSIC if classic else cls.HFTTC


HF_SET = (Criterion.HFTTC.value, Criterion.BOTH.value)
"""Criteria of the HF-TTC conflict set."""
CLASSIC_SET = (Criterion.CLASSIC.value, Criterion.BOTH.value)
"""Criteria of the classic conflict set (SUMO's device rule)."""


class EncounterType(enum.IntEnum):
    """SUMO SSM device encounter codes (the ``type`` attribute of ``minTTC``/``maxDRAC``/``PET``)."""

    NOCONFLICT_AHEAD = 0
    FOLLOWING_FOLLOWER = 2
    FOLLOWING_LEADER = 3
    ON_ADJACENT_LANES = 4
    MERGING_LEADER = 6
    MERGING_FOLLOWER = 7
    MERGING_ADJACENT = 8
    CROSSING_LEADER = 10
    CROSSING_FOLLOWER = 11
    EGO_LEFT_CONFLICT_AREA = 14
    FOE_LEFT_CONFLICT_AREA = 15
    BOTH_LEFT_CONFLICT_AREA = 17
    FOLLOWING_PASSED = 18
    MERGING_PASSED = 19
    ONCOMING = 20
    COLLISION = 111


def _defined(x: float | None) -> bool:
    return x is not None and not (isinstance(x, float) and math.isnan(x))


@dataclasses.dataclass(frozen=True)
class MeasurePoint:
    """One extreme of a measure during an encounter, as SUMO's ``<minTTC .../>`` element.

    Attributes:
        time_s: simulation time of the extreme [s]; None if the measure never became defined.
        x_m, y_m: position of the ego's geometric centre at that time [m].
        z_m: elevation [m]; None for a 2-D position (written ``x,y``).
        type_code: SUMO encounter type (:class:`EncounterType`) at that time.
        value: the measure (TTC and PET in s, DRAC in m/s^2); None/NaN = undefined (``NA``).
        speed_mps: ego speed at that time [m/s].
    """

    time_s: float | None = None
    x_m: float | None = None
    y_m: float | None = None
    z_m: float | None = None
    type_code: int | None = None
    value: float | None = None
    speed_mps: float | None = None

    @property
    def defined(self) -> bool:
        """True when the measure has a value (else SUMO writes all attributes as ``NA``)."""
        return _defined(self.value) and _defined(self.time_s)


#: A measure that never became defined.
NA_POINT = MeasurePoint()


@dataclasses.dataclass(frozen=True)
class BehaviourDistribution:
    """The HF-TTC distribution of one host behaviour at one time: ``M`` ambient modes.

    Attributes:
        behaviour: host behaviour name (e.g. ``"last-step"``, ``"average"``, ``"self-prediction"``).
        time_s: analysis time the distribution belongs to [s].
        hfttc_s: (M,) HF-TTC per ambient mode [s]; ``inf`` = no collision within the horizon.
        probability: (M,) mode probabilities (sum 1).
    """

    behaviour: str
    time_s: float
    hfttc_s: np.ndarray
    probability: np.ndarray

    def __post_init__(self) -> None:
        h = np.asarray(self.hfttc_s, dtype=float).reshape(-1)
        p = np.asarray(self.probability, dtype=float).reshape(-1)
        if h.shape != p.shape:
            raise ValueError(f"hfttc_s {h.shape} and probability {p.shape} differ in shape")
        object.__setattr__(self, "hfttc_s", h)
        object.__setattr__(self, "probability", p)

    @property
    def p_conflict(self) -> float:
        """P(conflict within the horizon) = sum of p_m over modes with a finite HF-TTC."""
        return float(self.probability[np.isfinite(self.hfttc_s)].sum())


@dataclasses.dataclass(frozen=True)
class ConflictEvent:
    """One merged encounter between an ego (host) and a foe (ambient) vehicle.

    The first block mirrors SUMO's ``<conflict>``; the second holds SSAM's per-conflict measures; the third
    is ours. "First" and "last" refer to the first and last analysis step of the encounter.

    Attributes:
        begin_s, end_s: first and last time of the encounter [s].
        ego, foe: vehicle ids (host, ambient).
        min_ttc: minimum lane TTC below the TTC threshold, every 0.1 s (SUMO ``minTTC``: follower to its leader
            along the lanes; SSAM ``tMinTTC``/``TTC``).
        max_drac: maximum DRAC above its threshold (SUMO ``maxDRAC``) [m/s^2].
        pet: measured post-encroachment time below its threshold (SUMO ``PET``) [s].
        min_ttc_2d: minimum constant-velocity 2-D TTC of the oriented boxes below the TTC threshold (ours,
            ``minTTC2D``; it does not flag a conflict by itself).
        max_speed_mps: SSAM MaxS, the larger of both vehicles' maximum speeds during the encounter [m/s].
        delta_speed_mps: SSAM DeltaS, magnitude of the velocity difference at tMinTTC [m/s].
        initial_decel_mps2: SSAM DR, the ego's deceleration at the first step it braked (>= 0) [m/s^2].
        max_decel_mps2: SSAM MaxD, the ego's maximum deceleration during the encounter (>= 0) [m/s^2].
        max_delta_v_mps: SSAM MaxDeltaV, the larger vehicle's speed change in a hypothetical inelastic
            collision at tMinTTC [m/s].
        conflict_angle_deg: angle between both headings at tMinTTC, in [0, 180] [deg].
        conflict_type: SSAM class (:class:`ConflictType` value) from the lanes and headings at tMinTTC
            (:func:`sumo_ai2.analysis.events.conflict_type`); "" when unknown.
        first_xy_m, last_xy_m: ego centre at ``begin_s`` and ``end_s`` (SSAM FirstX/Y, LastX/Y) [m].
        edge, lane: SUMO edge and lane of the ego at tMinTTC.
        lane_pos_m: ego position along that lane at tMinTTC [m].
        z_m: ego elevation at tMinTTC [m].
        min_hfttc_s: behaviour -> smallest mode HF-TTC over all steps of the encounter [s]
            (``inf`` = no mode collides within the horizon).
        max_p_conflict: maximum over the encounter of the conflict rule's P(conflict) (the mean over behaviours
            of P(HF-TTC <= threshold), :mod:`sumo_ai2.analysis.rule`).
        distributions: HF-TTC distributions per behaviour at the encounter's most critical step.
        criterion: which conflict definition flagged the encounter: ``"hfttc"`` (P(conflict) above the level
            at some analysis step), ``"classic"`` (only SUMO's device rule: lane TTC, DRAC or PET past its
            threshold at some 0.1 s step) or ``"both"``. The HF-TTC conflict set is ``hfttc`` + ``both``; the
            classic set ``classic`` + ``both``.
    """

    begin_s: float
    end_s: float
    ego: str
    foe: str
    min_ttc: MeasurePoint = NA_POINT
    max_drac: MeasurePoint = NA_POINT
    pet: MeasurePoint = NA_POINT
    min_ttc_2d: MeasurePoint = NA_POINT
    max_speed_mps: float = math.nan
    delta_speed_mps: float = math.nan
    initial_decel_mps2: float = math.nan
    max_decel_mps2: float = math.nan
    max_delta_v_mps: float = math.nan
    conflict_angle_deg: float = math.nan
    conflict_type: str = ""
    first_xy_m: tuple[float, float] = (math.nan, math.nan)
    last_xy_m: tuple[float, float] = (math.nan, math.nan)
    edge: str = ""
    lane: str = ""
    lane_pos_m: float = math.nan
    z_m: float = math.nan
    min_hfttc_s: Mapping[str, float] = dataclasses.field(default_factory=dict)
    max_p_conflict: float = math.nan
    distributions: Sequence[BehaviourDistribution] = ()
    criterion: str = Criterion.HFTTC.value


#: hfttc.parquet: one row per (analysis time, host, ambient, behaviour, mode). Column -> Arrow type name.
HFTTC_COLUMNS: dict[str, str] = {
    "time_s": "float64",
    "host": "string",
    "ambient": "string",
    "behaviour": "string",
    "mode": "int16",
    "probability": "float64",
    "hfttc_s": "float64",
    "hfittc_per_s": "float64",
}


@dataclasses.dataclass(frozen=True)
class RunSummary:
    """Contents of ``summary.json``.

    Attributes:
        scenario: scenario name (or the SUMO configuration file).
        seed: random seed of the run.
        versions: package -> version string (see :func:`sumo_ai2.report.summary.collect_versions`).
        simulated_s: simulated time so far [s].
        wall_s: wall-clock time so far [s].
        vehicles: distinct vehicles seen.
        analysis_steps: analysis steps done.
        conflicts: conflict events written.
        complete: True only when the run finished and every output file was closed.
        started_utc: ISO-8601 UTC start time.
        extra: anything else worth recording (options, paths); must be JSON-serialisable.
    """

    scenario: str
    seed: int
    versions: Mapping[str, str] = dataclasses.field(default_factory=dict)
    simulated_s: float = 0.0
    wall_s: float = 0.0
    vehicles: int = 0
    analysis_steps: int = 0
    conflicts: int = 0
    complete: bool = False
    started_utc: str = ""
    extra: Mapping[str, object] = dataclasses.field(default_factory=dict)


def _shape(name: str, a: np.ndarray, expected: tuple[int | None, ...]) -> None:
    if a.ndim != len(expected) or any(e is not None and s != e for s, e in zip(a.shape, expected)):
        want = "(" + ", ".join("?" if e is None else str(e) for e in expected) + ")"
        raise ValueError(f"{name} has shape {a.shape}, expected {want}")


@dataclasses.dataclass(frozen=True)
class CriticalPairSnapshot:
    """Everything the paper's pair plots need, for one host-ambient pair at one analysis time.

    Shapes: Th history steps, T future steps, B host behaviours, M ambient modes, K other vehicles,
    N vehicles and E hyperedges of the incidence matrix. Positions are geometric centres [m].

    Attributes:
        time_s: analysis time [s].
        host_id, ambient_id: vehicle ids.
        behaviours: (B,) host behaviour names.
        host_history_xy_m: (Th, 2) host history, oldest first, last row = now.
        host_plans_xy_m: (B, T, 2) host RK4 plan per behaviour.
        ambient_history_xy_m: (Th, 2) ambient history.
        ambient_modes_xy_m: (B, M, T, 2) ambient predicted modes given each host plan.
        probability: (B, M) mode probabilities (each row sums to 1).
        hfttc_s: (B, M) HF-TTC per behaviour and mode [s]; ``inf`` = no collision.
        ambient_future_xy_m: (T, 2) true ambient future when known (replay), else None.
        others_xy_m: (K, 2) current positions of other vehicles in the scene.
        others_ids: (K,) their ids.
        incidence: (N, E) bool hypergraph incidence matrix (row = vehicle, column = hyperedge).
        incidence_ids: (N,) vehicle ids of the incidence rows.
    """

    time_s: float
    host_id: str
    ambient_id: str
    behaviours: tuple[str, ...]
    host_history_xy_m: np.ndarray
    host_plans_xy_m: np.ndarray
    ambient_history_xy_m: np.ndarray
    ambient_modes_xy_m: np.ndarray
    probability: np.ndarray
    hfttc_s: np.ndarray
    ambient_future_xy_m: np.ndarray | None = None
    others_xy_m: np.ndarray = dataclasses.field(default_factory=lambda: np.zeros((0, 2)))
    others_ids: tuple[str, ...] = ()
    incidence: np.ndarray = dataclasses.field(default_factory=lambda: np.zeros((0, 0), dtype=bool))
    incidence_ids: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        b = len(self.behaviours)
        arrays = {
            "host_history_xy_m": (None, 2),
            "host_plans_xy_m": (b, None, 2),
            "ambient_history_xy_m": (None, 2),
            "ambient_modes_xy_m": (b, None, None, 2),
            "probability": (b, None),
            "hfttc_s": (b, None),
            "others_xy_m": (None, 2),
        }
        for name, expected in arrays.items():
            a = np.asarray(getattr(self, name), dtype=float)
            _shape(name, a, expected)
            object.__setattr__(self, name, a)
        m = self.ambient_modes_xy_m.shape[1]
        _shape("probability", self.probability, (b, m))
        _shape("hfttc_s", self.hfttc_s, (b, m))
        if self.ambient_future_xy_m is not None:
            fut = np.asarray(self.ambient_future_xy_m, dtype=float)
            _shape("ambient_future_xy_m", fut, (None, 2))
            object.__setattr__(self, "ambient_future_xy_m", fut)
        inc = np.asarray(self.incidence, dtype=bool)
        _shape("incidence", inc, (len(self.incidence_ids), None))
        object.__setattr__(self, "incidence", inc)
        if len(self.others_ids) not in (0, self.others_xy_m.shape[0]):
            raise ValueError(f"others_ids has {len(self.others_ids)} ids for {self.others_xy_m.shape[0]} rows")

    @property
    def num_modes(self) -> int:
        """M, the number of ambient modes."""
        return int(self.probability.shape[1])
