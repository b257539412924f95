"""The report's tables: reader's headers, no all-zero rows in ranked lists, no all-NA columns, formatted values,
the appendix filled; expected values are worked out here from the inputs, not from the helpers."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest
from lxml import html as lxml_html

from sumo_ai2.records.schema import RunSummary
from sumo_ai2.report.html_report import listing_frame, render_report
from sumo_ai2.report.html_tables import drop_na_columns, drop_zero_rows, flatten, fmt, header, html_table
from sumo_ai2.report.tables import conflicts_frame

from report_records import EXPOSED, freeway_events, freeway_lanes, freeway_stats


@pytest.mark.parametrize("column, want", [
    ("tit_s2", "TIT [s²]"), ("tet_s", "TET [s]"), ("expected_tet_s", "expected TET [s]"),
    ("conflicts_ttc_le_0.5s", "TTC ≤ 0.5 s"), ("conflicts_ttc_le_1s", "TTC ≤ 1 s"),
    ("conflicts_lane_change", "lane change"), ("min_hfttc_s_self_prediction", "min. HF-TTC self prediction [s]"),
    ("MaxDRAC", "max. DRAC [m/s²]"), ("vehicle_hours", "exposure [vehicle-h]"), ("some_new_column", "some new column"),
])
def test_headers_are_for_a_reader(column, want):
    assert header(column) == want


def test_zero_rows_and_na_columns_are_dropped():
    frame = pd.DataFrame({"edge": list("abcde"), "conflicts": [3, 0, 0, 1, 0], "tet_s": [0.0, 2.5, 0.0, 0.0, np.nan],
                          "PET": [np.nan] * 5, "TTC": [np.nan, 1.0, np.nan, np.nan, np.nan]})
    kept = drop_zero_rows(frame, ["conflicts", "tet_s"])
    assert list(kept["edge"]) == ["a", "b", "d"]  # c: both zero; e: zero and NA
    assert list(drop_na_columns(frame).columns) == ["edge", "conflicts", "tet_s", "TTC"]
    assert list(drop_na_columns(frame.iloc[:0]).columns) == list(frame.columns)  # an empty table keeps its header


@pytest.mark.parametrize("value, want", [
    (304.23507180699994, "304"), (14.2, "14.2"), (0.0816, "0.0816"), (3.0, "3"), (np.int64(1245288), "1,245,288"),
    (0.5, "0.5"), (math.inf, "∞"), (math.nan, "NA"), (pd.NA, "NA"), (None, "NA"), ([0.5, 1.0, 1.5], "0.5, 1, 1.5"),
    ([], "none"), (True, "yes"), ("eb_in", "eb_in"),
])
def test_values_are_formatted(value, want):
    assert fmt(value) == want


def test_flatten_and_html_table_label_every_cell():
    assert flatten({"a": {"b": 1, "c": {"d": [1, 2]}}, "e": {}, "f": "x"}) == {"a.b": 1, "a.c.d": [1, 2], "e": {},
                                                                              "f": "x"}
    doc = lxml_html.fromstring(html_table(pd.DataFrame({"tit_s2": [1.23456], "edge": ["wb_exit_peak.12"]})))
    assert [th.text_content() for th in doc.iter("th")] == ["TIT [s²]", "edge"]
    assert [(td.get("data-label"), td.text_content()) for td in doc.iter("td")] == [("TIT [s²]", "1.23"),
                                                                                    ("edge", "wb_exit_peak.12")]


@pytest.fixture(scope="module")
def freeway_page():
    """The report of the freeway: 30 + 12 conflicts on two edges, TTC exposure on the edges of ``EXPOSED``."""
    events, lanes = freeway_events(), freeway_lanes()
    stats = freeway_stats(events, lanes)
    extra = {"analysis_rate": {"analysed_s": 60.0}, "stats": {"nested": {"deep": 1.23456}},
             "analysis": {"rule": {"ttc_threshold_s": 3.0, "pet_threshold_s": 2.0},
                          "selection": {"hosts": {"share": 1.0, "ids": []}}, "horizon": {"behaviours": ["average"]}}}
    summary = RunSummary("freeway", 1, {"numpy": "2"}, simulated_s=480.0, wall_s=304.23507180699994, vehicles=900,
                         analysis_steps=120, conflicts=len(events), complete=True, extra=extra)
    page = render_report(summary, conflicts_frame(events), stats.to_frame(), stats.timeline_frame(), lanes)
    return events, lxml_html.fromstring(page)


def _table_after(doc, heading_start: str):
    head = next(h for h in doc.iter("h2", "h3") if h.text_content().startswith(heading_start))
    return next(el for sib in head.itersiblings() for el in [sib, *sib.iter("table")] if el.tag == "table")


def test_the_edge_ranking_has_no_zero_rows(freeway_page):
    """Ranked: the edges with a conflict or a time exposed to TTC <= TTC*, most conflicts first; none other."""
    events, doc = freeway_page
    per_edge = pd.Series([e.edge for e in events]).value_counts()
    lanes_on = {edge for edge, _, _ in freeway_lanes()}
    want = sorted(set(per_edge.index) | (set(EXPOSED) & lanes_on), key=lambda e: (-per_edge.get(e, 0), e))
    table = _table_after(doc, "Edges ranked")
    rows = [[td.text_content() for td in tr.iter("td")] for tr in table.iter("tr")][1:]
    heads = [th.text_content() for th in table.iter("th")]
    assert [r[0] for r in rows][:2] == want[:2] and sorted(r[0] for r in rows) == sorted(want)
    assert [int(r[heads.index("conflicts")]) for r in rows][:2] == [30, 12]
    assert not any("_" in h for h in heads) and "TIT [s²]" in heads


def test_the_listing_drops_columns_no_conflict_has(freeway_page):
    """The freeway's conflicts are all rear-end without PET (and, flagged by HF-TTC alone, without classic TTC):
    those columns go; what every conflict has stays."""
    events, doc = freeway_page
    heads = [th.text_content() for th in _table_after(doc, "Most critical").iter("th")]
    assert "PET [s]" not in heads and "ego" in heads and "max. DRAC [m/s²]" in heads
    frame = listing_frame(conflicts_frame(events))
    assert len(frame) == min(25, len(events)) and not frame.isna().all(axis=0).any()


def test_the_appendix_is_filled_and_formatted(freeway_page):
    """The analysis parameters, one table per part, and the run table without raw dicts or long floats."""
    _, doc = freeway_page
    params = {}
    head = next(h for h in doc.iter("h3") if h.text_content() == "Analysis parameters")
    for table in head.getnext().iter("table"):
        part = table.find(".//th").text_content()
        params.update({f"{part}.{tr[0].text_content()}": tr[1].text_content() for tr in table.iter("tr")
                       if tr[0].tag == "td"})
    assert params == {"rule.ttc_threshold_s": "3", "rule.pet_threshold_s": "2", "selection.hosts.share": "1",
                      "selection.hosts.ids": "none", "horizon.behaviours": "average"}
    run = {tr[0].text_content(): tr[1].text_content() for tr in _table_after(doc, "Appendix").iter("tr")
           if tr[0].tag == "td"}
    assert run["wall_s"] == "304" and run["option: stats.nested.deep"] == "1.23"
    assert not any(v.startswith("{") for v in run.values())
    hours = 120 * 0.5 * len(freeway_lanes()) / 3600.0  # one vehicle per lane for 60 s
    want = f"900 vehicles, {hours:.3g} vehicle-hours over the 60 s analysed (simulation time 420-480 s"
    assert want in doc.text_content()
