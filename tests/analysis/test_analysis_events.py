"""Conflict events: both views of a pair merge, gaps split, extremes keep their times."""

import math

import numpy as np
import pytest

from sumo_ai2.analysis.config import ConflictRule
from sumo_ai2.analysis.events import EventTracker, PairObservation, encounter_code
from sumo_ai2.records.schema import EncounterType


def obs(t, host="a", amb="b", ttc=2.0, p=(0.6, 0.2), drac=1.0, heading_amb=0.0, accel=0.0, x=0.0, ahead=True):
    return PairObservation(
        time_s=t, host=host, ambient=amb, host_xyz_m=np.array([x, 0.0, 1.0]),
        amb_xyz_m=np.array([x + 30.0, 0.0, 1.0]), host_heading_rad=0.0,
        amb_heading_rad=heading_amb, host_vel_mps=np.array([20.0, 0.0]), amb_vel_mps=np.array([10.0, 0.0]),
        host_accel_mps2=accel, host_size_m=np.array([4.5, 1.8]), amb_size_m=np.array([4.5, 1.8]),
        edge="e", lane="e_0", lane_pos_m=x, ambient_ahead=ahead, ttc_s=ttc, drac_mps2=drac, pet_s=math.nan,
        behaviours=("average", "traditional"), hfttc_s=np.array([[1.5, np.inf], [2.5, 4.0]]),
        prob=np.array([[0.6, 0.4], [0.5, 0.5]]), p_threshold=np.array(p), amb_lane="e_0")


def test_both_views_of_a_pair_make_one_event():
    tr = EventTracker(ConflictRule(merge_gap_s=1.0))
    tr.observe(obs(10.0, ttc=2.5))
    tr.observe(obs(10.0, host="b", amb="a", ttc=2.4, p=(0.3, 0.1)))
    tr.observe(obs(10.5, ttc=1.8, drac=4.0, x=10.0))
    tr.observe(obs(11.0, ttc=2.2, p=(0.9, 0.0), drac=3.5, x=20.0, accel=-3.0))
    assert len(tr) == 1
    (ev,) = tr.close_all()
    assert (ev.begin_s, ev.end_s) == (10.0, 11.0)
    assert (ev.ego, ev.foe) == ("a", "b")  # host at the most critical step (p = 0.9 at 11.0 s)
    assert ev.min_ttc.value == 1.8 and ev.min_ttc.time_s == 10.5 and ev.min_ttc.x_m == 10.0
    assert ev.max_drac.value == 4.0 and ev.max_drac.time_s == 10.5
    assert ev.max_p_conflict == pytest.approx(0.45)  # the rule's mean over behaviours of (0.9, 0.0) at 11.0 s
    assert ev.distributions[0].time_s == 11.0
    assert ev.min_hfttc_s == {"average": 1.5, "traditional": 2.5}
    assert ev.max_decel_mps2 == 3.0 and ev.initial_decel_mps2 == 3.0
    # equal masses: each vehicle's speed change in an inelastic collision is half the closing speed
    assert ev.delta_speed_mps == pytest.approx(10.0)
    assert ev.max_delta_v_mps == pytest.approx(5.0)
    assert ev.min_ttc.type_code == EncounterType.FOLLOWING_FOLLOWER


def test_a_gap_longer_than_merge_gap_splits_events():
    tr = EventTracker(ConflictRule(merge_gap_s=1.0))
    tr.observe(obs(10.0))
    assert tr.close_stale(10.5) == []
    done = tr.close_stale(11.6)
    assert len(done) == 1 and len(tr) == 0
    tr.observe(obs(12.0))
    assert len(tr.close_stale(12.0, gone={"b"})) == 1  # a vehicle that left closes its events


@pytest.mark.parametrize("kind,ahead,code", [
    ("rear-end", True, EncounterType.FOLLOWING_FOLLOWER), ("rear-end", False, EncounterType.FOLLOWING_LEADER),
    ("lane-change", True, EncounterType.MERGING_FOLLOWER), ("crossing", False, EncounterType.CROSSING_LEADER),
])
def test_encounter_codes(kind, ahead, code):
    assert encounter_code(kind, ahead) == code


@pytest.mark.parametrize("heading,lane,following,kind", [
    (0.0, "e_0", False, "rear-end"),  # same lane, parallel
    (0.0, "e_1", False, "lane-change"),  # adjacent lanes side by side: SSAM's angle rule says rear-end
    (0.0, "e_1", True, "rear-end"),  # the other lane's vehicle is the leader along the lanes (a merge done)
    (math.radians(50), "e_0", False, "lane-change"),
    (math.radians(90), "f_0", False, "crossing"),
])
def test_conflict_type_by_lanes_and_headings(heading, lane, following, kind):
    from dataclasses import replace

    from sumo_ai2.analysis.events import conflict_type

    assert conflict_type(replace(obs(0.0, heading_amb=heading), amb_lane=lane, following=following)) == kind


def test_critical_pairs_keep_one_snapshot_per_pair():
    from sumo_ai2.analysis.analyzer import CriticalPairs

    c = CriticalPairs(2)
    for score, pair in [((0.9, -1.0), ("a", "b")), ((0.95, -1.0), ("a", "b")), ((0.5, -2.0), ("c", "d")),
                        ((0.7, -2.0), ("e", "f")), ((0.6, -1.0), ("c", "d"))]:
        if c.would_keep(pair, score):
            c.push(pair, score, lambda p=pair, s=score: (p, s))
    assert c.best_first() == [(("a", "b"), (0.95, -1.0)), (("e", "f"), (0.7, -2.0))]


def test_extremes_seen_from_the_foe_are_written_from_the_ego():
    """The ego is a (most critical step); the minimum TTC comes from b's view: still a's position and speed."""
    tr = EventTracker(ConflictRule(merge_gap_s=1.0))
    tr.observe(obs(10.0, p=(0.9, 0.1), ttc=2.0, x=0.0))
    b_view = obs(10.5, host="b", amb="a", p=(0.2, 0.1), ttc=1.5, x=40.0, ahead=False)
    tr.observe(b_view)
    (ev,) = tr.close_all()
    assert ev.ego == "a" and ev.min_ttc.value == 1.5
    assert ev.min_ttc.x_m == 70.0  # a's centre in b's observation (amb_xyz_m)
    assert ev.min_ttc.speed_mps == 10.0  # a's speed there (amb_vel_mps)
    assert ev.min_ttc.type_code == EncounterType.FOLLOWING_FOLLOWER  # a follows b
    assert ev.last_xy_m == (70.0, 0.0)


def test_each_event_records_which_definition_flagged_it():
    """Two pairs: one flagged by P(HF-TTC) only, one by the lane TTC only (SUMO's device set); a third by both
    over two steps. A pair past no threshold makes no event."""
    from sumo_ai2.analysis.events import EventTracker

    tr = EventTracker(ConflictRule(merge_gap_s=1.0, p_conflict_level=0.5, ttc_threshold_s=3.0))
    tr.observe(obs(0.0, "a", "b", p=(0.9, 0.3), ttc=8.0))  # P(conflict) = mean 0.6 > 0.5
    tr.observe(obs(0.0, "c", "d", p=(0.1, 0.2), ttc=2.0))
    tr.observe(obs(0.0, "e", "f", p=(0.9, 0.5), ttc=9.0))
    tr.observe(obs(0.5, "e", "f", p=(0.2, 0.0), ttc=2.5))
    tr.observe(obs(0.5, "g", "h", p=(0.2, 0.0), ttc=3.5, drac=2.0))
    got = {(e.ego, e.foe) if e.ego < e.foe else (e.foe, e.ego): e.criterion for e in tr.close_all()}
    assert got == {("a", "b"): "hfttc", ("c", "d"): "classic", ("e", "f"): "both"}
