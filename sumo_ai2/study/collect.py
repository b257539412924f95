"""The tables of a study: one row per finished run, and one row per grid point over its seeds.

``study_runs.parquet`` / ``.csv``: ``run_id, point, seed``, one column per grid key, then from each run's
``summary.json`` ``vehicles, simulated_s, wall_s, conflicts`` and from its ``network.parquet`` the exposure
``vehicle_hours`` and, per vehicle-hour, conflicts in total, by type and by TTC severity, TET, TIT and expected
TET (``<column>_per_veh_h``; the same sums as ``sumo-ai2 compare``, :func:`sumo_ai2.report.compare.run_totals`).

``study_points.csv``: per grid point, the number of finished runs and the mean and sample standard deviation
over them of ``conflicts_per_veh_h`` and ``tet_s_per_veh_h``, the ratio of the conflict rate to the base point's
(point 0) and Welch's p of that difference over the runs (NaN below two runs a side).

``study_crashes.csv`` (written once, at the end): per grid point its expected crashes per million vehicle-hours
with interval and verdict, and the ratio to point 0 with its interval (:func:`crashes_frame`).
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd

from sumo_ai2.report import NETWORK_PARQUET, SUMMARY_JSON
from sumo_ai2.report.compare import run_totals
from sumo_ai2.records.schema import NETWORK_FORMAT
from sumo_ai2.report.tables import read_parquet, write_csv, write_parquet
from sumo_ai2.stats import ratio, welch
from sumo_ai2.study.plan import Study

STUDY_FORMAT = "study-runs/1"
#: Rates summarised per grid point.
POINT_RATES = ("conflicts_per_veh_h", "tet_s_per_veh_h")


def run_complete(folder: Path) -> bool:
    """True when ``folder`` holds a run that completed and whose files can be trusted: ``summary.json`` parses
    and says ``complete``, every Parquet table of the run opens (its footer reads), and ``hfttc.parquet`` holds
    the rows the summary counts. A corrupted file makes the run one to rerun, not a row of the tables."""
    import pyarrow.parquet as pq

    try:
        summary = json.loads((folder / SUMMARY_JSON).read_text())
        if not (isinstance(summary, dict) and summary.get("complete")):
            return False
        for name in ("conflicts.parquet", NETWORK_PARQUET, "hfttc.parquet"):
            rows = pq.ParquetFile(folder / name).metadata.num_rows
            if name == "hfttc.parquet" and rows != (summary.get("extra") or {}).get("hfttc_rows", rows):
                return False
        return True
    except (OSError, ValueError, TypeError, AttributeError):  # pyarrow's ArrowInvalid is a ValueError
        return False


def run_row(folder: Path) -> dict:
    """Summary counts, exposure and per-vehicle-hour rates of one finished run folder."""
    summary = json.loads((folder / SUMMARY_JSON).read_text())
    totals = run_totals(read_parquet(folder / NETWORK_PARQUET, NETWORK_FORMAT))
    hours = totals.pop("vehicle_hours")
    row = {k: summary[k] for k in ("vehicles", "simulated_s", "wall_s", "conflicts")}
    row["vehicle_hours"] = hours
    row.update({f"{k}_per_veh_h": (v / hours if hours > 0 else np.nan) for k, v in totals.items()})
    return row


def runs_frame(study: Study, runs_dir: Path) -> pd.DataFrame:
    """One row per finished run of ``study`` (in plan order)."""
    rows = []
    for spec in study.runs:
        folder = runs_dir / spec.run_id
        if run_complete(folder):
            rows.append({"run_id": spec.run_id, "point": spec.point, "seed": spec.seed, **spec.params,
                         **run_row(folder)})
    return pd.DataFrame(rows)


def points_frame(study: Study, runs: pd.DataFrame) -> pd.DataFrame:
    """Per grid point: runs, mean / sd of :data:`POINT_RATES`, conflict-rate ratio and Welch p against point 0."""
    if runs.empty:
        return pd.DataFrame()
    base = runs.loc[runs["point"] == 0, "conflicts_per_veh_h"].to_numpy(dtype=float)
    rows = []
    for point, group in runs.groupby("point", sort=True):
        row = {"point": int(point), **{k: group[k].iloc[0] for k in study.grid}, "runs": len(group)}
        for rate in POINT_RATES:
            v = group[rate].to_numpy(dtype=float)
            v = v[np.isfinite(v)]  # a run without exposure has no rate
            row[f"{rate}_mean"] = v.mean() if v.size else np.nan
            row[f"{rate}_sd"] = v.std(ddof=1) if v.size > 1 else np.nan
        mine = group["conflicts_per_veh_h"].to_numpy(dtype=float)
        row["conflicts_ratio_to_base"] = ratio(np.nanmean(mine), np.nanmean(base)) if base.size else np.nan
        row["p_vs_base"] = welch(mine, base)["p"] if point != 0 else np.nan
        rows.append(row)
    return pd.DataFrame(rows)


def write_tables(study: Study, out_dir: Path, crashes: bool = False) -> tuple[pd.DataFrame, pd.DataFrame]:
    """(Re)write ``study_runs.parquet/.csv`` and ``study_points.csv`` atomically from the finished runs (and
    ``study_crashes.csv`` with ``crashes``)."""
    runs = runs_frame(study, out_dir / "runs")
    points = points_frame(study, runs)
    write_parquet(out_dir / "study_runs.parquet", runs, STUDY_FORMAT)
    write_csv(out_dir / "study_runs.csv", runs)
    write_csv(out_dir / "study_points.csv", points)
    if crashes:
        write_csv(out_dir / "study_crashes.csv", crashes_frame(study, runs, out_dir / "runs"))
    return runs, points


CRASH_MEASURE = "hfttc"
"""The extreme of the study's crash table (``sumo-ai2 crashes``' default: HF-TTC, probability-weighted modes)."""


def crashes_frame(study: Study, runs: pd.DataFrame, runs_dir: Path, n_boot: int = 200) -> pd.DataFrame:
    """Per grid point: expected crashes per million vehicle-hours over its pooled runs (peaks over the automatic
    threshold, as ``sumo-ai2 crashes``), their 95 % bootstrap interval and verdict, and the ratio to point 0
    with the interval of the bootstrap ratios (:func:`~sumo_ai2.report.compare.crash_ratio`). One bootstrap
    seed per point, so that the two sides of a ratio are drawn independently."""
    from sumo_ai2.errors import UserError
    from sumo_ai2.report.compare import crash_ratio
    from sumo_ai2.report.crash_records import load
    from sumo_ai2.report.crashes import crashes_doc

    if runs.empty:
        return pd.DataFrame()
    sides: dict[int, tuple[dict, dict]] = {}
    for point, group in runs.groupby("point", sort=True):
        folders = [runs_dir / r for r in group["run_id"]]
        try:
            doc, details = crashes_doc(load(folders, CRASH_MEASURE, "weighted"), len(folders), CRASH_MEASURE,
                                       "pot", n_boot=n_boot, seed=int(point))
            sides[int(point)] = (doc["network"], details["fits"]["network"])
        except UserError as exc:  # e.g. runs without distributions: a verdict, not a failed study
            sides[int(point)] = ({"verdict": str(exc), "crashes_per_million_veh_h": None, "ci95": None}, {})
    base = sides.get(0)
    rows = []
    for point, (est, fit) in sides.items():
        row = {"point": point, **{k: runs.loc[runs["point"] == point, k].iloc[0] for k in study.grid},
               "runs": int((runs["point"] == point).sum())}
        r = crash_ratio(base[0], base[1], est, fit) if base is not None else crash_ratio(est, fit, est, fit)
        row.update(measure=CRASH_MEASURE, verdict=est["verdict"], crashes_per_million_veh_h=r["rate_b"],
                   ci_low=r["low_b"], ci_high=r["high_b"],
                   ratio_to_base=r["ratio"] if base is not None else np.nan,
                   ratio_low=r["low"] if base is not None else np.nan,
                   ratio_high=r["high"] if base is not None else np.nan)
        rows.append(row)
    return pd.DataFrame(rows)
