"""The report's tables: human headers with units, rows and columns that carry nothing dropped, and HTML that
fits the page (every cell says its column in ``data-label``, so a phone-width page shows each row as a card).

A column is named for a reader (:func:`header`: ``tit_s2`` -> ``TIT [s²]``); a row whose ranked values are all
zero says nothing a ranked list needs (:func:`drop_zero_rows`); a column that is undefined (NA) in every row
is left out (:func:`drop_na_columns`).
"""

from __future__ import annotations

import html
import math
from collections.abc import Iterable, Mapping, Sequence

import pandas as pd

from sumo_ai2.report.tables import MIN_HFTTC_PREFIX

#: Column names of the run's tables -> what a reader sees (units in brackets).
HEADERS: dict[str, str] = {
    "edge": "edge", "lane": "lane", "ego": "ego", "foe": "foe", "vehicles": "vehicles",
    "conflicts": "conflicts", "conflicts_rear_end": "rear-end", "conflicts_lane_change": "lane change",
    "conflicts_crossing": "crossing",
    "tet_s": "TET [s]", "tit_s2": "TIT [s²]", "expected_tet_s": "expected TET [s]",
    "vehicle_seconds": "exposure [vehicle-s]", "vehicle_hours": "exposure [vehicle-h]",
    "per_vehicle_hour": "conflicts per vehicle-hour",
    "tMinTTC": "time of min. TTC [s]", "TTC": "TTC [s]", "TTC2D": "2-D TTC [s]", "PET": "PET [s]",
    "MaxDRAC": "max. DRAC [m/s²]", "ConflictType": "type", "max_p_conflict": "max. P(conflict)",
    "MaxS": "max. speed [m/s]", "DeltaS": "speed difference [m/s]", "DR": "initial deceleration [m/s²]",
    "MaxD": "max. deceleration [m/s²]", "MaxDeltaV": "max. ΔV [m/s]", "criterion": "flagged by",
}


def header(column: str) -> str:
    """The reader's name of ``column``: :data:`HEADERS`, ``conflicts_ttc_le_<x>s`` -> ``TTC ≤ x s``,
    ``min_hfttc_s_<behaviour>`` -> ``min. HF-TTC <behaviour> [s]``; otherwise underscores become spaces."""
    if column in HEADERS:
        return HEADERS[column]
    if column.startswith("conflicts_ttc_le_") and column.endswith("s"):
        return f"TTC ≤ {column[len('conflicts_ttc_le_'):-1]} s"
    if column.startswith(MIN_HFTTC_PREFIX):
        return f"min. HF-TTC {column[len(MIN_HFTTC_PREFIX):].replace('_', ' ')} [s]"
    return column.replace("_", " ")


def drop_zero_rows(frame: pd.DataFrame, columns: Sequence[str]) -> pd.DataFrame:
    """``frame`` without the rows whose ``columns`` are all zero (or NA)."""
    values = frame[list(columns)].apply(pd.to_numeric, errors="coerce").fillna(0.0)
    return frame[(values != 0).any(axis=1)]


def drop_na_columns(frame: pd.DataFrame) -> pd.DataFrame:
    """``frame`` without the columns that are NA in every row (all kept for an empty frame)."""
    if not len(frame):
        return frame
    return frame.loc[:, frame.notna().any(axis=0)]


def fmt(value: object, digits: int = 3) -> str:
    """A cell: ``NA`` for a missing value, ``∞`` for inf, whole numbers as integers (thousands separated from
    10,000), other numbers to ``digits`` significant digits (no trailing zeros), lists joined with commas, text
    as it is."""
    if isinstance(value, str):
        return value
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, (list, tuple)):
        return ", ".join(fmt(v, digits) for v in value) if value else "none"
    if value is None or value is pd.NA:
        return "NA"
    try:
        x = float(value)
    except (TypeError, ValueError):
        return str(value)
    if math.isnan(x):
        return "NA"
    if math.isinf(x):
        return "∞" if x > 0 else "-∞"
    if x.is_integer() and abs(x) < 1e15:
        return f"{int(x):,}" if abs(x) >= 10000 else str(int(x))
    if abs(x) >= 1e15 or abs(x) < 10.0 ** -(digits + 1):
        return f"{x:.{digits}g}"
    decimals = max(0, digits - 1 - math.floor(math.log10(abs(x))))
    text = f"{x:,.{decimals}f}" if abs(x) >= 10000 else f"{x:.{decimals}f}"
    return text.rstrip("0").rstrip(".") if "." in text else text


def flatten(data: Mapping, prefix: str = "") -> dict[str, object]:
    """Nested mappings as one level with dotted keys (``{"a": {"b": 1}}`` -> ``{"a.b": 1}``)."""
    out: dict[str, object] = {}
    for key, value in data.items():
        name = f"{prefix}{key}"
        if isinstance(value, Mapping) and value:
            out.update(flatten(value, name + "."))
        else:
            out[name] = value
    return out


def html_table(frame: pd.DataFrame, headers: Mapping[str, str] | None = None, css: str = "",
               digits: int = 3) -> str:
    """``frame`` (its index left out) as an HTML table: headers through ``headers`` (default :func:`header`),
    cells through :func:`fmt`, each ``<td>`` carrying its header in ``data-label``."""
    names = [(headers or {}).get(c, header(str(c))) for c in frame.columns]
    head = "".join(f"<th>{html.escape(n)}</th>" for n in names)
    rows = []
    for values in frame.itertuples(index=False, name=None):
        cells = "".join(f'<td data-label="{html.escape(n)}">{html.escape(fmt(v, digits))}</td>'
                        for n, v in zip(names, values))
        rows.append(f"<tr>{cells}</tr>")
    cls = f' class="{css}"' if css else ""
    return f"<table{cls}><thead><tr>{head}</tr></thead><tbody>{''.join(rows)}</tbody></table>"


def key_value_table(items: Iterable[tuple[str, object]], key: str, value: str = "value") -> str:
    """Two columns, one row per ``(key, value)`` pair (values through :func:`fmt`)."""
    pairs = list(items)
    return html_table(pd.DataFrame({key: [k for k, _ in pairs], value: [v for _, v in pairs]}, dtype=object),
                      headers={key: key, value: value}, css="kv")
