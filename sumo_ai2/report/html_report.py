"""``report.html``: one self-contained page (inline CSS, PNG images as base64 data URIs, no scripts, no URLs).

Findings first: the headline (conflicts per vehicle-hour of the HF-TTC and the classic set, by type and
severity) and the network map of hot spots, then the worst edges, the time series, the most critical
conflicts, how far to trust P(conflict) (the checkpoint's validation card), the SSAM-style summary, per
critical pair the paper's plots (trajectories with modes, incidence matrix, HF-TTC and HF-ITTC PMF/CDF), and
an appendix with the run summary, parameters, versions and the comparison with SUMO's device.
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
from sumo_ai2.report.driver_card import driver_section, trust_line
from sumo_ai2.report.html_bits import img_tag
from sumo_ai2.report.summary import summary_dict, utc_now_iso
from sumo_ai2.report.tables import findings_table, ssam_summary

_CSS = """
body { font-family: sans-serif; margin: 2em auto; max-width: 1150px; color: #222; }
h1 { border-bottom: 2px solid #444; } h2 { border-bottom: 1px solid #aaa; margin-top: 2em; }
table { border-collapse: collapse; margin: 0.5em 0 1em; font-size: 0.85em; display: block; overflow-x: auto;
        max-width: 100%; }
th, td { border: 1px solid #bbb; padding: 2px 6px; text-align: right; } th { background: #eee; }
td:first-child, th:first-child { text-align: left; }
img { max-width: 100%; display: block; margin: 0.5em 0; }
.warn { background: #fee; border: 1px solid #c00; padding: 0.5em; }
.note { background: #eef4ff; border: 1px solid #36c; padding: 0.5em; }
.pair { border-top: 1px dashed #999; margin-top: 1.5em; }
.grid { display: flex; flex-wrap: wrap; gap: 1em; align-items: flex-start; }
"""
#: How many conflicts the listing shows (highest P(conflict) first, then smallest TTC).
TOP_CONFLICTS = 25
#: How many edges the edge ranking shows.
TOP_EDGES = 20


def _table(frame: pd.DataFrame, index: bool = False) -> str:
    return frame.to_html(index=index, float_format=lambda x: f"{x:.3g}", na_rep="NA", border=0)


def _findings_section(summary: RunSummary, conflicts: pd.DataFrame, network: pd.DataFrame | None) -> str:
    """The first screen: conflicts per vehicle-hour of both sets by type and severity."""
    hours = float(network["vehicle_seconds"].sum()) / 3600.0 if network is not None and len(network) else 0.0
    warn = "" if summary.complete else '<p class="warn">This run did not complete: its outputs are partial.</p>'
    domain = (summary.extra or {}).get("domain") or {}
    if domain and not domain.get("inside", True):
        used = ("the HF-TTC predictions are physics-only constant-acceleration modes" if
                domain.get("predictor") == "physics" else "the learnt model was used anyway")
        warn += ('<p class="warn">Outside the predictor\'s training domain: '
                 f"{html.escape('; '.join(domain.get('reasons', [])))}. Here {used}.</p>")
    source = (summary.extra or {}).get("source")
    if source:  # an offline analysis of a recording (sumo-ai2 analyze): say once what the file could not give
        warn += (f'<p class="note">Analysed offline from the {html.escape(source.get("kind", ""))} file '
                 f'{html.escape(str(source.get("file", "")))}. Not in the file: '
                 f"{html.escape('; '.join(source.get('missing', [])))}.</p>")
    warn += trust_line((summary.extra or {}).get("drivers"))
    persons = (summary.extra or {}).get("persons")
    if persons:  # pedestrians and passengers are in SUMO's run but not in the analysis
        warn += f'<p class="note">{html.escape(persons.get("note", ""))}</p>'
    head = (f"<p>{summary.vehicles} vehicles, {hours:.1f} vehicle-hours analysed over {summary.simulated_s:.0f} s "
            f"of simulated time; {summary.conflicts} conflicts (details, parameters and versions in the appendix "
            "at the end).</p>")
    return (f"<h2>Findings</h2>{warn}{head}"
            f"{_table(findings_table(conflicts, hours).reset_index())}")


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
            "<code>sumo-ai2 compare</code>).</p>" + _table(pd.DataFrame(rows)))


def _summary_section(summary: RunSummary) -> str:
    data = summary_dict(summary)
    versions = data.pop("versions")
    extra = dict(data.pop("extra"))
    params = extra.pop("analysis", None)
    comparison = extra.pop("sumo_ssm_comparison", None)
    rows = {**data, **{f"option: {k}": v for k, v in extra.items()}}
    frame = pd.DataFrame({"field": list(rows), "value": [str(v) for v in rows.values()]})
    vframe = pd.DataFrame({"package": list(versions), "version": list(versions.values())})
    out = f"<h2>Appendix: run</h2><div class='grid'>{_table(frame)}{_table(vframe)}</div>"
    if params:
        flat = {k: v for k, v in params.items() if not isinstance(v, dict)}
        flat.update({f"hosts.{k}": v for k, v in params.get("hosts", {}).items()})
        pframe = pd.DataFrame({"parameter": list(flat), "value": [str(v) for v in flat.values()]})
        out += f"<h3>Analysis parameters</h3>{_table(pframe)}"
    if comparison:
        cframe = pd.DataFrame({"measure": list(comparison), "value": [str(v) for v in comparison.values()]})
        out += ("<h3>Agreement with SUMO's SSM device (following conflicts, TTC at the same time)</h3>"
                f"{_table(cframe)}")
    return out


def _trust_section(card: dict | None) -> str:
    """The checkpoint's validation card (:mod:`sumo_ai2.predict.model_card`): scores against realized near-misses
    on held-out data, and the reliability diagram of the conflict rule's P(conflict)."""
    if not card or not card.get("validations"):
        return ("<h2>How far to trust P(conflict)</h2><p>This checkpoint has no validation card: nothing says how "
                "its P(conflict) compares with what really happened (see <code>sumo-ai2 validate</code>).</p>")
    rows = []
    for v in card["validations"]:
        sc = v["scores"]

        def get(name, key):
            return sc.get(name, {}).get(key)
        rows.append({"held-out data": v["label"], "pairs": v["pairs"], "near-misses": v["positives"],
                     "AUC rule": get("rule", "auc"), "AUC 2-D TTC": get("classic_ttc_2d", "auc"),
                     "AUC lane TTC": get("lane_ttc", "auc"),
                     "precision at recall 0.5, rule": get("rule", "precision_at_recall_0.5"),
                     "... 2-D TTC": get("classic_ttc_2d", "precision_at_recall_0.5"),
                     "ECE rule": get("rule", "ece")})
    rel = {f"{k + 1}: {v['label'][:40]}": v["reliability"]["rule"] for k, v in enumerate(card["validations"])}
    env = card["validations"][0]["near_miss"]
    return (f"<h2>How far to trust P(conflict) (checkpoint {html.escape(str(card.get('checkpoint')))})</h2>"
            "<p>Each held-out pair's score against what its recorded future did: a realized near-miss is a breach "
            f"of the envelope (bumper gap under {env['margin_long_m']:g} m, boxes overlapping sideways) within "
            f"{env['horizon_s']:g} s on the recorded paths (<code>sumo-ai2 validate</code>). AUC 0.5 is chance; "
            "ECE is the expected calibration error of P(conflict) over 10 bins.</p>"
            f"{_table(pd.DataFrame(rows))}" + img_tag(plots.plot_reliability(rel), "reliability diagram"))


def _ssam_section(conflicts: pd.DataFrame) -> str:
    measures, counts = ssam_summary(conflicts)
    return ("<h2>Conflict summary (SSAM style)</h2><div class='grid'>"
            f"{_table(measures.reset_index())}{_table(counts.reset_index())}</div>")


def _edges_section(network: pd.DataFrame) -> str:
    if network is None or not len(network):
        return ""
    cols = [c for c in network.columns if c.startswith("conflicts") or c in ("tet_s", "tit_s2", "expected_tet_s")]
    by_edge = network.groupby("edge")[cols + ["vehicle_seconds"]].sum()
    by_edge = by_edge.sort_values(["conflicts", "tet_s"], ascending=False).head(TOP_EDGES)
    return f"<h3>Edges ranked by conflicts (top {TOP_EDGES})</h3>{_table(by_edge.reset_index())}"


def _listing_section(conflicts: pd.DataFrame) -> str:
    if not len(conflicts):
        return "<h2>Most critical conflicts</h2><p>No conflicts.</p>"
    cols = ["ego", "foe", "tMinTTC", "TTC", "PET", "MaxDRAC", "ConflictType", "edge", "lane", "max_p_conflict"]
    cols += [c for c in conflicts.columns if c.startswith("min_hfttc_s_")]
    top = conflicts.sort_values(["max_p_conflict", "TTC"], ascending=[False, True]).head(TOP_CONFLICTS)
    return (f"<h2>Most critical conflicts (top {TOP_CONFLICTS} by P(conflict), then TTC)</h2>"
            f"{_table(top[cols])}")


def _pair_section(k: int, snap: CriticalPairSnapshot) -> str:
    finite = np.isfinite(snap.hfttc_s)
    rows = pd.DataFrame({
        "behaviour": list(snap.behaviours),
        "P(conflict)": (snap.probability * finite).sum(axis=1),
        "min HF-TTC [s]": np.where(finite, snap.hfttc_s, np.inf).min(axis=1),
        "most probable mode": snap.probability.argmax(axis=1),
    })
    title = html.escape(f"{k}. t = {snap.time_s:.1f} s: host {snap.host_id}, ambient {snap.ambient_id}")
    parts = [f"<div class='pair'><h3>{title}</h3>{_table(rows)}",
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
    """
    title = title or f"sumo-ai2 report: {summary.scenario}"
    body = [f"<h1>{html.escape(title)}</h1><p>Generated {utc_now_iso()}.</p>",
            _findings_section(summary, conflicts, network) + _base_section(against_base)]
    if lanes:
        body.append(img_tag(plots.plot_network_map(lanes, conflicts), "network map of conflicts"))
    body.append(_edges_section(network))
    if timeline is not None and len(timeline):
        body.append("<h2>Over time</h2>" + img_tag(plots.plot_timeline(timeline), "time series"))
    body.append(_listing_section(conflicts))
    body.append(_trust_section(validation_card))
    body.append(driver_section((summary.extra or {}).get("drivers"), driver_record))
    body.append(_ssam_section(conflicts))
    if snapshots:
        body.append("<h2>Critical pairs</h2>")
        body.extend(_pair_section(k + 1, s) for k, s in enumerate(snapshots))
    body.append(_summary_section(summary))
    return ("<!DOCTYPE html>\n<html lang='en'><head><meta charset='utf-8'>"
            f"<title>{html.escape(title)}</title><style>{_CSS}</style></head>\n<body>\n"
            + "\n".join(body) + "\n</body></html>\n")


def write_report(path: str | os.PathLike, *args, **kwargs) -> None:
    """Render (arguments as :func:`render_report`) and write ``report.html`` atomically."""
    atomic_write_text(path, render_report(*args, **kwargs))
