"""``conflicts.parquet`` / ``conflicts.csv`` and SSAM's summary table.

One row per conflict event. SSAM's column names are kept as SSAM spells them (so an SSAM user finds
``tMinTTC``, ``TTC``, ``PET``, ``MaxS``, ``DeltaS``, ``DR``, ``MaxD``, ``MaxDeltaV``, ``ConflictAngle``,
``ConflictType``, ``FirstX/Y``, ``LastX/Y``); our additions are snake_case with units, apart from ``TTC2D``
and ``tMinTTC2D`` (the minimum constant-velocity 2-D TTC of the oriented boxes, beside ``TTC``, which is the
lane TTC of SUMO's device; both only where below the TTC threshold, evaluated every 0.1 s). One
``min_hfttc_s_<behaviour>`` column per host behaviour. Undefined values are NaN (``NA`` in the CSV); an
HF-TTC without a collision within the horizon is ``inf``.

Units are SI (s, m, m/s, m/s^2; SSAM itself works in the simulator's units). ``DR`` and ``MaxD`` hold the
ego's deceleration as a positive magnitude (SSAM writes them as signed accelerations, negative = braking).
"""

from __future__ import annotations

import math
import os
from pathlib import Path
from collections.abc import Iterable, Sequence

import numpy as np
import pandas as pd
import pyarrow as pa
import pyarrow.parquet as pq

from sumo_ai2.atomic import atomic_path
from sumo_ai2.errors import UserError
from sumo_ai2.records.schema import CLASSIC_SET, CONFLICTS_FORMAT, FORMAT_KEY, HF_SET, ConflictEvent, ConflictType
from sumo_ai2.records.ssam import SEVERITY_TTC_S, event_conflict_type
from sumo_ai2.stats import poisson_rate

#: Prefix of the per-behaviour minimum HF-TTC columns.
MIN_HFTTC_PREFIX = "min_hfttc_s_"
#: SSAM's per-conflict measures, summarised by :func:`ssam_summary`.
SSAM_MEASURES = ("TTC", "PET", "MaxS", "DeltaS", "DR", "MaxD", "MaxDeltaV")
#: Fixed columns of the conflict table, in order (column -> pandas dtype).
CONFLICT_COLUMNS: dict[str, str] = {
    "ego": "string", "foe": "string", "begin_s": "float64", "end_s": "float64",
    "tMinTTC": "float64", "xMinTTC": "float64", "yMinTTC": "float64", "TTC": "float64",
    "tMinTTC2D": "float64", "TTC2D": "float64",
    "tPET": "float64", "PET": "float64", "MaxDRAC": "float64",
    "MaxS": "float64", "DeltaS": "float64", "DR": "float64", "MaxD": "float64", "MaxDeltaV": "float64",
    "ConflictAngle": "float64", "ConflictType": "string",
    "FirstX": "float64", "FirstY": "float64", "LastX": "float64", "LastY": "float64",
    "encounter_type": "Int64", "speed_min_ttc_mps": "float64",
    "edge": "string", "lane": "string", "lane_pos_m": "float64", "z_m": "float64",
    "max_p_conflict": "float64", "criterion": "string",
}


def _num(x: float | None) -> float:
    return math.nan if x is None else float(x)


def _row(e: ConflictEvent) -> dict[str, object]:
    return {
        "ego": e.ego, "foe": e.foe, "begin_s": e.begin_s, "end_s": e.end_s,
        "tMinTTC": _num(e.min_ttc.time_s), "xMinTTC": _num(e.min_ttc.x_m), "yMinTTC": _num(e.min_ttc.y_m),
        "TTC": _num(e.min_ttc.value),
        "tMinTTC2D": _num(e.min_ttc_2d.time_s), "TTC2D": _num(e.min_ttc_2d.value),
        "tPET": _num(e.pet.time_s), "PET": _num(e.pet.value),
        "MaxDRAC": _num(e.max_drac.value),
        "MaxS": e.max_speed_mps, "DeltaS": e.delta_speed_mps, "DR": e.initial_decel_mps2,
        "MaxD": e.max_decel_mps2, "MaxDeltaV": e.max_delta_v_mps,
        "ConflictAngle": e.conflict_angle_deg, "ConflictType": event_conflict_type(e),
        "FirstX": e.first_xy_m[0], "FirstY": e.first_xy_m[1], "LastX": e.last_xy_m[0], "LastY": e.last_xy_m[1],
        "encounter_type": e.min_ttc.type_code, "speed_min_ttc_mps": _num(e.min_ttc.speed_mps),
        "edge": e.edge, "lane": e.lane, "lane_pos_m": e.lane_pos_m, "z_m": e.z_m,
        "max_p_conflict": e.max_p_conflict, "criterion": e.criterion,
        **{MIN_HFTTC_PREFIX + b: float(v) for b, v in e.min_hfttc_s.items()},
    }


def conflicts_frame(events: Iterable[ConflictEvent]) -> pd.DataFrame:
    """One row per event: :data:`CONFLICT_COLUMNS`, then ``min_hfttc_s_<behaviour>`` in order of appearance."""
    rows = [_row(e) for e in events]
    frame = pd.DataFrame(rows)
    extra = [c for c in frame.columns if c.startswith(MIN_HFTTC_PREFIX)]
    frame = frame.reindex(columns=[*CONFLICT_COLUMNS, *extra])
    types = {**CONFLICT_COLUMNS, **{c: "float64" for c in extra}}
    return frame.astype(types)


def write_parquet(path: str | os.PathLike, frame: pd.DataFrame, fmt: str, source: str = "sumo-ai2") -> None:
    """Write ``frame`` atomically as Parquet with file metadata ``sumo_ai2_format=fmt`` and ``source``."""
    table = pa.Table.from_pandas(frame, preserve_index=False)
    meta = dict(table.schema.metadata or {})
    meta.update({FORMAT_KEY.encode(): fmt.encode(), b"source": source.encode()})
    with atomic_path(path) as tmp:
        pq.write_table(table.replace_schema_metadata(meta), tmp)


def read_parquet(path: str | os.PathLike, fmt: str) -> pd.DataFrame:
    """Read a table :func:`write_parquet` wrote with format ``fmt``; a missing, damaged or foreign file is a
    one-line :class:`~sumo_ai2.errors.UserError` naming it."""
    path = Path(path)
    if not path.is_file():
        raise UserError(f"{path}: missing (not a sumo-ai2 run folder, or the run wrote no tables yet)")
    try:
        table = pq.read_table(path)
    except Exception as exc:  # pyarrow raises several types for a damaged or foreign file
        raise UserError(f"{path}: not a Parquet file ({exc})") from exc
    got = (table.schema.metadata or {}).get(FORMAT_KEY.encode(), b"").decode()
    if got != fmt:
        raise UserError(f"{path}: {FORMAT_KEY} is {got or 'missing'!r}, expected {fmt!r}")
    return table.to_pandas()


def write_csv(path: str | os.PathLike, frame: pd.DataFrame) -> None:
    """Write ``frame`` atomically as CSV (``NA`` for missing values, ``inf`` as is)."""
    with atomic_path(path) as tmp:
        frame.to_csv(tmp, index=False, na_rep="NA")


def write_conflicts(
    events: Iterable[ConflictEvent], parquet_path: str | os.PathLike, csv_path: str | os.PathLike | None = None
) -> pd.DataFrame:
    """Write ``conflicts.parquet`` (and ``conflicts.csv``); return the table."""
    frame = conflicts_frame(events)
    write_parquet(parquet_path, frame, CONFLICTS_FORMAT)
    if csv_path is not None:
        write_csv(csv_path, frame)
    return frame


def ssam_summary(
    conflicts: pd.DataFrame, severity_ttc_s: Sequence[float] = SEVERITY_TTC_S
) -> tuple[pd.DataFrame, pd.DataFrame]:
    """SSAM's summary of a conflict table.

    Returns:
        measures: one row per measure (SSAM's seven, then ``max_p_conflict`` and the ``min_hfttc_s_*``
            columns) with columns ``count, min, max, mean, variance`` over defined, finite values
            (variance with ddof = 1, as a sample variance; NaN below two values).
        counts: one row per category (``total``, each :class:`ConflictType`, ``TTC <= x s`` per threshold)
            with column ``conflicts``.
    """
    names = [*SSAM_MEASURES, "max_p_conflict", *[c for c in conflicts.columns if c.startswith(MIN_HFTTC_PREFIX)]]
    stats = {}
    for name in names:
        v = conflicts[name].to_numpy(dtype=float) if name in conflicts else np.zeros(0)
        v = v[np.isfinite(v)]
        stats[name] = {
            "count": v.size,
            "min": v.min() if v.size else math.nan,
            "max": v.max() if v.size else math.nan,
            "mean": v.mean() if v.size else math.nan,
            "variance": v.var(ddof=1) if v.size > 1 else math.nan,
        }
    measures = pd.DataFrame.from_dict(stats, orient="index")
    measures.index.name = "measure"
    kinds = conflicts["ConflictType"] if "ConflictType" in conflicts else pd.Series([], dtype="string")
    ttc = conflicts["TTC"].to_numpy(dtype=float) if "TTC" in conflicts else np.zeros(0)
    counts = {"total": len(conflicts)}
    counts.update({t.value: int((kinds == t.value).sum()) for t in ConflictType})
    counts.update({f"TTC <= {x:g} s": int((ttc <= x).sum()) for x in severity_ttc_s})
    table = pd.DataFrame({"conflicts": pd.Series(counts, dtype="int64")})
    table.index.name = "category"
    return measures, table


def findings_table(conflicts: pd.DataFrame, vehicle_hours: float,
                   severity_s: Sequence[float] = SEVERITY_TTC_S, level: float = 0.95) -> pd.DataFrame:
    """The report's headline: conflicts per vehicle-hour of the HF-TTC set and of the classic set, in all, by
    type and by severity, each with its exact (Garwood) Poisson interval (:func:`sumo_ai2.stats.poisson_rate`).

    Severity of an HF-TTC conflict is its smallest minimum HF-TTC over the behaviours, of a classic one its lane
    TTC (``TTC``); the severity bins are cumulative (``TTC <= x s``). One row per (set, category) with columns
    ``set, category, conflicts, per_vehicle_hour, low, high`` (NaN rates without exposure)."""
    crit = conflicts["criterion"] if "criterion" in conflicts else pd.Series([], dtype="string")
    hf_cols = [c for c in conflicts.columns if c.startswith(MIN_HFTTC_PREFIX)]
    hf_min = conflicts[hf_cols].min(axis=1).to_numpy(float) if hf_cols else np.full(len(conflicts), np.inf)
    sets = {"HF-TTC set": (crit.isin(HF_SET).to_numpy(), hf_min),
            "classic set (SUMO device rule)": (crit.isin(CLASSIC_SET).to_numpy(),
                                               conflicts["TTC"].to_numpy(float) if "TTC" in conflicts
                                               else np.zeros(0))}
    kinds = conflicts["ConflictType"] if "ConflictType" in conflicts else pd.Series([], dtype="string")
    rows = []
    for name, (mask, sev) in sets.items():
        cats = {"all conflicts": mask}
        cats.update({t.value: mask & (kinds == t.value).fillna(False).to_numpy(bool) for t in ConflictType})
        cats.update({f"TTC <= {x:g} s": mask & (sev <= x) for x in severity_s})
        for cat, sel in cats.items():
            n = int(sel.sum())
            rate, low, high = poisson_rate(n, vehicle_hours, level)
            rows.append({"set": name, "category": cat, "conflicts": n, "per_vehicle_hour": rate, "low": low,
                         "high": high})
    return pd.DataFrame(rows)
