"""Control estimation from 10 Hz histories: known controls back, robust near v = 0 and across jumps."""

import numpy as np
import pytest

from sumo_ai2.dynamics import G_MPS2, estimate_controls, rollout


def history(a, w, v0=15.0, n=30, dt=0.1, psi0=0.3):
    states = rollout(np.array([0.0, 0.0, psi0, v0]), np.tile([a, w], (n - 1, 1)), dt)
    return states[:, :2], states[:, 2], states[:, 3]


def test_recovers_constant_controls_exactly_without_noise():
    xy, psi, v = history(0.7, -0.08)
    controls, usable = estimate_controls(v, psi, 0.1, xy_m=xy)
    np.testing.assert_allclose(controls[:, 0], 0.7, atol=1e-9)
    np.testing.assert_allclose(controls[:, 1], -0.08, atol=1e-9)
    assert usable.all()


def test_noise_robust():
    rng = np.random.default_rng(3)
    xy, psi, v = history(-1.2, 0.05)
    noisy_v = v + rng.normal(0, 0.05, v.shape)
    noisy_psi = psi + rng.normal(0, 0.003, psi.shape)
    controls, _ = estimate_controls(noisy_v, noisy_psi, 0.1)
    naive = np.diff(noisy_v) / 0.1
    assert np.abs(controls[:, 0] + 1.2).mean() < 0.5 * np.abs(naive + 1.2).mean()
    assert abs(controls[:, 0].mean() + 1.2) < 0.1
    assert abs(controls[:, 1].mean() - 0.05) < 0.01


def test_commanded_acceleration_includes_the_grade():
    """Holding speed on a 5 % climb needs a = g sin(alpha)."""
    v = np.full(30, 20.0)
    controls, _ = estimate_controls(v, np.zeros(30), 0.1, grade_rad=np.arctan(0.05))
    np.testing.assert_allclose(controls[:, 0], G_MPS2 * np.sin(np.arctan(0.05)))


def test_safe_near_standstill():
    rng = np.random.default_rng(0)
    v = np.abs(rng.normal(0, 0.05, 30))
    psi = rng.uniform(-np.pi, np.pi, 30)  # heading is noise when standing
    controls, _ = estimate_controls(v, psi, 0.1, xy_m=np.zeros((30, 2)))
    assert np.isfinite(controls).all()
    np.testing.assert_array_equal(controls[:, 1], 0.0)


def test_heading_wrap_is_unwrapped():
    psi = np.pi - 0.2 + 0.02 * np.arange(30)
    wrapped = (psi + np.pi) % (2 * np.pi) - np.pi
    controls, _ = estimate_controls(np.full(30, 10.0), wrapped, 0.1)
    np.testing.assert_allclose(controls[:, 1], 0.2, atol=1e-9)


def test_lane_change_jump_is_excluded():
    xy, psi, v = history(0.0, 0.0, psi0=0.0)
    xy = xy.copy()
    xy[20:, 1] += 3.2  # an instantaneous lane change between samples 19 and 20
    psi = psi.copy()
    psi[19] = 1.2  # a heading glitch at the jump
    controls, usable = estimate_controls(v, psi, 0.1, xy_m=xy)
    np.testing.assert_array_equal(usable, np.arange(30) >= 20)
    np.testing.assert_allclose(controls[usable], 0.0, atol=1e-9)


def test_clipped_to_physical_bounds():
    v = 10.0 + 3.0 * np.arange(30)  # 30 m/s^2: not a car
    controls, _ = estimate_controls(v, np.zeros(30), 0.1)
    assert controls[:, 0].max() == pytest.approx(5.0)


def test_batched_shapes_and_bad_input():
    v = np.full((4, 3, 30), 12.0)
    controls, usable = estimate_controls(v, np.zeros_like(v), 0.1)
    assert controls.shape == (4, 3, 30, 2) and usable.shape == (4, 3, 30)
    with pytest.raises(ValueError, match="heading_rad"):
        estimate_controls(v, np.zeros((4, 30)), 0.1)
    with pytest.raises(ValueError, match="speed_mps"):
        estimate_controls(np.full(30, np.nan), np.zeros(30), 0.1)


def test_stop_profile_closed_form():
    """10 m/s stopping within 20 m: a = 2.5 m/s^2, stopped at 4 s; s(2) = 20 - 5 = 15 m, v(2) = 5 m/s."""
    import numpy as np

    from sumo_ai2.dynamics.stopping import stop_profile

    s, v = stop_profile(np.array([10.0, 0.05]), np.array([20.0, 30.0]), np.array([2.0, 4.0, 5.0]))
    np.testing.assert_allclose(s[0], [15.0, 20.0, 20.0])
    np.testing.assert_allclose(v[0], [5.0, 0.0, 0.0])
    np.testing.assert_allclose(s[1], 0.0)  # below 0.1 m/s it holds its position
