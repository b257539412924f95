"""Comparing two designs (alternatives) from their run folders, as SSAM's t-test does, plus conflict rates.

SSAM compares two alternatives measure by measure: the mean of each surrogate measure over all conflicts of
alternative A against that of alternative B, with a two-sample t-test at a 95 % level. :func:`measure_tests`
does that for SSAM's seven measures, ``max_p_conflict`` and every ``min_hfttc_s_<behaviour>`` column both sides
have. Our choices where SSAM is silent or differs:

- **Welch's unequal-variance test** (two designs rarely give conflicts of equal spread), and the difference
  is **B minus A** (A the base design, B the alternative): a negative TTC difference means B's conflicts are
  more severe. Only finite values count (an HF-TTC of ``inf`` means no collision within the horizon).
- The conflicts of all runs (replications) of a side are pooled, as SSAM pools the trajectory files it is given.
- Our conflicts are HF-TTC encounters, so their classic minimum TTC can be large (a follower barely closing in
  has a TTC of minutes) and dominate the TTC mean. ``max_ttc_s`` keeps only the conflicts with TTC <= that
  value, SSAM's own conflict definition (1.5 s by default there); the rate table always counts every conflict.

A design changes the traffic as well as its conflicts, so :func:`rate_tests` also compares conflict counts
per vehicle-hour of exposure (``vehicle_seconds`` of ``network.parquet``; the counts by type and by TTC
severity are its ``conflicts*`` columns) and TET / TIT per vehicle-hour:

- pooled over the runs of each side, counts by the exact test of two Poisson rates
  (:func:`sumo_ai2.stats.poisson_rates`; ratio = rate B / rate A);
- with two or more runs on each side, also Welch's test of the per-run rates (``p_runs``), which does not
  assume that conflicts are independent events: with several replications, read that one.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from sumo_ai2.report.tables import MIN_HFTTC_PREFIX, SSAM_MEASURES
from sumo_ai2.stats import poisson_rates, ratio, welch

#: ``network.parquet`` columns summed per run and compared as rates per vehicle-hour (counts first).
RATE_COUNTS = ("conflicts", "conflicts_rear_end", "conflicts_lane_change", "conflicts_crossing")
RATE_SUMS = ("tet_s", "tit_s2", "expected_tet_s")


def _measures(a: pd.DataFrame, b: pd.DataFrame) -> list[str]:
    """SSAM's measures, then the HF-TTC columns of either side (a run without conflicts has none)."""
    hf = [c for c in [*a.columns, *b.columns] if c.startswith(MIN_HFTTC_PREFIX)]
    return [*SSAM_MEASURES, "max_p_conflict", *dict.fromkeys(hf)]


def _finite(frame: pd.DataFrame, name: str) -> np.ndarray:
    v = frame[name].to_numpy(dtype=float, na_value=np.nan) if name in frame else np.zeros(0)
    return v[np.isfinite(v)]


def measure_tests(a: pd.DataFrame, b: pd.DataFrame, level: float = 0.95,
                  max_ttc_s: float | None = None) -> pd.DataFrame:
    """Conflict tables of design A and design B (``conflicts.parquet`` rows, runs pooled) -> one row per measure.

    With ``max_ttc_s`` only the conflicts with a defined TTC <= ``max_ttc_s`` [s] take part (SSAM's definition).

    Columns: ``n_a, mean_a, variance_a, n_b, mean_b, variance_b`` (finite values; variance with ddof 1),
    ``difference`` (mean B - mean A, in the measure's unit), ``low, high`` (its ``level`` Welch interval),
    ``t, dof, p`` and ``significant`` (p < 1 - level). NaN where a side has fewer than two values.
    """
    if max_ttc_s is not None:
        a, b = (f[f["TTC"].to_numpy(dtype=float, na_value=np.nan) <= max_ttc_s] for f in (a, b))
    rows = {}
    for name in _measures(a, b):
        va, vb = _finite(a, name), _finite(b, name)
        w = welch(vb, va, level)
        rows[name] = {
            "n_a": va.size, "mean_a": va.mean() if va.size else np.nan,
            "variance_a": va.var(ddof=1) if va.size > 1 else np.nan,
            "n_b": vb.size, "mean_b": vb.mean() if vb.size else np.nan,
            "variance_b": vb.var(ddof=1) if vb.size > 1 else np.nan,
            "difference": w["diff"], "low": w["low"], "high": w["high"], "t": w["t"], "dof": w["dof"],
            "p": w["p"], "significant": bool(w["p"] < 1 - level),
        }
    frame = pd.DataFrame.from_dict(rows, orient="index")
    frame.index.name = "measure"
    return frame


def run_totals(network: pd.DataFrame) -> dict[str, float]:
    """One run's ``network.parquet`` -> {"vehicle_hours", each count and sum column} summed over the network.

    The severity columns (``conflicts_ttc_le_<x>s``) are included as the run has them, in its order.
    """
    counts = [*RATE_COUNTS, *(c for c in network.columns if c.startswith("conflicts_ttc_le_"))]
    out = {"vehicle_hours": float(network["vehicle_seconds"].sum()) / 3600.0}
    out.update({c: float(network[c].sum()) for c in [*counts, *RATE_SUMS] if c in network})
    return out


def rate_tests(runs_a: Sequence[dict[str, float]], runs_b: Sequence[dict[str, float]],
               level: float = 0.95) -> pd.DataFrame:
    """Per-run totals (:func:`run_totals`) of design A and design B -> one row per quantity, per vehicle-hour.

    Columns: ``total_a, total_b`` (summed over the runs), ``rate_a, rate_b`` (per vehicle-hour, pooled),
    ``ratio`` (rate B / rate A) with ``low, high, p`` from the exact Poisson test (counts only; NaN for TET
    and TIT), and ``p_runs``, Welch's p over the per-run rates (NaN with fewer than two runs a side).
    """
    hours_a = sum(r["vehicle_hours"] for r in runs_a)
    hours_b = sum(r["vehicle_hours"] for r in runs_b)
    names = [k for k in runs_a[0] if k != "vehicle_hours" and all(k in r for r in [*runs_a, *runs_b])]
    rows = {}
    for name in names:
        tot_a = sum(r[name] for r in runs_a)
        tot_b = sum(r[name] for r in runs_b)
        per_a = [r[name] / r["vehicle_hours"] for r in runs_a if r["vehicle_hours"] > 0]
        per_b = [r[name] / r["vehicle_hours"] for r in runs_b if r["vehicle_hours"] > 0]
        if name.startswith("conflicts"):
            pr = poisson_rates(int(tot_a), hours_a, int(tot_b), hours_b, level)
        else:
            rate_a = tot_a / hours_a if hours_a > 0 else np.nan
            rate_b = tot_b / hours_b if hours_b > 0 else np.nan
            pr = {"rate_a": rate_a, "rate_b": rate_b, "ratio": ratio(rate_b, rate_a),
                  "low": np.nan, "high": np.nan, "p": np.nan}
        rows[name] = {"total_a": tot_a, "total_b": tot_b, **pr, "p_runs": welch(per_b, per_a, level)["p"]}
    frame = pd.DataFrame.from_dict(rows, orient="index")
    frame.index.name = "quantity"
    return frame


def records(frame: pd.DataFrame) -> dict:
    """A table as {row: {column: plain Python value}} (numpy scalars unwrapped), for JSON."""
    return {str(k): {c: (v.item() if hasattr(v, "item") else v) for c, v in row.items()}
            for k, row in frame.to_dict(orient="index").items()}


@dataclass(frozen=True)
class BaseRun:
    """A finished run folder a new run is compared with (``--base``): its path and :func:`run_totals`."""

    path: Path
    totals: dict


def load_base(path: Path) -> BaseRun:
    """The base run of ``--base`` (its ``network.parquet``); a one-line UserError when it is not a run folder."""
    from sumo_ai2.records.schema import NETWORK_FORMAT
    from sumo_ai2.report.tables import read_parquet

    return BaseRun(Path(path), run_totals(read_parquet(Path(path) / "network.parquet", NETWORK_FORMAT)))


def against_base(base: BaseRun, network: pd.DataFrame, level: float = 0.95) -> pd.DataFrame:
    """This run (``network``, its network.parquet table) against ``base``: :func:`rate_tests` with the base as
    design A and this run as B (ratio = this run / base)."""
    return rate_tests([base.totals], [run_totals(network)], level)



def crash_ratio(est_a: dict, fit_a: dict, est_b: dict, fit_b: dict, level: float = 0.95) -> dict:
    """Two designs' network crash estimates (EST and fit of :func:`sumo_ai2.report.crashes.estimate`) -> one row.

    {"verdict_a", "rate_a", "low_a", "high_a", the same for b, "ratio", "low", "high"}: rates are crashes per
    million veh-h with their intervals; ``ratio`` = rate B / rate A (:func:`~sumo_ai2.stats.ratio`), its
    interval the percentiles of the ratios of the two sides' bootstrap values, drawn independently (NaN where a
    side is not estimated or its rate is 0 in too many samples).
    """
    row = {}
    for side, est in (("a", est_a), ("b", est_b)):
        ci = est["ci95"] or [np.nan, np.nan]
        rate = est["crashes_per_million_veh_h"]
        row.update({f"verdict_{side}": est["verdict"], f"rate_{side}": np.nan if rate is None else rate,
                    f"low_{side}": ci[0], f"high_{side}": ci[1]})
    from sumo_ai2.safety.extremes import percentile_interval

    row.update(ratio=ratio(row["rate_b"], row["rate_a"]), low=np.nan, high=np.nan)
    if "rate_draws" in fit_a and "rate_draws" in fit_b:
        with np.errstate(divide="ignore", invalid="ignore"):
            r = fit_b["rate_draws"] / fit_a["rate_draws"]
        r = r[np.isfinite(r)]
        if r.size >= 0.9 * fit_a["rate_draws"].size:
            row["low"], row["high"] = percentile_interval(r, level)
    return row
