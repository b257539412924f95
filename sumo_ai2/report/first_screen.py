"""The report's first screen: how safe, how sure, where.

- **How safe**: conflicts per vehicle-hour of the HF-TTC set and of the classic set, in all, by type and by
  severity, each with its exact 95 % Poisson interval (:func:`~sumo_ai2.report.tables.findings_table`), over
  the analysed window (not the warm-up).
- **How sure**: one line each for the checkpoint's validation (:func:`validation_line`), the predictor's
  domain (:func:`domain_line`) and how real the simulated drivers are
  (:func:`~sumo_ai2.report.driver_card.trust_line`).
- **Where**: the map (:mod:`~sumo_ai2.report.map_plot`) and the busiest edges in one line.
"""

from __future__ import annotations

import html

import numpy as np
import pandas as pd

from sumo_ai2.records.schema import RunSummary
from sumo_ai2.report.driver_card import trust_line
from sumo_ai2.report.html_tables import fmt
from sumo_ai2.report.tables import findings_table

#: The calibration error above P = 0.1 a line calls fine (the report's target for a calibrated rule).
ECE_OK = 0.05


def analysed_window(summary: RunSummary) -> tuple[float, float]:
    """``(analysed seconds, simulation time the analysis began [s])``: a live run's ``analysis_rate`` (else its
    ``duration_s``), or all simulated time (an offline analysis)."""
    extra = summary.extra or {}
    analysed = (extra.get("analysis_rate") or {}).get("analysed_s") or extra.get("duration_s") or summary.simulated_s
    analysed = min(float(analysed), float(summary.simulated_s)) if summary.simulated_s else float(analysed)
    return analysed, max(0.0, float(summary.simulated_s) - analysed)


def _line(css: str, label: str, text: str) -> str:
    return f'<p class="{css} line"><b>{html.escape(label)}</b> {text}</p>'


def ece_above(reliability: dict, p_min: float = 0.1) -> float:
    """Expected calibration error over the pairs scored ``P >= p_min``: the count-weighted mean of
    ``|mean predicted - observed|`` over the reliability bins starting at or above ``p_min`` (a card's 10 bins on
    [0, 1] give 9 on [0.1, 1]; a card's own ``ece_p_ge_0.1`` is preferred where it has one); NaN when empty."""
    edges = np.asarray(reliability["edges"], float)[:-1]
    count = np.asarray(reliability["count"], float)
    gap = np.abs(np.asarray(reliability["mean_predicted"], float) - np.asarray(reliability["observed"], float))
    keep = (edges >= p_min - 1e-9) & (count > 0) & np.isfinite(gap)
    return float((count[keep] * gap[keep]).sum() / count[keep].sum()) if keep.any() else float("nan")


def _span(values: list[float]) -> str:
    values = [v for v in values if v is not None and np.isfinite(v)]
    if not values:
        return "NA"
    lo, hi = min(values), max(values)
    return f"{lo:.2f}" if abs(hi - lo) < 0.005 else f"{lo:.2f}-{hi:.2f}"


def validation_line(card: dict | None) -> str:
    """How far P(conflict) holds on held-out recordings: the rule's AUC against the 2-D TTC's, and its
    calibration error above P = 0.1 (``ece_p_ge_0.1`` of the card where it has one, else from its reliability
    bins); with a card ``calibration`` block, that of the recalibrated rule (cross-fitted), the raw beside it."""
    if not card or not card.get("validations"):
        return _line("warn", "Validation:", "this checkpoint has no validation card: nothing says how its "
                     "P(conflict) compares with what really happened (<code>sumo-ai2 validate</code>).")
    vals = card["validations"]
    rule = [v["scores"].get("rule", {}) for v in vals]
    raw = [r.get("ece_p_ge_0.1") for r in rule]
    raw = [float(e) if e is not None else ece_above(v["reliability"]["rule"]) for e, v in zip(raw, vals)]
    recal = [v["scores"].get("rule_recalibrated_crossfit", {}).get("ece_p_ge_0.1") for v in vals]
    recalibrated = bool(card.get("calibration")) and all(e is not None for e in recal)
    ece = [float(e) for e in recal] if recalibrated else raw
    worst = max((e for e in ece if np.isfinite(e)), default=float("nan"))
    verdict = ("calibrated" if worst <= ECE_OK else
               f"near calibrated (worst {worst:.3f} against the target {ECE_OK:g}): read P(conflict) as a frequency "
               f"to about ±{worst:.2f}" if recalibrated and worst <= 2 * ECE_OK else
               "over-confident: read P(conflict) as a ranking, not as a frequency")
    which = (f"P(conflict), recalibrated by the card's map (cross-fitted), has a calibration error (ECE) of "
             f"{_span(ece)} above P = 0.1 (raw {_span(raw)})" if recalibrated else
             f"above P = 0.1 its calibration error (ECE) is {_span(ece)}")
    text = (f"checkpoint {html.escape(str(card.get('checkpoint')))} on {len(vals)} held-out recordings ranks "
            f"realized near-misses with AUC {_span([r.get('auc') for r in rule])} (classic 2-D TTC "
            f"{_span([v['scores'].get('classic_ttc_2d', {}).get('auc') for v in vals])}); {which}: {verdict} "
            "(card below).")
    return _line("note" if worst <= ECE_OK else "warn", "Validation:", text)


def domain_line(domain: dict | None) -> str:
    """Whether the run is inside the predictor's training domain (``summary.json extra.domain``)."""
    if not domain:
        return _line("note", "Domain:", "not checked for this run (no network description).")
    if domain.get("inside", True):
        return _line("note", "Domain:", f"inside the predictor's training domain ("
                     f"{html.escape(str(domain.get('domain', 'as trained')))}).")
    used = ("the HF-TTC predictions are physics-only constant-acceleration modes" if
            domain.get("predictor") == "physics" else "the learnt model was used anyway")
    return _line("warn", "Domain:", "Outside the predictor's training domain: "
                 f"{html.escape('; '.join(domain.get('reasons', [])))}. Here {used}.")


def _safety_table(conflicts: pd.DataFrame, hours: float) -> str:
    """Rows = the two sets, columns = the categories; a cell: the rate, its interval and the count."""
    rates = findings_table(conflicts, hours)
    cats = list(dict.fromkeys(rates["category"]))
    head = "".join(f"<th>{html.escape(c.replace('<=', '≤'))}</th>" for c in ["conflict set", *cats])
    body = []
    for name, rows in rates.groupby("set", sort=False):
        cells = [f'<td data-label="conflict set">{html.escape(name)}</td>']
        for r in rows.itertuples():
            interval = "NA" if np.isnan(r.low) else f"{fmt(r.low)}-{fmt(r.high)}"
            cells.append(f'<td data-label="{html.escape(r.category.replace("<=", "≤"))}"><b>'
                         f"{fmt(r.per_vehicle_hour)}</b><br><small>{interval} · n = {r.conflicts}</small></td>")
        body.append(f"<tr>{''.join(cells)}</tr>")
    return (f'<table class="rates"><thead><tr>{head}</tr></thead><tbody>{"".join(body)}</tbody></table>'
            "<p class='small'>Per vehicle-hour analysed; below each rate its exact 95 % Poisson interval and the "
            "count. Severity: the smallest minimum HF-TTC over the host behaviours (HF-TTC set) or the lane TTC "
            "(classic set). One run: its conflicts are not independent events, so compare designs with "
            "replications (<code>sumo-ai2 compare</code>).</p>")


def _notes(summary: RunSummary) -> str:
    extra = summary.extra or {}
    out = "" if summary.complete else '<p class="warn">This run did not complete: its outputs are partial.</p>'
    source = extra.get("source")
    if source:  # an offline analysis of a recording (sumo-ai2 analyze): say once what the file could not give
        out += (f'<p class="note">Analysed offline from the {html.escape(source.get("kind", ""))} file '
                f'{html.escape(str(source.get("file", "")))}. Not in the file: '
                f"{html.escape('; '.join(source.get('missing', [])))}.</p>")
    persons = extra.get("persons")
    if persons:  # pedestrians and passengers are in SUMO's run but not in the analysis
        out += f'<p class="note">{html.escape(persons.get("note", ""))}</p>'
    return out


def hotspots_line(conflicts: pd.DataFrame, top: int = 5) -> str:
    """The busiest edges by conflicts, in one line."""
    if not len(conflicts):
        return "<p class='small'>No conflicts.</p>"
    counts = conflicts["edge"].fillna("").replace("", "(no edge)").value_counts().head(top)
    items = ", ".join(f"{html.escape(str(e))} {n}" for e, n in counts.items())
    return f"<p class='small'>Most conflicts (edge, count): {items}.</p>"


def first_screen(summary: RunSummary, conflicts: pd.DataFrame, network: pd.DataFrame | None,
                 card: dict | None, map_img: str) -> str:
    """The Findings section's first screen (module docstring); ``map_img``: the map's ``<img>`` (or "")."""
    hours = float(network["vehicle_seconds"].sum()) / 3600.0 if network is not None and len(network) else 0.0
    analysed, begin = analysed_window(summary)
    extra = summary.extra or {}
    window = (f"the {analysed:.0f} s analysed (simulation time {begin:.0f}-{summary.simulated_s:.0f} s, after the "
              "warm-up)" if begin > 0 else f"the {analysed:.0f} s analysed")
    head = (f"<p>{summary.vehicles} vehicles, {f'{hours:.1f}' if hours >= 1 else fmt(hours)} vehicle-hours over "
            f"{window}; {summary.conflicts} conflict{'' if summary.conflicts == 1 else 's'}. Details, parameters and "
            "versions in the appendix.</p>")
    traffic = trust_line(extra.get("drivers"))
    if not traffic and extra.get("source"):  # an offline analysis: the drivers are the recording's
        traffic = _line("note", "Traffic:", "recorded trajectories, not simulated: the drivers are real.")
    sure = validation_line(card) + domain_line(extra.get("domain")) + traffic
    where = "<h3>Where</h3>" + map_img + hotspots_line(conflicts) if map_img else ""
    return (f"<h2>Findings</h2>{_notes(summary)}{head}<h3>How safe: conflicts per vehicle-hour</h3>"
            f"{_safety_table(conflicts, hours)}<h3>How sure</h3>{sure}{where}")
