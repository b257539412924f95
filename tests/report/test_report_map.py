"""Where: a long corridor is straightened (position along the road against the lane, a strip per direction),
other networks keep their shape; conflicts are counted per segment and lane, none lost or misplaced."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from sumo_ai2.report import corridor
from sumo_ai2.report.map_plot import plot_network_map
from sumo_ai2.report.tables import conflicts_frame

from report_records import freeway_events, freeway_lanes, lanes


def test_a_freeway_is_a_corridor_and_a_crossroad_is_not():
    axis = corridor.principal_axis(freeway_lanes())
    assert axis.aspect >= corridor.CORRIDOR_ASPECT and abs(axis.u[0]) == pytest.approx(1.0, abs=1e-4)
    assert axis.length_m == pytest.approx(5000.0, rel=1e-4)
    assert (axis.heading(1), axis.heading(-1)) == ("eastbound", "westbound")
    assert corridor.principal_axis(lanes()).aspect < corridor.CORRIDOR_ASPECT  # 800 m by 400 m


def test_lanes_are_counted_from_the_median_and_ramps_get_their_own_row():
    lanes_ = freeway_lanes()
    table = corridor.lane_table(lanes_, corridor.principal_axis(lanes_)).set_index("lane")
    for lane, (direction, row, side) in {"eb_main_0_2": (1, 0, False), "eb_main_1_0": (1, 2, False),
                                         "wb_main_2_2": (-1, 0, False), "wb_main_0_1": (-1, 1, False),
                                         "eb_on_0": (1, 3, True), "wb_on_0": (-1, 3, True)}.items():
        assert (table.loc[lane, "direction"], table.loc[lane, "row"], table.loc[lane, "side"]) == (direction, row,
                                                                                                     side), lane
    assert table.loc["wb_main_0_0", ["s0", "s1"]].tolist() == pytest.approx([3000.0, 5000.0], abs=0.5)


def test_conflicts_land_on_their_lane_or_the_nearest_drawn_one():
    lanes_ = freeway_lanes()
    axis = corridor.principal_axis(lanes_)
    table = corridor.lane_table(lanes_, axis)
    events = freeway_events()
    frame = conflicts_frame(events)
    frame.loc[0, "lane"] = ":junction_0_0"  # a junction's internal lane: not drawn, placed by its position
    frame.loc[0, ["xMinTTC", "yMinTTC"]] = [2500.0, 7.0]  # beside westbound lane 2 (y = 7.4)
    frame.loc[1, ["xMinTTC", "yMinTTC", "FirstX", "FirstY"]] = np.nan  # nowhere: left off the map
    placed = corridor.place_on_corridor(frame, lanes_, axis, table)
    assert len(placed) == len(events) - 1
    assert tuple(placed.iloc[0][["direction", "row"]]) == (-1, 1)
    assert placed.iloc[0]["s"] == pytest.approx(2500.0, abs=0.5)
    east = placed.iloc[1:29]
    assert (east["direction"] == 1).all() and (east["row"] == 1).all()
    np.testing.assert_allclose(east["s"], [3600.0 + 5.0 * k for k in range(2, 30)], atol=0.5)
    cells = corridor.counts_per_cell(placed.assign(seg=np.floor(placed["s"] / 100.0)), ["direction", "row", "seg"])
    assert cells["count"].sum() == len(placed)
    want = pd.Series(np.floor(placed["s"] / 100.0)).groupby([placed["direction"], placed["row"]]).nunique().sum()
    assert cells.groupby(["direction", "row", "seg"]).ngroups == want


@pytest.mark.parametrize("length, want", [(5000.0, 100.0), (800.0, 20.0), (100.0, 10.0), (1e6, 5000.0)])
def test_segments_stay_few(length, want):
    assert corridor.segment_m(length) == want


def test_both_maps_draw(monkeypatch):
    """The freeway draws as two strips (one per direction), the crossroad as one map with equal axes."""
    import matplotlib.figure

    seen = []
    save = matplotlib.figure.Figure.savefig

    def record(fig, *args, **kwargs):
        seen.append([(ax.get_aspect(), ax.get_ylabel()) for ax in fig.axes if ax.get_ylabel()])
        return save(fig, *args, **kwargs)

    monkeypatch.setattr(matplotlib.figure.Figure, "savefig", record)
    plot_network_map(freeway_lanes(), conflicts_frame(freeway_events()))
    plot_network_map(lanes(), None)
    strips, fitted = seen
    assert [label.split("\n")[0] for _, label in strips] == ["westbound", "eastbound"]
    assert fitted[0] == (1.0, "y [m]")
