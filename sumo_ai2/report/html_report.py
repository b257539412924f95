"""``report.html``: one self-contained page (inline CSS, PNG images as base64 data URIs, no scripts, no URLs).

Findings first, on the first screen (:mod:`~sumo_ai2.report.first_screen`): how safe (conflicts per
vehicle-hour of the HF-TTC and the classic set, by type and severity, with 95 % intervals), how sure (the
checkpoint's validation, the domain, the drivers) and where (:mod:`~sumo_ai2.report.map_plot`); then the worst
edges, the time series, the most critical conflicts, how far to trust P(conflict) (the checkpoint's validation
card), the SSAM-style summary, per critical pair the paper's plots (trajectories with modes, incidence matrix,
HF-TTC and HF-ITTC PMF/CDF), and an appendix (:mod:`~sumo_ai2.report.appendix`). Tables come through
:mod:`~sumo_ai2.report.html_tables` (human headers, empty rows and columns left out, a card per row at phone
width).
"""

from __future__ import annotations

import html
import os
from collections.abc import Sequence

import numpy as np
import pandas as pd

from sumo_ai2.report import plots
from sumo_ai2.atomic import atomic_write_text
from sumo_ai2.records.schema import CriticalPairSnapshot, RunSummary
from sumo_ai2.report.appendix import appendix_section
from sumo_ai2.report.driver_card import driver_section
from sumo_ai2.report.first_screen import ece_above, first_screen
from sumo_ai2.report.html_bits import img_tag
from sumo_ai2.report.html_tables import drop_na_columns, drop_zero_rows, fmt, header, html_table
from sumo_ai2.report.map_plot import plot_network_map
from sumo_ai2.report.summary import utc_now_iso
from sumo_ai2.report.tables import MIN_HFTTC_PREFIX, ssam_summary

_CSS = """
body { font-family: sans-serif; margin: 0.8em auto; max-width: 1150px; padding: 0 10px; color: #222; }
h1 { border-bottom: 2px solid #444; font-size: 1.5em; margin: 0 0 0.2em; } h1 small { font-size: 0.5em; color: #555; }
h2 { border-bottom: 1px solid #aaa; margin: 1.6em 0 0.4em; } h1 + h2 { margin-top: 0.3em; }
h3 { margin: 0.6em 0 0.2em; }
p { margin: 0.4em 0; } .small { font-size: 0.8em; color: #444; } small { color: #555; }
table { border-collapse: collapse; margin: 0.4em 0 0.8em; font-size: 0.85em; max-width: 100%; }
th, td { border: 1px solid #bbb; padding: 2px 6px; text-align: right; }
th { background: #eee; vertical-align: bottom; } table.kv td { overflow-wrap: anywhere; }
td:first-child, th:first-child, table.kv td, table.kv th { text-align: left; }
table.rates { width: 100%; } table.rates td { line-height: 1.15; }
img { max-width: 100%; display: block; margin: 0.3em 0; }
.warn { background: #fee; border: 1px solid #c00; padding: 0.4em; }
.note { background: #eef4ff; border: 1px solid #36c; padding: 0.4em; }
.line { padding: 0.15em 0.5em; margin: 0.2em 0; font-size: 0.9em; }
.pair { border-top: 1px dashed #999; margin-top: 1.5em; }
.grid { display: flex; flex-wrap: wrap; gap: 1em; align-items: flex-start; }
@media (max-width: 700px) {  /* a phone: each table row becomes a card of "header: value" lines */
  table, thead, tbody, tr { display: block; width: auto; }
  thead { position: absolute; left: -9999px; }
  tr { border: 1px solid #bbb; margin-bottom: 0.4em; }
  td { display: flex; justify-content: space-between; gap: 0.6em; border: none; border-bottom: 1px solid #eee;
       text-align: right; overflow-wrap: anywhere; }
  td::before { content: attr(data-label); flex: 0 1 50%; text-align: left; font-weight: bold; }
  table.kv td:first-child { font-weight: bold; } table.kv td::before { content: none; }
  table.rates td { display: block; } table.rates td::before { display: block; }
}
"""
#: How many conflicts the listing shows (highest P(conflict) first, then smallest TTC).
TOP_CONFLICTS = 25
#: How many edges the edge ranking shows.
TOP_EDGES = 20


BASE_ROWS = {"conflicts": "conflicts", "conflicts_rear_end": "rear-end", "conflicts_lane_change": "lane change",
             "conflicts_crossing": "crossing", "tet_s": "TET [s]", "expected_tet_s": "expected TET [s]"}


def _base_section(against: tuple[str, pd.DataFrame] | None) -> str:
    """What changed against the base run (``--base``): rates per vehicle-hour, this run over the base, with
    the exact Poisson interval and p of the counts (:func:`~sumo_ai2.report.compare.rate_tests`)."""
    if against is None:
        return ""
    name, rates = against
    rows = []
    for key, label in BASE_ROWS.items():
        if key in rates.index:
            r = rates.loc[key]
            ci = "" if np.isnan(r["low"]) else f"{r['low']:.2f}-{r['high']:.2f}"
            rows.append({"per vehicle-hour": label, "base": round(float(r["rate_a"]), 3),
                         "this run": round(float(r["rate_b"]), 3), "this / base": round(float(r["ratio"]), 2),
                         "95 % interval": ci, "p": "" if np.isnan(r["p"]) else round(float(r["p"]), 3)})
    return (f"<h3>Against the base run {html.escape(name)}</h3>"
            "<p>Rates per vehicle-hour, this run over the base; counts by the exact test of two Poisson rates "
            "(one run a side: a run's conflicts are not independent events, so read it with replications, "
            "<code>sumo-ai2 compare</code>).</p>" + html_table(pd.DataFrame(rows), digits=4))


#: Rows of the validation card's table (transposed: one column per held-out recording).
TRUST_ROWS = (("pairs", None, "pairs [count]"), ("positives", None, "realized near-misses [count]"),
              ("auc", "rule", "AUC, rule"), ("auc", "classic_ttc_2d", "AUC, classic 2-D TTC"),
              ("auc", "lane_ttc", "AUC, lane TTC"),
              ("precision_at_recall_0.5", "rule", "precision at recall 0.5, rule"),
              ("precision_at_recall_0.5", "classic_ttc_2d", "precision at recall 0.5, 2-D TTC"),
              ("ece", "rule", "ECE, rule (all pairs)"), ("ece_p_ge_0.1", "rule", "ECE, rule (pairs with P ≥ 0.1)"),
              ("ece_p_ge_0.1", "rule_recalibrated_crossfit", "ECE, recalibrated rule (P ≥ 0.1, cross-fitted)"))


def _trust_section(card: dict | None) -> str:
    """The checkpoint's validation card (:mod:`sumo_ai2.predict.model_card`): scores against realized near-misses
    on held-out data, and the reliability diagram of the conflict rule's P(conflict)."""
    if not card or not card.get("validations"):
        return ("<h2>How far to trust P(conflict)</h2><p>This checkpoint has no validation card: nothing says how "
                "its P(conflict) compares with what really happened (see <code>sumo-ai2 validate</code>).</p>")
    vals = card["validations"]
    table = {"measure": [label for _, _, label in TRUST_ROWS]}
    for k, v in enumerate(vals):
        col = []
        for key, score, _ in TRUST_ROWS:
            if score is None:
                col.append(v[key])
            elif key == "ece_p_ge_0.1" and key not in v["scores"].get(score, {}) and score in v["reliability"]:
                col.append(ece_above(v["reliability"][score]))
            else:
                col.append(v["scores"].get(score, {}).get(key))
        table[f"held-out set {k + 1}"] = col
    names = "".join(f"<li>{html.escape(v['label'])}</li>" for v in vals)
    rel = {f"set {k + 1}": v["reliability"]["rule"] for k, v in enumerate(vals)}
    rel.update({f"set {k + 1}, recalibrated": v["reliability"]["rule_recalibrated_crossfit"]
                for k, v in enumerate(vals) if "rule_recalibrated_crossfit" in v["reliability"]})
    env = vals[0]["near_miss"]
    return (f"<h2>How far to trust P(conflict) (checkpoint {html.escape(str(card.get('checkpoint')))})</h2>"
            "<p>Each held-out pair's score against what its recorded future did: a realized near-miss is a breach "
            f"of the envelope (bumper gap under {env['margin_long_m']:g} m, boxes overlapping sideways) within "
            f"{env['horizon_s']:g} s on the recorded paths (<code>sumo-ai2 validate</code>). AUC 0.5 is chance; "
            "ECE is the expected calibration error of P(conflict) over 10 bins: over all pairs it is small because "
            "almost every pair sits at P = 0, so the pairs with P ≥ 0.1 say how far P can be read as a frequency."
            f"</p><ol class='small'>{names}</ol><div class='grid'><div>"
            f"{html_table(pd.DataFrame(table), headers={'measure': 'measure'})}</div>"
            + img_tag(plots.plot_reliability(rel), "reliability diagram") + "</div>")


def _ssam_section(conflicts: pd.DataFrame) -> str:
    measures, counts = ssam_summary(conflicts)
    measures = measures[measures["count"] > 0].rename(index=header).reset_index()
    counts = counts.rename(index=lambda c: c.replace("<=", "≤")).reset_index()
    return ("<h2>Conflict summary (SSAM style)</h2><p class='small'>Per measure over the conflicts where it is "
            "defined (variance in the measure's unit squared).</p><div class='grid'>"
            f"<div>{html_table(measures)}</div><div>{html_table(counts)}</div></div>")


def _edges_section(network: pd.DataFrame | None) -> str:
    """The edges ranked by conflicts, then TET; edges with neither are left out."""
    if network is None or not len(network):
        return ""
    cols = [c for c in network.columns if c.startswith("conflicts") or c in ("tet_s", "tit_s2", "expected_tet_s")]
    by_edge = network.assign(edge=network["edge"].fillna("").replace("", "(no edge)")).groupby("edge")[
        cols + ["vehicle_seconds"]].sum()
    by_edge = drop_zero_rows(by_edge, ["conflicts", "tet_s"])
    by_edge = by_edge.sort_values(["conflicts", "tet_s"], ascending=False).head(TOP_EDGES)
    by_edge["vehicle_hours"] = by_edge.pop("vehicle_seconds") / 3600.0
    if not len(by_edge):
        return "<h2>Edges ranked by conflicts</h2><p>No edge had a conflict or a time exposed to TTC*.</p>"
    return (f"<h2>Edges ranked by conflicts (at most {TOP_EDGES}; edges without conflicts or TET left out)</h2>"
            + html_table(by_edge.reset_index()))


def listing_frame(conflicts: pd.DataFrame, top: int = TOP_CONFLICTS) -> pd.DataFrame:
    """The most critical conflicts (highest P(conflict), then smallest TTC) as the report lists them: the time
    of the minimum TTC (else the start), the behaviours' minimum HF-TTCs in one column, NA columns dropped."""
    ranked = conflicts.sort_values(["max_p_conflict", "TTC"], ascending=[False, True]).head(top)
    hf = [c for c in conflicts.columns if c.startswith(MIN_HFTTC_PREFIX)]
    out = pd.DataFrame({"ego": ranked["ego"], "foe": ranked["foe"],
                        "time [s]": ranked["tMinTTC"].fillna(ranked["begin_s"]),
                        "type": ranked["ConflictType"], "lane": ranked["lane"], "flagged by": ranked["criterion"],
                        "max. P(conflict)": ranked["max_p_conflict"], "TTC [s]": ranked["TTC"],
                        "2-D TTC [s]": ranked["TTC2D"], "PET [s]": ranked["PET"],
                        "max. DRAC [m/s²]": ranked["MaxDRAC"]})
    if hf:
        names = " / ".join(c[len(MIN_HFTTC_PREFIX):].replace("_", " ") for c in hf)
        out[f"min. HF-TTC [s]: {names}"] = [" / ".join(fmt(v, 2) for v in row)
                                             for row in ranked[hf].itertuples(index=False, name=None)]
    out.insert(0, "#", range(1, len(out) + 1))
    return drop_na_columns(out)


def _listing_section(conflicts: pd.DataFrame) -> str:
    if not len(conflicts):
        return "<h2>Most critical conflicts</h2><p>No conflicts.</p>"
    return (f"<h2>Most critical conflicts (top {TOP_CONFLICTS} by P(conflict), then TTC)</h2>"
            "<p class='small'>A conflict flagged by the HF-TTC alone has no classic TTC; columns undefined for "
            "every conflict listed are left out.</p>" + html_table(listing_frame(conflicts), headers={}))


def _pair_section(k: int, snap: CriticalPairSnapshot) -> str:
    finite = np.isfinite(snap.hfttc_s)
    rows = pd.DataFrame({
        "behaviour": list(snap.behaviours),
        "P(conflict)": (snap.probability * finite).sum(axis=1),
        "min HF-TTC [s]": np.where(finite, snap.hfttc_s, np.inf).min(axis=1),
        "most probable mode": snap.probability.argmax(axis=1),
    })
    title = html.escape(f"{k}. t = {snap.time_s:.1f} s: host {snap.host_id}, ambient {snap.ambient_id}")
    parts = [f"<div class='pair'><h3>{title}</h3>{html_table(rows, headers={})}",
             img_tag(plots.plot_pair_trajectories(snap), f"trajectories {k}"),
             "<div class='grid'>"]
    if snap.incidence.size:
        parts.append(img_tag(plots.plot_incidence(snap), f"incidence matrix {k}"))
    parts.append(img_tag(plots.plot_hfttc_distribution(snap), f"HF-TTC distribution {k}"))
    parts.append("</div></div>")
    return "".join(parts)


def render_report(
    summary: RunSummary,
    conflicts: pd.DataFrame,
    network: pd.DataFrame | None = None,
    timeline: pd.DataFrame | None = None,
    lanes: Sequence[plots.Lane] = (),
    snapshots: Sequence[CriticalPairSnapshot] = (),
    title: str | None = None,
    validation_card: dict | None = None,
    against_base: tuple[str, pd.DataFrame] | None = None,
    driver_record: dict | None = None,
    crash_html: str = "",
) -> str:
    """The report page as a string.

    Args:
        summary: the run summary.
        conflicts: the conflict table (:func:`sumo_ai2.report.tables.conflicts_frame`).
        network: per edge/lane/bin statistics (``NetworkStats.to_frame()``).
        timeline: per bin statistics (``NetworkStats.timeline_frame()``).
        lanes: ``(edge_id, lane_id, xy (K, 2))`` lane shapes for the map.
        snapshots: the most critical pairs, most critical first.
        title: page title (default: "sumo-ai2 report: <scenario>").
        validation_card: the checkpoint's validation card (:mod:`sumo_ai2.predict.model_card`), or None.
        against_base: (base run folder, :func:`~sumo_ai2.report.compare.against_base` table), or None.
        driver_record: the safety calibration record of the run's drivers
            (:func:`~sumo_ai2.report.driver_card.load_record`), or None.
        crash_html: the expected-crashes section (:func:`~sumo_ai2.report.crash_card.crash_card`), or "".
    """
    title = title or f"sumo-ai2 report: {summary.scenario}"
    map_img = img_tag(plot_network_map(lanes, conflicts), "network map of conflicts") if lanes else ""
    body = [f"<h1>{html.escape(title)} <small>generated {utc_now_iso()}</small></h1>",
            first_screen(summary, conflicts, network, validation_card, map_img) + _base_section(against_base)]
    body.append(_edges_section(network))
    if timeline is not None and len(timeline):
        body.append("<h2>Over time</h2>" + img_tag(plots.plot_timeline(timeline), "time series"))
    body.append(_listing_section(conflicts))
    body.append(crash_html)
    body.append(_trust_section(validation_card))
    body.append(driver_section((summary.extra or {}).get("drivers"), driver_record))
    body.append(_ssam_section(conflicts))
    if snapshots:
        body.append("<h2>Critical pairs</h2>")
        body.extend(_pair_section(k + 1, s) for k, s in enumerate(snapshots))
    body.append(appendix_section(summary))
    return ("<!DOCTYPE html>\n<html lang='en'><head><meta charset='utf-8'>"
            "<meta name='viewport' content='width=device-width, initial-scale=1'>"
            f"<title>{html.escape(title)}</title><style>{_CSS}</style></head>\n<body>\n"
            + "\n".join(body) + "\n</body></html>\n")


def write_report(path: str | os.PathLike, *args, **kwargs) -> None:
    """Render (arguments as :func:`render_report`) and write ``report.html`` atomically."""
    atomic_write_text(path, render_report(*args, **kwargs))
