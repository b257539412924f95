"""Road-aware host plans: the lateral offset cubic, lane-change targets, and plans that follow the lane."""

import numpy as np
import pytest

from sumo_ai2.dynamics import LaneReference, plan_hosts, rollout
from sumo_ai2.dynamics.lane_follow import lane_change_target, lateral_offsets

DT = 0.1


def straight_reference(offset_m, k=1, width=3.2, has_left=True, has_right=True, p=401):
    centre = np.zeros((k, p, 2))
    centre[..., 0] = np.arange(p) * 1.0
    return LaneReference(1.0, centre, np.full(k, offset_m), np.full(k, width), np.full(k, has_left),
                         np.full(k, has_right), np.ones(k, bool))


def history(y0, lateral_mps, v=25.0, n=30):
    """A host moving along +x at v with a constant lateral speed, ending at (0, y0)."""
    t = (np.arange(n) - (n - 1)) * DT
    heading = np.arctan2(lateral_mps, np.sqrt(v**2 - lateral_mps**2))
    return np.stack([v * np.cos(heading) * t, y0 + lateral_mps * t, np.full(n, heading), np.full(n, v)], -1)


def test_offset_cubic_meets_its_end_conditions():
    t = np.array([0.0, 1e-6, 2.0 - 1e-6, 2.0, 3.0])
    d = lateral_offsets(np.array([0.5]), np.array([1.0]), np.array([3.2]), np.array([2.0]), t)[0]
    assert d[0] == pytest.approx(0.5)
    assert (d[1] - d[0]) / 1e-6 == pytest.approx(1.0, rel=1e-4)  # starts with the observed lateral rate
    assert d[3] == pytest.approx(3.2) and d[4] == pytest.approx(3.2)
    assert (d[3] - d[2]) / 1e-6 == pytest.approx(0.0, abs=1e-4)  # arrives with zero rate


@pytest.mark.parametrize("offset, rate, left, want", [
    (0.3, 1.0, True, 3.2),    # moving left, away from the centre: completes into the left lane
    (-1.0, 1.0, True, 0.0),   # past the middle of a change (already on the new lane): back to its centre
    (0.3, 0.2, True, 0.0),    # lane-keeping sway: stays in the lane
    (0.3, 0.5, True, 0.0),    # 0.5 m/s: under the 0.6 m/s threshold measured on NGSIM sway, stays
    (0.3, 0.6, True, 3.2),    # at the threshold: a lane change
    (0.3, 1.0, False, 0.0),   # no lane on the left: stays
    (-0.3, -1.0, True, -3.2),  # moving right: the right lane
])
def test_lane_change_target(offset, rate, left, want):
    target, duration = lane_change_target(np.array([offset]), np.array([rate]), np.array([3.2]),
                                          np.array([left]), np.array([True]))
    assert target[0] == pytest.approx(want)
    assert 0.5 <= duration[0] <= 3.0


def test_a_host_mid_lane_change_ends_in_the_target_lane_centre():
    """1.0 m left of its lane centre, moving left at 1.07 m/s (3.2 m in 3 s): ends on the left lane's centre."""
    hist = history(1.0, 1.07)
    ref = straight_reference(1.0)
    plans = plan_hosts(hist[None], DT, 70, ["average", "average_held_yaw"], lane=ref)
    follow, held = plans[0, 0], plans[0, 1]
    assert follow[-1, 1] == pytest.approx(3.2, abs=0.1)
    assert abs(follow[-1, 2]) < 0.01  # heading back along the lane
    assert np.abs(follow[40:, 1] - 3.2).max() < 0.15  # settled from 4 s on
    assert held[-1, 1] > 7.0  # the held-yaw paper form keeps drifting sideways
    np.testing.assert_allclose(follow[:, 3], held[:, 3], atol=0.05)  # same longitudinal (speed) hypothesis


def test_without_a_valid_lane_the_paper_form_is_kept():
    hist = history(0.0, 0.3)
    ref = straight_reference(0.0)
    ref = LaneReference(ref.ds_m, ref.centre_xy, ref.offset_m, ref.lane_width_m, ref.has_left, ref.has_right,
                        np.zeros(1, bool))
    plans = plan_hosts(hist[None], DT, 50, ["last_step", "last_step_held_yaw"], lane=ref)
    np.testing.assert_array_equal(plans[0, 0], plans[0, 1])


def test_braking_plan_relaxes_its_deceleration_along_the_lane():
    """A host braking at 3 m/s^2 with a yaw rate: the lane plan's braking relaxes (tau = 2 s, flat road:
    v(t) = v0 - 3 tau (1 - exp(-t / tau))) and it stays on the centreline; the paper form keeps braking."""
    x0 = np.array([0.0, 0.0, 0.0, 20.0])
    past = rollout(x0, np.tile([-3.0, 0.02], (29, 1)), DT)
    centre = np.zeros((1, 401, 2))
    centre[0, :, 0] = np.arange(401) * 1.0
    rot = np.array([[np.cos(past[-1, 2]), np.sin(past[-1, 2])], [-np.sin(past[-1, 2]), np.cos(past[-1, 2])]])
    ref = LaneReference(1.0, past[-1, :2] + centre @ rot, np.zeros(1), np.full(1, 3.2), np.ones(1, bool),
                        np.ones(1, bool), np.ones(1, bool))
    plans = plan_hosts(past[None], DT, 50, ["last_step", "last_step_held_yaw"], lane=ref)
    t = np.arange(51) * DT
    v0 = past[-1, 3]
    np.testing.assert_allclose(plans[0, 0, :, 3], v0 - 3.0 * 2.0 * (1 - np.exp(-t / 2.0)), atol=0.15)
    np.testing.assert_allclose(plans[0, 1, :, 3], np.maximum(v0 - 3.0 * t, 0.0), atol=0.05)
    rel = plans[0, 0, :, :2] - past[-1, :2]
    lateral = -np.sin(past[-1, 2]) * rel[:, 0] + np.cos(past[-1, 2]) * rel[:, 1]
    assert np.abs(lateral).max() < 0.3


def test_mixed_batch_plans_each_host_by_its_own_lane_knowledge():
    """One host with a lane, one without: each equals its own single-host plan (lane-following / paper form)."""
    hist = np.stack([history(1.0, 1.07), history(0.0, 0.3)])
    two = straight_reference(1.0, k=2)
    two = LaneReference(1.0, two.centre_xy, two.offset_m, two.lane_width_m, two.has_left, two.has_right,
                        np.array([True, False]))
    plans = plan_hosts(hist, DT, 50, ["last_step", "traditional"], lane=two)
    alone = plan_hosts(hist[:1], DT, 50, ["last_step", "traditional"], lane=straight_reference(1.0))
    paper = plan_hosts(hist[1:], DT, 50, ["last_step_held_yaw", "traditional"])
    np.testing.assert_allclose(plans[:1], alone, atol=1e-9)
    np.testing.assert_allclose(plans[1:], paper, atol=1e-9)
