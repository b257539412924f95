"""The expected-crashes section of ``report.html`` and ``summary.json``: :func:`crash_card`.

For one run folder, peaks over threshold with the automatic threshold, the network only, for two extremes:
HF-TTC with the probability-weighted tail (the default of ``sumo-ai2 crashes``) and the classic TTC
(:mod:`sumo_ai2.report.crashes`; HF-TTC's most probable mode agrees with the weighted tail within the
intervals on every shipped run, README, and is left to the command, which costs a third of the section's time). The section shows them in one table, a verdict instead
of a number where the tail cannot be fitted, and the HF-TTC diagnostics: mean residual life, parameter
stability and the return level. No crash record validates these figures.
"""

from __future__ import annotations

import html
import math
from pathlib import Path

import numpy as np
import pandas as pd

from sumo_ai2.errors import UserError
from sumo_ai2.report import crash_plots
from sumo_ai2.report.crash_records import Encounters, load
from sumo_ai2.report.crashes import US_CRASHES_PER_MILLION_VEH_KM, crashes_doc, times_text
from sumo_ai2.report.html_bits import img_tag
from sumo_ai2.report.html_tables import html_table
from sumo_ai2.safety.extremes import gpd_return_level

#: summary key -> (measure, modes, table label).
VARIANTS = {"hfttc": ("hfttc", "weighted", "HF-TTC, probability-weighted modes"),
            "ttc": ("ttc", "weighted", "TTC (classic)")}
LABEL = "X = -HF-TTC [s]"


def _fmt(v, spec: str = ".3g") -> str:
    return "n/a" if v is None else format(v + 0.0, spec)


def _row(label: str, est: dict) -> dict:
    ci = est["ci95"]
    return {"extreme": label, "encounters": est["encounters"], "exceedances": est["exceedances"],
            "threshold u": _fmt(est["threshold"]), "P(crash) per encounter": _fmt(est["p_crash_per_encounter"]),
            "crashes per million veh-h [95 %]": _fmt(est["crashes_per_million_veh_h"])
            + (f" [{_fmt(ci[0])}, {_fmt(ci[1])}]" if ci else ""),
            "per million veh-km": _fmt(est.get("crashes_per_million_veh_km")),
            "x US average": "n/a" if est.get("times_us_average") is None else times_text(est["times_us_average"]),
            "verdict": est["verdict"]}


def _return_level_png(enc: Encounters, u: float, fit: dict) -> bytes:
    n = enc.n_encounters
    above = enc.x > u
    order = np.argsort(-enc.x[above])
    observed = enc.x[above][order]
    observed_periods = n / np.cumsum(enc.w[above][order])
    periods = np.geomspace(1.0 / fit["p_exceed"], max(100.0 * n, 10.0 / fit["p_exceed"]), 80)
    levels = gpd_return_level(u, fit["xi"], fit["sigma"], fit["p_exceed"], periods)
    return crash_plots.plot_return_level(periods, levels, observed_periods, observed, "encounters", LABEL)


def _figures(enc: Encounters, details: dict) -> str:
    choice, fit = details["choice"], details["fits"]["network"]
    if len(choice["candidates"]) == 0:
        return ""
    u = choice["threshold"]
    out = [img_tag(crash_plots.plot_mean_residual_life(choice["mrl"], u, LABEL), "mean residual life"),
           img_tag(crash_plots.plot_stability(choice["stability"], u, LABEL), "parameter stability")]
    if fit.get("verdict") == "estimated":
        out.append(img_tag(_return_level_png(enc, u, fit), "return level"))
    return "<div class='grid'>" + "".join(out) + "</div>"


def crash_card(run: str | Path, n_boot: int = 100) -> tuple[str, dict]:
    """Run folder -> (the report's HTML section, the ``summary.json`` entry).

    The entry is {"method": "pot", "threshold": "auto", "interval": ..., "vehicle_hours", KEY: EST for each
    of :data:`VARIANTS`} with EST as in crashes.json; a folder whose tables cannot be read gives
    {"verdict": its one-line reason} and a section saying so.
    """
    rows, entry, figures = [], {"method": "pot", "threshold": "auto", "interval": "95 % percentile bootstrap"}, ""
    try:
        for key, (measure, modes, label) in VARIANTS.items():
            enc = load([Path(run)], measure, modes)
            doc, details = crashes_doc(enc, 1, measure, "pot", n_boot=n_boot)
            entry["vehicle_hours"] = doc["vehicle_hours"]
            entry[key] = doc["network"]
            rows.append(_row(label, doc["network"]))
            if key == "hfttc":
                figures = _figures(enc, details)
    except UserError as exc:
        reason = str(exc)
        return (f"<h2>Expected crashes</h2><p class='warn'>No estimate: {html.escape(reason)}</p>",
                {"verdict": reason})
    hours = entry.get("vehicle_hours", math.nan)
    text = ("<p>Extreme value theory: the negated extreme of each encounter (X = -HF-TTC or -TTC, so X >= 0 is "
            "a crash) over an automatic threshold follows a generalized Pareto tail; P(crash per encounter) = "
            "P(X > u) P(X >= 0 | X > u), and crashes per million vehicle-hours over the run's "
            f"{hours:.2f} vehicle-hours, and per million vehicle-km beside the US average of all police-reported "
            f"crashes on all roads ({US_CRASHES_PER_MILLION_VEH_KM:.2f} per million vehicle-km, 2019; freeways "
            "crash less): a figure thousands of times above it is an index for ranking, not a forecast. "
            "Intervals: percentile bootstrap over encounters. For HF-TTC the "
            "crash level is a predicted future in which the two vehicles' boxes overlap (aligned with the host, "
            "before any evasive action), not a recorded contact, so read its figures as a ranking of sites and "
            "designs; TTC's is contact at constant speeds. A verdict replaces the number "
            "where the tail cannot be fitted. No crash record validates these figures; "
            "<code>sumo-ai2 crashes</code> pools several runs, per edge and per year.</p>")
    return "<h2>Expected crashes</h2>" + text + html_table(pd.DataFrame(rows), headers={}) + figures, entry
