"""Plans held within a vehicle's acceleration bounds (dynamics/class_limits.py), against closed forms."""

import numpy as np
import pytest

from sumo_ai2.dynamics.class_limits import CLASS_LIMITS, class_limits, limit_acceleration

DT = 0.1
T = np.arange(71) * DT


def straight(v0, a):
    """(1, 1, 71, 4) a straight plan along +x at constant acceleration a (stopping at v = 0)."""
    v = np.maximum(v0 + a * T, 0.0)
    t_stop = -v0 / a if a < 0 else np.inf
    tt = np.minimum(T, t_stop)
    x = v0 * tt + 0.5 * a * tt ** 2
    return np.stack([x, np.zeros_like(x), np.zeros_like(x), v], axis=-1)[None, None]


def test_a_bus_planned_to_pull_away_at_3_mps2_gets_its_own_1_2():
    bus_accel, bus_decel = CLASS_LIMITS["bus"]
    out = limit_acceleration(straight(10.0, 3.0), DT, [bus_accel], [bus_decel])[0, 0]
    np.testing.assert_allclose(out[:, 3], 10.0 + bus_accel * T, atol=1e-9)
    np.testing.assert_allclose(out[:, 0], 10.0 * T + 0.5 * bus_accel * T ** 2, atol=1e-9)
    np.testing.assert_allclose(out[:, 1:3], 0.0, atol=1e-12)


def test_braking_harder_than_the_emergency_deceleration_stops_later_straight_on():
    """A plan braking at 12 m/s^2 from 20 m/s stops after 16.7 m; a car (9 m/s^2) needs 22.2 m: past the plan's
    own path the car goes on along its heading."""
    out = limit_acceleration(straight(20.0, -12.0), DT, [2.6], [9.0])[0, 0]
    want = straight(20.0, -9.0)[0, 0]
    np.testing.assert_allclose(out[:, 3], want[:, 3], atol=1e-9)
    # the trapezoid of the piecewise-linear speeds is exact except in the step where the car comes to rest
    np.testing.assert_allclose(out[:, 0], want[:, 0], atol=0.02)
    assert out[-1, 0] == pytest.approx(20.0 ** 2 / (2 * 9.0), abs=0.02)


def test_plans_within_the_bounds_are_returned_unchanged():
    plans = np.concatenate([straight(10.0, 1.0), straight(15.0, -3.0)], axis=1)
    assert np.array_equal(limit_acceleration(plans, DT, [2.6], [9.0]), plans)


def test_a_limited_plan_keeps_its_path():
    """A plan on a circle of radius 50 m accelerating at 4 m/s^2, limited to 1.3 (a truck): every point stays on
    the circle, and the distance travelled is the truck's."""
    v = 10.0 + 4.0 * T
    s = 10.0 * T + 2.0 * T ** 2
    phi = s / 50.0
    plan = np.stack([50.0 * np.sin(phi), 50.0 * (1.0 - np.cos(phi)), phi, v], axis=-1)[None, None]
    out = limit_acceleration(plan, DT, [1.3], [7.0])[0, 0]
    radius = np.hypot(out[:, 0], out[:, 1] - 50.0)
    chord = np.diff(s).max()
    np.testing.assert_allclose(radius, 50.0, atol=chord ** 2 / (8 * 50.0))  # on the old samples' chords
    s_truck = 10.0 * T + 0.65 * T ** 2
    np.testing.assert_allclose(out[:, 2] * 50.0, s_truck, atol=0.02)


def test_class_table():
    accel, decel = class_limits(["bus", "passenger", "unknown-class"])
    assert list(accel) == [1.2, 2.6, 2.6] and list(decel) == [7.0, 9.0, 9.0]
