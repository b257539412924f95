"""Ambient modes extended along their lanes past the horizon (dynamics/lane_extend.py), against closed forms."""

import numpy as np
import pytest

from sumo_ai2.dynamics.extend import extension
from sumo_ai2.dynamics.lane_extend import lane_extension, project
from sumo_ai2.dynamics.lane_follow import LaneReference

DT = 0.1
W = 3.2


def straight(k=1, has_left=True, has_right=True, length=300):
    centre = np.zeros((k, length + 1, 2))
    centre[..., 0] = np.arange(length + 1)
    return LaneReference(1.0, centre, np.zeros(k), np.full(k, W), np.full(k, has_left), np.full(k, has_right),
                         np.ones(k, bool))


def last_three(x_end, y_end, vx, vy):
    """Three positions 0.1 s apart ending at (x_end, y_end), at constant velocity (vx, vy)."""
    t = np.array([-2, -1, 0]) * DT
    return np.stack([x_end + vx * t, y_end + vy * t], axis=-1)[None]


def test_sway_settles_on_the_centre_where_the_controls_drift():
    last = last_three(50.0, 0.5, 25.0, 0.3)  # sway of 0.3 m/s away from the centre: under the 0.6 m/s threshold
    xy, used = lane_extension(last, straight(), DT, 30)
    assert used.all()
    assert xy[0, -1, 1] == pytest.approx(0.0, abs=1e-9)  # the cubic reaches the centre at max_duration 3 s
    drift = extension(last[:, None], DT, 30)[0, 0]
    assert abs(drift[-1, 1]) > 1.3  # 0.5 + 0.3 m/s x 3 s in a straight line
    assert xy[0, -1, 0] == pytest.approx(50.0 + 25.0 * 3.0, abs=0.05)


def test_braking_follows_the_closed_form_and_stops():
    v, a = 6.0, -4.0
    # segments of 0.66 and 0.62 m: v_- = 6.6, v_+ = 6.2 m/s, a = -4 m/s^2, v_end = v_+ + a dt / 2 = 6 m/s
    last = np.array([[[-1.28, 0.0], [-0.62, 0.0], [0.0, 0.0]]])
    xy, used = lane_extension(last, straight(), DT, 30)
    tt = np.minimum(np.arange(1, 31) * DT, v / -a)
    np.testing.assert_allclose(xy[0, :, 0], v * tt + 0.5 * a * tt**2, atol=1e-6)
    assert xy[0, -1, 0] == pytest.approx(4.5, abs=1e-6)


def test_a_lane_change_under_way_ends_in_the_next_lane():
    xy, _ = lane_extension(last_three(50.0, 0.5, 25.0, 1.0), straight(), DT, 30)
    assert xy[0, -1, 1] == pytest.approx(W, abs=1e-9)
    assert np.all(np.diff(xy[0, :, 1]) >= -1e-12)  # monotone


def test_no_lane_on_that_side_returns_to_the_centre():
    xy, _ = lane_extension(last_three(50.0, 0.5, 25.0, 1.0), straight(has_left=False), DT, 30)
    assert xy[0, -1, 1] == pytest.approx(0.0, abs=1e-9)


def test_a_mode_ending_in_the_next_lane_stays_there():
    xy, used = lane_extension(last_three(50.0, -W + 0.2, 25.0, 0.0), straight(has_right=False), DT, 30)
    assert used.all() and xy[0, -1, 1] == pytest.approx(-W, abs=1e-9)


def test_on_an_arc_the_mode_keeps_to_the_lane_radius():
    r = 200.0
    ang = np.arange(301) / r  # 1 m of arc per sample from the t0 station at the origin, turning left
    centre = np.stack([r * np.sin(ang), r - r * np.cos(ang)], axis=-1)[None]
    ref = LaneReference(1.0, centre, np.zeros(1), np.full(1, W), np.ones(1, bool), np.ones(1, bool), np.ones(1, bool))
    phi = (50.0 + np.array([-2, -1, 0]) * 1.0) / r  # 10 m/s along the arc, 0.5 m inside it
    last = np.stack([(r - 0.5) * np.sin(phi), r - (r - 0.5) * np.cos(phi)], axis=-1)[None]
    xy, used = lane_extension(last, ref, DT, 30)
    radius = np.hypot(xy[0, :, 0], xy[0, :, 1] - r)
    assert used.all() and radius[-1] == pytest.approx(r, abs=0.01)
    assert np.all(np.diff(radius) >= -1e-3)  # from 199.5 out to the centre
    steps = np.linalg.norm(np.diff(xy[0], axis=0), axis=-1)
    np.testing.assert_allclose(steps[-10:], 1.0, atol=0.01)  # 10 m/s x 0.1 s on the centreline


def test_far_off_the_lane_is_not_used():
    _, used = lane_extension(last_three(50.0, 3 * W, 25.0, 0.0), straight(), DT, 10)
    assert not used.any()


def test_project_gives_station_offset_and_heading():
    s, d, theta = project(straight(2).centre_xy, 1.0, np.array([[12.3, 1.5], [40.7, -0.4]]))
    np.testing.assert_allclose(s, [12.3, 40.7])
    np.testing.assert_allclose(d, [1.5, -0.4])
    np.testing.assert_allclose(theta, 0.0)


def test_framed_lanes_give_the_lane_extension_in_each_scene_frame():
    """A world lane seen from a scene rotated by 30 degrees and moved: the same path, in the scene's frame."""
    from sumo_ai2.dynamics.lane_extend import FramedLanes

    h, o = np.radians(30.0), np.array([1000.0, -500.0])
    c, s = np.cos(h), np.sin(h)
    rot = np.array([[c, -s], [s, c]])
    world_last = last_three(50.0, 0.5, 25.0, 1.0)
    want, _ = lane_extension(world_last, straight(), DT, 30)  # lane along world x
    # the scene frame has its origin at o and +x along h: scene = R^T (world - o)
    to_scene = lambda p: (p - o) @ rot  # noqa: E731  (row vectors: (R^T p^T)^T = p R)
    framed = FramedLanes(straight(), np.array([[-1, 0]]), o[None], np.array([h]))
    got, used = framed.extend(to_scene(world_last), np.array([0]), np.array([1]), DT, 30)
    assert used.all()
    np.testing.assert_allclose(got, to_scene(want), atol=1e-9)
    _, none = framed.extend(to_scene(world_last), np.array([0]), np.array([0]), DT, 30)
    assert not none.any()  # slot 0 has no vehicle row


def test_project_with_rows_on_an_arc():
    r = 100.0
    ang = np.arange(301) / r
    arc = np.stack([r * np.sin(ang), r - r * np.cos(ang)], axis=-1)
    centre = np.stack([straight().centre_xy[0], arc])
    phi = np.array([0.8, 1.7])  # radians along the arc: 80 m and 170 m
    pts = np.stack([(r - 1.0) * np.sin(phi), r - (r - 1.0) * np.cos(phi)], axis=-1)  # 1 m inside (left)
    s, d, theta = project(centre, 1.0, pts, rows=np.array([1, 1]))
    np.testing.assert_allclose(s, r * phi, atol=0.01)
    np.testing.assert_allclose(d, 1.0, atol=0.01)
    np.testing.assert_allclose(theta, phi, atol=0.006)
