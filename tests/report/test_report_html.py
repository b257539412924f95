"""report.html is self-contained and renders in headless Chromium with every image decoded."""

from __future__ import annotations

import os
import re
import shutil
from pathlib import Path

import numpy as np
import pytest
from lxml import html as lxml_html

from sumo_ai2.report.compare import BaseRun, against_base
from sumo_ai2.report.html_report import render_report, write_report
from sumo_ai2.report.network_stats import NetworkStats, NetworkStatsConfig
from sumo_ai2.records.schema import RunSummary
from sumo_ai2.report.summary import collect_versions
from sumo_ai2.report.tables import conflicts_frame

from report_browser import needs_chromium, run_chromium

#: Marks every <img> with whether it decoded, once the page has loaded.
ERROR_SCRIPT = """<script>
window.__errors = 0;
window.addEventListener("error", () => { window.__errors += 1; }, true);
</script>"""

CHECK_SCRIPT = """<script>
window.addEventListener("load", () => {
  for (const img of document.images) img.setAttribute("data-ok", String(img.complete && img.naturalWidth > 0));
  document.body.setAttribute("data-images", String(document.images.length));
  document.body.setAttribute("data-errors", String(window.__errors));
});
</script>"""


def _stats(events) -> NetworkStats:
    stats = NetworkStats(NetworkStatsConfig(bin_s=60.0))
    rng = np.random.default_rng(5)
    for step in range(0, 3000, 5):  # 300 s, analysis every 0.5 s, 12 vehicles on two lanes
        n = 12
        ids = [f"v{step // 400 + i}" for i in range(n)]
        stats.add_step(step * 0.1, 0.5, ids, ["E0"] * n, [f"E0_{i % 2}" for i in range(n)],
                       rng.uniform(0.5, 8.0, n), rng.uniform(0.0, 0.4, n))
    stats.add_conflicts(events)
    return stats


#: What a live run's summary.json says beyond the counts: the analysed window (the last 300 s of 480 s), the
#: domain verdict, the drivers' verdict and the analysis parameters (nested, as dataclasses.asdict writes them).
EXTRA = {"duration_s": 300.0, "analysis_rate": {"window_wall_s": 41.0, "analysed_s": 300.0},
         "domain": {"inside": True, "reasons": [], "domain": "synthetic two-lane road", "predictor": "model"},
         "drivers": {"verdict": "partly calibrated", "note": "10 % of the vehicles (truck) were never calibrated."},
         "analysis": {"rule": {"ttc_threshold_s": 3.0, "p_conflict_level": 0.5},
                      "selection": {"hosts": {"share": 1.0, "edges": []}, "radius_m": 60.0},
                      "horizon": {"behaviours": ["self_prediction", "average"]}}}


@pytest.fixture(scope="module")
def report(tmp_path_factory, events, lane_shapes, make_snapshot) -> Path:
    stats = _stats(events)
    summary = RunSummary("synthetic two-lane road", 3, collect_versions(), simulated_s=480.0, wall_s=304.23507180699994,
                         vehicles=19, analysis_steps=600, conflicts=len(events), complete=True, extra=EXTRA)
    path = tmp_path_factory.mktemp("report") / "report.html"
    against = ("runs/base", against_base(BaseRun(Path("runs/base"), BASE_TOTALS), stats.to_frame()))
    write_report(path, summary, conflicts_frame(events), stats.to_frame(), stats.timeline_frame(), lane_shapes,
                 [make_snapshot(12.0), make_snapshot(40.0, host_speed=28.0)], validation_card=shipped_card(),
                 against_base=against)
    return path


#: A base run's totals (``--base``): 2 vehicle-hours with 9 conflicts.
BASE_TOTALS = {"vehicle_hours": 2.0, "conflicts": 9.0, "conflicts_rear_end": 6.0, "conflicts_lane_change": 3.0,
               "conflicts_crossing": 0.0, "tet_s": 40.0, "tit_s2": 20.0, "expected_tet_s": 10.0}


def shipped_card():
    from sumo_ai2.predict.checkpoint import resolve
    from sumo_ai2.predict.model_card import card_path, load_card

    return load_card(card_path(resolve("highway")))


def _table_after(heading) -> "lxml_html.HtmlElement":
    """The first table after ``heading`` in document order."""
    return next(el for el in heading.itersiblings() for el in [el, *el.iter("table")] if el.tag == "table")


def _rows(table) -> dict[str, list[str]]:
    """First cell -> the other cells, of every body row."""
    return {tr[0].text_content(): [td.text_content() for td in tr[1:]] for tr in table.iter("tr") if tr[0].tag == "td"}


def test_the_report_says_how_far_to_trust_p_conflict(report):
    """The shipped checkpoint's validation card, one column per held-out data set: AUCs as in the card, and the
    ECE over the pairs scored P >= 0.1 recomputed here from the card's reliability bins."""
    doc = lxml_html.fromstring(report.read_text())
    (h2,) = [h for h in doc.iter("h2") if h.text_content().startswith("How far to trust")]
    rows = _rows(_table_after(h2))
    card = shipped_card()["validations"]
    assert len(rows["AUC, rule"]) == len(card) >= 2
    for k, entry in enumerate(card):
        assert float(rows["AUC, rule"][k]) == pytest.approx(entry["scores"]["rule"]["auc"], rel=1e-3)
        assert float(rows["AUC, rule"][k]) > float(rows["AUC, classic 2-D TTC"][k])  # ranks better than 2-D TTC
        assert int(rows["pairs [count]"][k].replace(",", "")) == entry["pairs"]
        rel = entry["reliability"]["rule"]
        bins = [(n, abs(p - o)) for lo, n, p, o in zip(rel["edges"], rel["count"], rel["mean_predicted"],
                                                      rel["observed"]) if lo >= 0.1 - 1e-9 and n > 0]
        want = sum(n * g for n, g in bins) / sum(n for n, _ in bins)
        want = entry["scores"]["rule"].get("ece_p_ge_0.1", want)  # the card's own (10 bins on [0.1, 1])
        assert float(rows["ECE, rule (pairs with P ≥ 0.1)"][k]) == pytest.approx(want, rel=5e-3)
        got = float(rows["ECE, recalibrated rule (P ≥ 0.1, cross-fitted)"][k])
        assert got == pytest.approx(entry["scores"]["rule_recalibrated_crossfit"]["ece_p_ge_0.1"], rel=5e-3)
    names = [li.text_content() for li in h2.getparent().iter("li")]
    assert names == [entry["label"] for entry in card]  # the sets' full names, not cut in a legend


def test_self_contained(report):
    text = report.read_text()
    assert "http://" not in text and "https://" not in text
    assert re.search(r"""(src|href)=["'](?!data:)""", text) is None
    doc = lxml_html.fromstring(text)
    srcs = [img.get("src") for img in doc.iter("img")]
    assert len(srcs) == 3 + 2 * 3  # reliability, map, time series; per pair trajectories, incidence, distributions
    assert all(s.startswith("data:image/png;base64,") for s in srcs)
    assert "Conflict summary (SSAM style)" in text and "crossing" in text


@needs_chromium
def test_renders_in_chromium_with_all_images(report, tmp_path):
    checked = tmp_path / "checked.html"
    checked.write_text(report.read_text().replace("<head>", "<head>" + ERROR_SCRIPT, 1)
                       .replace("</body>", CHECK_SCRIPT + "</body>"))
    dom = run_chromium(tmp_path, "--dump-dom", checked.as_uri()).stdout
    doc = lxml_html.fromstring(dom)
    imgs = list(doc.iter("img"))
    assert doc.body.get("data-images") == "9" and len(imgs) == 9
    assert [img.get("data-ok") for img in imgs] == ["true"] * 9
    assert doc.body.get("data-errors") == "0"  # no script or resource error on the page
    alts = [img.get("alt") for img in imgs]
    assert all(alts) and len(set(alts)) == len(alts)  # every image says what it is
    shot = tmp_path / "report.png"
    run_chromium(tmp_path, f"--screenshot={shot}", "--window-size=1200,3000", report.as_uri())
    import matplotlib.image

    pixels = matplotlib.image.imread(shot)
    assert pixels.shape[:2] == (3000, 1200)
    assert pixels[..., :3].std() > 0.05  # not a blank page
    if os.environ.get("SUMO_AI2_KEEP_SCREENSHOT"):  # a path: keep the screenshot for a person to look at
        shutil.copy(shot, os.environ["SUMO_AI2_KEEP_SCREENSHOT"])


def test_empty_run_renders(lane_shapes):
    summary = RunSummary("empty", 0, {}, complete=False)
    text = render_report(summary, conflicts_frame([]), lanes=lane_shapes)
    assert "did not complete" in text and "No conflicts." in text and "has no validation card" in text
    assert text.count("<img") == 1


def test_the_first_screen_holds_the_rates_with_intervals(report, events):
    """How safe: per conflict set and category the rate per vehicle-hour (12 vehicles for 300 s: 1 vehicle-hour),
    its exact 95 % interval (Garwood, recomputed here from gamma quantiles) and the count; the line above says
    the analysed window (300 s of the 480 s simulated), not the whole simulated time."""
    from scipy import stats

    doc = lxml_html.fromstring(report.read_text())
    h2 = [h.text_content() for h in doc.iter("h2")]
    assert h2[0] == "Findings" and h2[-1].startswith("Appendix")
    assert next(doc.iter("img")).get("alt") == "network map of conflicts"
    table = next(doc.iter("table"))
    heads = [th.text_content() for th in table.iter("th")]
    assert heads == ["conflict set", "all conflicts", "rear-end", "lane-change", "crossing", "TTC ≤ 0.5 s",
                     "TTC ≤ 1 s", "TTC ≤ 1.5 s"]
    cells = {tr[0].text_content(): tr[1:] for tr in table.iter("tr") if tr[0].tag == "td"}
    hours = 12 * 300.0 / 3600.0
    hf = [e for e in events if e.criterion in ("hfttc", "both")]
    want = {"all conflicts": len(hf), "rear-end": sum(e.conflict_angle_deg < 30 for e in hf),
            "crossing": sum(e.conflict_angle_deg > 85 for e in hf),
            "TTC ≤ 1 s": sum(min(e.min_hfttc_s.values()) <= 1.0 for e in hf)}
    assert min(want.values()) >= 1 and want["rear-end"] < want["all conflicts"]
    for cat, n in want.items():
        td = cells["HF-TTC set"][heads.index(cat) - 1]
        assert td.get("data-label") == cat  # a phone-width page labels each cell
        lo, hi, count = re.fullmatch(r"([0-9.]+)-([0-9.]+) · n = (\d+)", td.find("small").text_content()).groups()
        low, high = stats.gamma.ppf(0.025, n) / hours, stats.gamma.ppf(0.975, n + 1) / hours
        assert int(count) == n and float(td.find("b").text_content()) == pytest.approx(n / hours, rel=2e-3)
        assert float(lo) == pytest.approx(low, rel=5e-3) and float(hi) == pytest.approx(high, rel=5e-3)
    text = doc.text_content()
    assert "19 vehicles, 1.0 vehicle-hours over the 300 s analysed (simulation time 180-480 s" in text


def test_every_plot_axis_says_its_unit(events, lane_shapes, make_snapshot, tmp_path, monkeypatch):
    """Every labelled axis of every figure in the report (colour bars included) names its unit in brackets."""
    import matplotlib.figure

    labels = []
    save = matplotlib.figure.Figure.savefig

    def record(fig, *args, **kwargs):
        for ax in fig.axes:
            labels.extend(label for label in (ax.get_xlabel(), ax.get_ylabel()) if label)
        return save(fig, *args, **kwargs)

    monkeypatch.setattr(matplotlib.figure.Figure, "savefig", record)
    stats = _stats(events)
    summary = RunSummary("units", 3, collect_versions(), simulated_s=300.0, vehicles=19, conflicts=len(events),
                         complete=True)
    write_report(tmp_path / "report.html", summary, conflicts_frame(events), stats.to_frame(),
                 stats.timeline_frame(), lane_shapes, [make_snapshot(12.0)], validation_card=shipped_card())
    assert len(labels) >= 10
    assert all(re.search(r"\[[^\]]+\]", label) for label in labels), [lb for lb in labels
                                                                       if not re.search(r"\[[^\]]+\]", lb)]


def test_the_findings_say_what_changed_against_the_base_run(report, events):
    """``--base``: rates per vehicle-hour of this run (12 vehicles for 300 s: 1 vehicle-hour) and of the base
    (9 conflicts in 2 vehicle-hours), their ratio and the exact conditional Poisson p, recomputed here from the
    binomial: given n conflicts in all, this run's count is Binomial(n, 1 / 3) when the rates are equal."""
    from scipy import stats

    doc = lxml_html.fromstring(report.read_text())
    h3 = next(h for h in doc.iter("h3") if h.text_content().startswith("Against the base run"))
    first_img, second_h2 = next(doc.iter("img")), [h for h in doc.iter("h2")][1]
    body = list(doc.body)
    assert body.index(first_img) < body.index(h3) < body.index(second_h2)  # in the findings, after the map
    rows = _rows(_table_after(h3))
    n_b = len(events)
    base, this, ratio, _ci, p = rows["conflicts"]
    assert float(base) == pytest.approx(4.5) and float(this) == pytest.approx(n_b / 1.0, abs=1e-3)
    assert float(ratio) == pytest.approx(n_b / 4.5, abs=0.01)
    x = stats.binom(9 + n_b, 1.0 / 3.0)
    want = min(1.0, 2 * min(x.cdf(n_b), x.sf(n_b - 1)))
    assert float(p) == pytest.approx(want, abs=1e-3)
    assert float(rows["TET [s]"][0]) == pytest.approx(20.0)


def test_how_sure_says_outside_the_domain_and_offline_traffic(lane_shapes):
    """An offline analysis outside the domain: the domain line warns and names the reasons, the traffic line says
    the drivers are the recording's, and a checkpoint without a card says so."""
    extra = {"domain": {"inside": False, "reasons": ["traffic lights"], "predictor": "physics"},
             "source": {"kind": "NGSIM", "file": "i80.csv", "missing": ["traffic-light states"]}}
    page = render_report(RunSummary("offline", 0, {}, simulated_s=60.0, extra=extra, complete=True),
                         conflicts_frame([]), lanes=lane_shapes)
    lines = {p.find("b").text_content(): (p.get("class"), p.text_content())
             for p in lxml_html.fromstring(page).iter("p") if "line" in (p.get("class") or "").split()}
    assert list(lines) == ["Validation:", "Domain:", "Traffic:"]
    assert lines["Domain:"][0] == "warn line" and "Outside the predictor's training domain: traffic lights" in \
        lines["Domain:"][1] and "physics-only" in lines["Domain:"][1]
    assert lines["Validation:"][0] == "warn line" and "no validation card" in lines["Validation:"][1]
    assert lines["Traffic:"] == ("note line", "Traffic: recorded trajectories, not simulated: the drivers are real.")


def test_validation_line_reads_the_recalibrated_ece_where_the_card_has_a_map():
    """With a ``calibration`` block the first screen's line gives the cross-fitted ECE of the recalibrated rule
    (the card's spread of ``rule_recalibrated_crossfit``), the raw beside it; without one the raw."""
    from sumo_ai2.report.first_screen import validation_line

    card = shipped_card()
    cross = sorted(v["scores"]["rule_recalibrated_crossfit"]["ece_p_ge_0.1"] for v in card["validations"])
    raw = sorted(v["scores"]["rule"]["ece_p_ge_0.1"] for v in card["validations"])
    line = validation_line(card)
    assert "recalibrated" in line and f"{cross[0]:.2f}-{cross[-1]:.2f} above P = 0.1 (raw {raw[0]:.2f}-{raw[-1]:.2f})" in line
    assert ("calibrated" if cross[-1] <= 0.05 else f"near calibrated (worst {cross[-1]:.3f}") in line
    bare = validation_line({k: v for k, v in card.items() if k != "calibration"})
    assert "recalibrated" not in bare and f"{raw[0]:.2f}-{raw[-1]:.2f}" in bare and "over-confident" in bare
