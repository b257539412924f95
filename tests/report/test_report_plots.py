"""The pair and calibration figures show what they draw: no behaviour's ambient modes hidden under another's,
and the reliability diagram's legend whole, inside the figure."""

from __future__ import annotations

import dataclasses

import matplotlib.figure
import numpy as np
import pytest

from sumo_ai2.report import plots


def _with_traditional(snap):
    """The snapshot with a fourth behaviour, ``traditional``, whose plan and modes are those of the last one (all
    four behaviours' ambient modes coincide, as the shipped scenes' often do)."""
    more = lambda a: np.concatenate([a, a[-1:]], axis=0)  # noqa: E731
    return dataclasses.replace(snap, behaviours=(*snap.behaviours, "traditional"), probability=more(snap.probability),
                               host_plans_xy_m=more(snap.host_plans_xy_m), hfttc_s=more(snap.hfttc_s),
                               ambient_modes_xy_m=more(snap.ambient_modes_xy_m))


@pytest.fixture()
def drawn(monkeypatch):
    """The figures rendered, each with the renderer that drew it when it was saved."""
    figures = []
    save = matplotlib.figure.Figure.savefig

    def record(fig, *args, **kwargs):
        out = save(fig, *args, **kwargs)
        figures.append((fig, fig.canvas.get_renderer()))
        return out

    monkeypatch.setattr(matplotlib.figure.Figure, "savefig", record)
    return figures


def test_no_behaviour_hides_another(pair_snapshot, drawn):
    """Where the behaviours' ambient modes coincide, each one drawn above another is thinner than it (so the one
    below still shows around it), and ``traditional`` is the lowest, dashed and grey."""
    snap = _with_traditional(pair_snapshot)
    plots.plot_pair_trajectories(snap)
    (ax,) = drawn[0][0].axes
    styles = plots.behaviour_styles(snap.behaviours)
    per_mode = {}  # (mode, behaviour) -> the line drawing that ambient mode
    for line in ax.get_lines():
        for b in range(len(snap.behaviours)):
            for m in range(snap.num_modes):
                if line.get_xydata().shape == snap.ambient_modes_xy_m[b, m].shape and np.array_equal(
                        line.get_xydata(), snap.ambient_modes_xy_m[b, m]) and line.get_zorder() == styles[b]["zorder"] \
                        and line.get_color() == styles[b]["color"]:
                    per_mode[(m, b)] = line
    assert len(per_mode) == snap.num_modes * len(snap.behaviours)
    for m in range(snap.num_modes):
        stack = sorted((per_mode[(m, b)] for b in range(len(snap.behaviours))), key=lambda ln: ln.get_zorder())
        widths = [ln.get_linewidth() for ln in stack]
        assert widths == sorted(widths, reverse=True) and len(set(widths)) == len(widths)  # lower = wider
        assert stack[0] is per_mode[(m, 3)] and stack[0].get_linestyle() == "--"
        assert all(ln.get_linestyle() == "-" for ln in stack[1:])
        assert min(ln.get_alpha() for ln in stack) >= 0.3  # even an unlikely mode stays visible


def test_the_reliability_legend_is_whole(validation_card, drawn):
    """Each score's legend entry is its whole name with its ECE, and the legend lies inside the figure."""
    rel = {f"set {k + 1}": v["reliability"]["rule"] for k, v in enumerate(validation_card["validations"])}
    plots.plot_reliability(rel)
    fig, renderer = drawn[0]
    legend = fig.axes[0].get_legend()
    texts = [t.get_text() for t in legend.get_texts()]
    assert texts[1:] == [f"{name} (ECE {r['ece']:.3f})" for name, r in rel.items()]
    box, page = legend.get_window_extent(renderer), fig.get_window_extent(renderer)
    assert page.x0 <= box.x0 and box.x1 <= page.x1 and page.y0 <= box.y0 and box.y1 <= page.y1


def test_the_time_series_spans_the_analysed_window(drawn):
    """The freeway's 60 s analysed from 420 s in 10 s bins: the axis runs 7-8 min, the markers sit at the bins'
    centres and the bars (conflicts per bin: 30 + 12 from 430 s to 471 s) let them show through."""
    from report_records import freeway_events, freeway_lanes, freeway_stats

    timeline = freeway_stats(freeway_events(), freeway_lanes()).timeline_frame()
    plots.plot_timeline(timeline)
    fig, _ = drawn[0]
    top, bottom, right = fig.axes
    assert bottom.get_xlim() == pytest.approx((7.0, 8.0))
    centres = (np.arange(420.0, 480.0, 10.0) + 5.0) / 60.0
    (tet, _expected) = right.get_lines()
    np.testing.assert_allclose(tet.get_xdata(), centres)
    bars = bottom.patches
    assert [round(b.get_height()) for b in bars] == [0, 10, 10, 10, 10, 2] and all(b.get_alpha() < 1 for b in bars)
