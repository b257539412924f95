"""network.parquet accumulator against a hand computation.

TET = sum dt over vehicle-steps with 0 <= TTC <= TTC*; TIT = sum (TTC* - TTC) dt over the same steps;
expected TET = sum P(HF-TTC <= TTC*) dt (Minderhoud & Bovy 2001). TTC* = 3 s, dt = 0.1 s, bins of 10 s.
"""

from __future__ import annotations

import math

import pandas as pd
import pyarrow.parquet as pq
import pytest

from sumo_ai2.report.network_stats import NetworkStats, NetworkStatsConfig
from sumo_ai2.records.schema import FORMAT_KEY, NETWORK_FORMAT
from sumo_ai2.report.tables import write_parquet

NAN, INF = math.nan, math.inf


@pytest.fixture()
def stats(make_rear_end, events) -> NetworkStats:
    s = NetworkStats(NetworkStatsConfig(bin_s=10.0, ttc_star_s=3.0))
    s.add_step(0.0, 0.1, ["a", "b", "c"], ["E0"] * 3, ["E0_0", "E0_0", "E0_1"], [1.0, 3.0, NAN], [0.5, 0.2, NAN],
               [20.0, 10.0, 5.0])
    s.add_step(0.1, 0.1, ["a", "b", "c"], ["E0"] * 3, ["E0_0", "E0_0", "E0_1"], [0.0, 4.0, 2.5], [0.6, 0.0, 0.1],
               [22.0, 10.0, 5.0])
    s.add_step(10.0, 0.1, ["a", "d"], ["E0", "E0"], ["E0_1", "E0_0"], [-0.5, INF])
    s.add_conflicts([make_rear_end(0, 2.8, 25.0, 18.0, 5.0),  # TTC 0.4 s at t = 5 s on E0_0
                     make_rear_end(1, 9.8, 25.0, 18.0, 12.0),  # TTC 1.4 s at t = 12 s
                     events[-1]])  # crossing, TTC 1.2 s at t = 250 s on E1_0
    return s


def _row(frame: pd.DataFrame, lane: str, b: int) -> pd.Series:
    rows = frame[(frame["lane"] == lane) & (frame["bin"] == b)]
    assert len(rows) == 1
    return rows.iloc[0]


def test_tet_tit_by_hand(stats):
    frame = stats.to_frame()
    r = _row(frame, "E0_0", 0)  # exposed: a (1.0), b (3.0, inclusive), a (0.0)
    assert r["tet_s"] == pytest.approx(3 * 0.1)
    assert r["tit_s2"] == pytest.approx(((3 - 1.0) + (3 - 3.0) + (3 - 0.0)) * 0.1)
    assert r["expected_tet_s"] == pytest.approx((0.5 + 0.2 + 0.6 + 0.0) * 0.1)
    assert r["vehicle_seconds"] == pytest.approx(0.4)
    assert r["vehicles"] == 2
    r = _row(frame, "E0_1", 0)  # c: NaN (undefined), then 2.5
    assert (r["tet_s"], r["tit_s2"], r["expected_tet_s"]) == pytest.approx((0.1, 0.05, 0.01))
    assert r["vehicles"] == 1 and r["edge"] == "E0"
    r = _row(frame, "E0_1", 1)  # negative TTC is not exposure
    assert r["tet_s"] == 0.0 and r["vehicles"] == 1
    assert _row(frame, "E0_0", 1)["tet_s"] == 0.0  # inf TTC neither


def test_distance_travelled_is_speed_times_step(stats):
    """vehicle_metres = sum v dt per lane and bin; a step given without speeds makes its rows unknown (NaN)."""
    frame = stats.to_frame()
    assert _row(frame, "E0_0", 0)["vehicle_metres"] == pytest.approx((20.0 + 10.0 + 22.0 + 10.0) * 0.1)
    assert _row(frame, "E0_1", 0)["vehicle_metres"] == pytest.approx((5.0 + 5.0) * 0.1)
    assert math.isnan(_row(frame, "E0_0", 1)["vehicle_metres"])


def test_conflict_counts(stats):
    frame = stats.to_frame()
    r = _row(frame, "E0_0", 0)
    assert (r["conflicts"], r["conflicts_rear_end"], r["conflicts_ttc_le_0.5s"], r["conflicts_ttc_le_1.5s"]) == \
        (1, 1, 1, 1)
    r = _row(frame, "E0_0", 1)
    assert (r["conflicts"], r["conflicts_ttc_le_0.5s"], r["conflicts_ttc_le_1s"], r["conflicts_ttc_le_1.5s"]) == \
        (1, 0, 0, 1)
    r = _row(frame, "E1_0", 25)  # a conflict where no step was recorded
    assert (r["conflicts"], r["conflicts_crossing"], r["vehicles"], r["t_begin_s"], r["t_end_s"]) == \
        (1, 1, 0, 250.0, 260.0)
    assert frame["conflicts"].sum() == 3
    assert list(frame["bin"]) == sorted(frame["bin"])


def test_timeline_counts_distinct_vehicles(stats):
    tl = stats.timeline_frame().set_index("bin")
    assert tl.loc[0, "vehicles"] == 3 and tl.loc[1, "vehicles"] == 2 and tl.loc[25, "vehicles"] == 0
    assert tl.loc[0, "tet_s"] == pytest.approx(0.4)
    assert tl["conflicts"].sum() == 3


def test_closed_bins_release_their_id_sets(stats):
    assert {k[2] for k in stats._open} == {1}
    with pytest.raises(ValueError, match="closed"):
        stats.add_step(5.0, 0.1, ["a"], ["E0"], ["E0_0"], [1.0])


def test_written_parquet(stats, tmp_path):
    path = tmp_path / "network.parquet"
    write_parquet(path, stats.to_frame(), NETWORK_FORMAT)
    back = pd.read_parquet(path)
    pd.testing.assert_frame_equal(back, stats.to_frame(), check_dtype=False)
    assert pq.read_schema(path).metadata[FORMAT_KEY.encode()] == NETWORK_FORMAT.encode()
