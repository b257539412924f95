"""report.html laid out by headless Chromium: the first screen (1400 x 900) holds how safe, how sure and where,
and no table or figure runs past the page at 1400 px nor at a phone's 390 px.

Two pages: a 5 km freeway (two directions of three lanes, a ramp each; the map is a straightened strip) with
long vehicle ids, and the crossroad of the other report tests (a fitted map). ``SUMO_AI2_KEEP_SCREENSHOT=DIR``
keeps the screenshots (first screen and whole page at each width) for a person to look at.
"""

from __future__ import annotations

import os
import shutil

import pytest

from sumo_ai2.records.schema import RunSummary
from sumo_ai2.report.driver_card import load_record
from sumo_ai2.report.html_report import write_report
from sumo_ai2.report.summary import collect_versions
from sumo_ai2.report.tables import conflicts_frame

from report_records import freeway_events, freeway_lanes, freeway_stats
from report_browser import measure, needs_chromium, screenshot

WIDTHS = {"desktop": (1400, 900), "phone": (390, 844)}


def _page(tmp_path, name, events, lanes, snapshots, card) -> object:
    stats = freeway_stats(events, lanes)
    extra = {"duration_s": 60.0, "analysis_rate": {"analysed_s": 60.0},
             "domain": {"inside": True, "domain": "a divided motorway"},
             "drivers": {"verdict": "calibrated", "note": "every vehicle type was calibrated.",
                         "records": {"routes/calibration/safety.json": 900}},
             "analysis": {"rule": {"ttc_threshold_s": 3.0}, "horizon": {"behaviours": ["self_prediction", "average"]}}}
    summary = RunSummary(name, 1, collect_versions(), simulated_s=480.0, wall_s=304.23507180699994, vehicles=900,
                         analysis_steps=120, conflicts=len(events), complete=True, extra=extra)
    path = tmp_path / f"{name}.html"
    write_report(path, summary, conflicts_frame(events), stats.to_frame(), stats.timeline_frame(), lanes, snapshots,
                 validation_card=card, driver_record=load_record(extra["drivers"]))
    return path


@pytest.fixture(scope="module", params=["freeway", "crossroad"])
def page(request, tmp_path_factory, events, lane_shapes, make_snapshot, validation_card):
    tmp = tmp_path_factory.mktemp(request.param)
    if request.param == "freeway":
        return _page(tmp, "freeway", freeway_events(), freeway_lanes(), [make_snapshot(431.0)],
                     validation_card)
    return _page(tmp, "crossroad", events, lane_shapes, [make_snapshot(12.0)], validation_card)


@needs_chromium
def test_the_first_screen_holds_how_safe_how_sure_and_where(page, tmp_path):
    """At 1400 x 900 the rates table, the three trust lines (validation, domain, traffic) and the whole map end
    above the fold."""
    m = measure(page, tmp_path, *WIDTHS["desktop"])
    assert m["vw"] == 1400 and m["vh"] == 900
    assert [label for label, _ in m["lines"][:3]] == ["Validation", "Domain", "Traffic"]
    bottoms = [*m["rates"], *m["map"], *(b for _, b in m["lines"][:3])]
    assert len(bottoms) == 5 and max(bottoms) <= 900, m
    assert "How real the simulated traffic is" in page.read_text()  # the drivers' card is on the page measured


@needs_chromium
@pytest.mark.parametrize("device", WIDTHS)
def test_no_table_or_figure_runs_past_the_page(page, tmp_path, device):
    """Every table and image fits the viewport (none scrolls inside) and the page has no horizontal scroll."""
    width, height = WIDTHS[device]
    m = measure(page, tmp_path, width, height)
    assert m["vw"] == width
    assert m["overflow"] == [] and m["page"] <= width, m
    keep = os.environ.get("SUMO_AI2_KEEP_SCREENSHOT")
    if keep and os.path.isdir(keep):
        for h in (height, 9000):
            shutil.copy(screenshot(page, tmp_path, width, h), keep)
