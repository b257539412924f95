"""Replaying pairs in real SUMO (libsumo) on the committed calibration network."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from sumo_ai2.errors import UserError
from sumo_ai2.calibration.trajectory import SUMO_DEFAULTS, CarFollowingParams, goodness_of_fit
from sumo_ai2.data.pairs import Pair, read_pairs
from sumo_ai2.sim.replay import n_tracks_of, simulate

ROOT = Path(__file__).resolve().parents[2]
NET = ROOT / "networks" / "calibration" / "calibration.net.xml"
FIXTURE = ROOT / "tests" / "fixtures" / "ngsim_pairs_small.csv"


@pytest.fixture(scope="module")
def pairs() -> list[Pair]:
    return read_pairs(FIXTURE)


@pytest.fixture(scope="module")
def default_replays(pairs):
    return simulate([(p, SUMO_DEFAULTS.driver()) for p in pairs], NET)


def test_leader_replay_reproduces_the_record(pairs, default_replays):
    for pair, replay in zip(pairs, default_replays):
        assert np.abs(replay.leader_front_m - pair.leader_front_m).max() < 0.1
        assert np.abs(replay.leader_front_m - pair.leader_front_m).max() < 1e-3  # in fact: rounding only


def test_follower_starts_at_its_recorded_position_and_speed(pairs, default_replays):
    for pair, replay in zip(pairs, default_replays):
        assert replay.follower_front_m[0] == pytest.approx(pair.follower_front_m[0], abs=1e-3)
        assert replay.follower_speed_mps[0] == pytest.approx(pair.follower_speed_mps[0], abs=1e-3)
        assert replay.follower_front_m.shape == pair.follower_front_m.shape
        assert not np.isnan(replay.follower_front_m).any()


def test_rmspe_equals_an_independent_numpy_computation(pairs, default_replays):
    gof = goodness_of_fit(pairs, default_replays)
    errors, observed, speed_errors = [], [], []
    for pair, replay in zip(pairs, default_replays):
        s_sim = replay.leader_front_m - replay.follower_front_m
        s_obs = pair.leader_front_m - pair.follower_front_m
        errors.append(s_sim - s_obs)
        observed.append(s_obs)
        speed_errors.append(replay.follower_speed_mps - pair.follower_speed_mps)
    e, o, ev = np.concatenate(errors), np.concatenate(observed), np.concatenate(speed_errors)
    assert gof.rmspe_spacing == pytest.approx(np.sqrt(np.sum((e / o) ** 2) / e.size), rel=1e-12)
    assert gof.rmse_spacing_m == pytest.approx(np.sqrt(np.sum(e**2) / e.size), rel=1e-12)
    assert gof.rmse_speed_mps == pytest.approx(np.sqrt(np.sum(ev**2) / ev.size), rel=1e-12)
    assert gof.n_samples == sum(p.n_frames for p in pairs) and gof.n_pairs == 3
    assert 0.0 < gof.rmspe_spacing < 1.0


def test_replays_are_deterministic_and_independent_of_packing(pairs, default_replays):
    alone = simulate([(pairs[1], SUMO_DEFAULTS.driver())], NET)[0]
    np.testing.assert_array_equal(alone.follower_front_m, default_replays[1].follower_front_m)


def test_free_follower_accelerates_at_accel_up_to_the_track_limit():
    # Leader 1 km ahead: the Krauss follower is limited only by accel, then by the 29.06 m/s speed limit.
    n, accel = 120, 1.7
    lead_x = 1100.0 + 20.0 * 0.1 * np.arange(n)
    pair = Pair(follower_id=1, leader_id=2, first_frame=0, leader_front_m=lead_x,
                leader_speed_mps=np.full(n, 20.0), follower_front_m=np.full(n, 100.0),
                follower_speed_mps=np.full(n, 20.0), leader_length_m=4.5, follower_length_m=4.5)
    replay = simulate([(pair, CarFollowingParams(accel_mps2=accel).driver())], NET)[0]
    expected = np.minimum(20.0 + accel * 0.1 * np.arange(n), 29.06)
    np.testing.assert_allclose(replay.follower_speed_mps, expected, atol=1e-9)
    np.testing.assert_allclose(np.diff(replay.follower_front_m), 0.1 * expected[1:], atol=1e-6)  # Euler update


def test_committed_network_has_one_track_per_parallel_pair():
    assert n_tracks_of(NET) == 128


def test_departure_faster_than_the_track_limit_is_a_user_error():
    n = 10
    pair = Pair(follower_id=7, leader_id=8, first_frame=0, leader_front_m=200.0 + 3.5 * np.arange(n),
                leader_speed_mps=np.full(n, 35.0), follower_front_m=np.full(n, 100.0),
                follower_speed_mps=np.full(n, 20.0), leader_length_m=4.5, follower_length_m=4.5)
    with pytest.raises(UserError, match=r"follower 7.*35\.00 m/s"):
        simulate([(pair, SUMO_DEFAULTS.driver())], NET)
