"""Platoons: chains of recorded pairs, replayed in real SUMO with every follower simulated."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from sumo_ai2.calibration.evaluation import Population
from sumo_ai2.calibration.indicators import indicators
from sumo_ai2.calibration.platoon_eval import evaluate_platoons
from sumo_ai2.calibration.traces import platoon_traces, recorded_trace
from sumo_ai2.calibration.trajectory import SUMO_DEFAULTS, CarFollowingParams
from sumo_ai2.data.pairs import Pair, read_pairs
from sumo_ai2.data.platoons import Platoon, extract_platoons
from sumo_ai2.sim.replay import simulate, simulate_platoons

ROOT = Path(__file__).resolve().parents[2]
NET = ROOT / "networks" / "calibration" / "calibration.net.xml"
FIXTURE = ROOT / "tests" / "fixtures" / "ngsim_pairs_small.csv"


def _pair(leader: int, follower: int, first: int, n: int, x0: float = 0.0) -> Pair:
    t = np.arange(n, dtype=np.float64)
    return Pair(follower_id=follower, leader_id=leader, first_frame=first,
                leader_front_m=x0 + 100.0 + t, leader_speed_mps=np.full(n, 10.0), follower_front_m=x0 + t,
                follower_speed_mps=np.full(n, 10.0), leader_length_m=4.0 + leader / 100,
                follower_length_m=4.0 + follower / 100)


def test_chains_are_the_intersection_of_their_pairs_frames():
    a, b, c = _pair(1, 2, 0, 400), _pair(2, 3, 50, 400), _pair(3, 4, 420, 400)  # c overlaps b for 30 frames only
    two = extract_platoons([a, b, c], followers=2)
    assert [p.vehicle_ids for p in two] == [(1, 2, 3)]
    (p,) = two
    assert (p.first_frame, p.n_frames, p.n_followers) == (50, 350, 2)  # frames 50 .. 399
    np.testing.assert_array_equal(p.link(1).leader_front_m, a.leader_front_m[50:400])
    np.testing.assert_array_equal(p.link(2).follower_front_m, b.follower_front_m[:350])
    np.testing.assert_array_equal(p.link(2).leader_front_m, a.follower_front_m[50:400])
    assert (p.link(2).leader_length_m, p.link(2).follower_length_m) == (a.follower_length_m, b.follower_length_m)
    assert extract_platoons([a, b, c], followers=3) == []
    assert [q.vehicle_ids for q in extract_platoons([a, b, c], followers=1)] == [(1, 2), (2, 3), (3, 4)]
    with pytest.raises(ValueError):
        extract_platoons([a], followers=0)


def test_fixture_chain_gives_two_platoons_of_two_followers():
    pairs = read_pairs(FIXTURE)  # 92 <- 101 <- 113 <- 120, frames 671-993, 691-1025, 709-1045
    assert [(p.vehicle_ids, p.first_frame, p.n_frames) for p in extract_platoons(pairs, 2)] == [
        ((92, 101, 113), 691, 303), ((101, 113, 120), 709, 317)]
    assert extract_platoons(pairs, 3) == []  # frames 709-993: 28.5 s, under 30 s


def test_a_platoon_of_one_follower_replays_exactly_as_its_pair():
    pair = read_pairs(FIXTURE)[1]
    alone = simulate([(pair, SUMO_DEFAULTS.driver())], NET)[0]
    as_platoon = simulate_platoons([(Platoon.of_pair(pair), (SUMO_DEFAULTS.driver(),))], NET)[0].link(1)
    np.testing.assert_array_equal(as_platoon.follower_front_m, alone.follower_front_m)
    np.testing.assert_array_equal(as_platoon.leader_front_m, alone.leader_front_m)


def test_free_followers_of_a_platoon_accelerate_at_accel_up_to_the_track_limit():
    # Everyone 1 km apart: each Krauss follower is limited only by accel, then by the 29.06 m/s speed limit.
    n, accel = 120, 1.3
    t = np.arange(n, dtype=np.float64)
    speed = np.stack([np.full(n, 20.0), np.full(n, 20.0), np.full(n, 20.0)])
    front = np.stack([2100.0 + 2.0 * t, np.full(n, 1100.0), np.full(n, 100.0)])
    platoon = Platoon((1, 2, 3), 0, front, speed, np.array([4.5, 4.5, 4.5]))
    drivers = (CarFollowingParams(accel_mps2=accel).driver(),) * 2
    replay = simulate_platoons([(platoon, drivers)], NET)[0]
    expected = np.minimum(20.0 + accel * 0.1 * t, 29.06)
    for i in (1, 2):
        np.testing.assert_allclose(replay.speed_mps[i], expected, atol=1e-9)
    np.testing.assert_allclose(replay.front_m[0], front[0], atol=1e-3)
    assert not replay.collided.any()


def test_second_follower_reacts_to_the_simulated_first_one():
    (platoon, _) = extract_platoons(read_pairs(FIXTURE), 2)
    replay = simulate_platoons([(platoon, (SUMO_DEFAULTS.driver(),) * 2)], NET)[0]
    sim = platoon_traces(platoon, replay)
    gap2 = replay.front_m[1] - replay.front_m[2] - platoon.length_m[1]
    np.testing.assert_allclose(sim[1].gap_m, gap2, rtol=0, atol=1e-12)
    np.testing.assert_array_equal(sim[1].v_leader_mps, replay.speed_mps[1])  # SUMO's speed of follower 1
    np.testing.assert_array_equal(sim[0].v_leader_mps, platoon.speed_mps[0])  # the recorded leader's
    assert not np.allclose(replay.front_m[1], platoon.front_m[1], atol=0.5)  # follower 1 is SUMO's, not the record


def test_platoon_evaluation_holds_real_links_and_pools_seeds():
    platoons = extract_platoons(read_pairs(FIXTURE), 2)
    doc = evaluate_platoons(Population("krauss", {
        "tau_median_s": 1.0, "tau_log_sd": 0.2, "min_gap_m": 1.5, "action_step_min_s": 0.3, "action_step_span_s": 0.2,
        "accel_mps2": 2.0, "decel_mps2": 4.5, "sigma": 0.3}), platoons, 2, str(NET), seeds=3, seed=5)
    assert (doc["platoons"], doc["followers"], doc["seeds"]) == (2, 2, 3)
    assert doc["vehicle_hours"] == pytest.approx((303 + 317) * 2 * 0.1 / 3600)
    second = [recorded_trace(p.link(2)) for p in platoons]
    assert doc["by_position"][1]["real"] == indicators(second)
    first = [recorded_trace(p.link(1)) for p in platoons]
    assert doc["real"] == indicators(first + second)
    assert evaluate_platoons(Population("krauss", {}), [], 2, str(NET), 3, 5)["platoons"] == 0
