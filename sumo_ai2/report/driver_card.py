"""How real the simulated traffic is: the drivers' calibration card of ``report.html``.

A run whose vehicle types were drawn from a safety calibration (``summary.json extra.drivers``, from
:mod:`sumo_ai2.sim.driver_origin`) shows its record's held-out evaluation: the data and split, the rates of
short TTCs real against simulated behind the same real leaders, the KS distances and the CDFs of time gap and
minimum TTC. Any other run gets one plain warning: its conflict counts are relative.
"""

from __future__ import annotations

import html
import json

import pandas as pd

from sumo_ai2.paths import repo_root
from sumo_ai2.report import plots
from sumo_ai2.report.html_bits import img_tag
from sumo_ai2.report.html_tables import html_table

ROWS = (("ttc3_episodes_per_veh_h", "episodes of TTC ≤ 3 s per vehicle-hour"),
        ("tet3_s_per_veh_h", "time exposed at TTC ≤ 3 s [s per vehicle-hour]"),
        ("pairs_min_ttc_le_3_share", "share of pairs reaching TTC ≤ 3 s"),
        ("drac_gt_3_frames_per_veh_h", "frames with DRAC > 3 m/s² per vehicle-hour"),
        ("collisions", "collisions"))


def load_record(drivers: dict | None) -> dict | None:
    """The calibration record of the run's calibrated drivers (repository-relative path), or None."""
    for path in (drivers or {}).get("records", {}):
        try:
            return json.loads((repo_root() / path).read_text(encoding="utf-8"))
        except (OSError, ValueError):
            return None
    return None


def trust_line(drivers: dict | None) -> str:
    """One line for the first screen: how real the simulated drivers are."""
    if not drivers or "verdict" not in drivers:
        return ""
    css = "note" if drivers["verdict"] == "calibrated" else "warn"
    return (f'<p class="{css} line"><b>Traffic:</b> Drivers: {html.escape(drivers["verdict"])}. '
            f'{html.escape(drivers["note"])}</p>')


def _fmt(v) -> str:
    if v is None:
        return "NA"
    if isinstance(v, float):
        return f"{v:.2f}"
    return str(v)


def driver_section(drivers: dict | None, record: dict | None) -> str:
    """The card (module docstring); empty for an offline analysis (no ``drivers`` in the summary)."""
    if not drivers or "verdict" not in drivers:
        return ""
    head = "<h2>How real the simulated traffic is</h2>" + trust_line(drivers)
    if record is None or "evaluation" not in record:
        return head
    val = record["evaluation"]["validation"]
    real, sim = val["real"], val["simulated"]
    rows = [{"behind the same real leaders": label, "real drivers": _fmt(real.get(k)),
             "simulated drivers": _fmt(sim.get(k))} for k, label in ROWS]
    for key, label in (("time_gap_s", "time gap q10 / q50 / q90 [s]"), ("min_ttc_s", "minimum TTC q10 / q50 [s]")):
        rows.append({"behind the same real leaders": label,
                     "real drivers": " / ".join(_fmt(v) for v in real[key].values()),
                     "simulated drivers": " / ".join(_fmt(v) for v in sim[key].values())})
    ks = val["ks"]
    pairs = record.get("pairs", {})
    text = (f"<p>Cars are drawn from the population <b>{html.escape(record.get('family', '?'))}</b> fitted by "
            f"<code>sumo-ai2 calibrate --target safety</code> to the car following of "
            f"{html.escape(record.get('data', {}).get('file', '?'))}: pairs starting before frame "
            f"{pairs.get('split_frame')} calibrate, the {val['pairs']} later pairs ({val['vehicle_hours']:.2f} "
            f"vehicle-hours, {val['seeds']} replicates) are held out and shown here. Each real leader is replayed "
            f"as recorded; its follower is either the real driver or a simulated one. KS distances: time gap "
            f"{_fmt(ks['time_gap_s'])}, minimum TTC {_fmt(ks['min_ttc_s'])}, TTC {_fmt(ks['ttc_s'])}.</p>")
    table = html_table(pd.DataFrame(rows), headers={})
    return head + text + table + img_tag(plots.plot_driver_cdfs(val["cdf"]), "driver calibration CDFs")
