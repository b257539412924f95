"""Host behaviour hypotheses and the beyond-horizon extension."""

import numpy as np
import pytest

from sumo_ai2.dynamics import G_MPS2, Behaviour, extend_modes, plan_host, rollout


def host_history(controls, v0=20.0, dt=0.1):
    states = rollout(np.array([0.0, 0.0, 0.0, v0]), controls, dt)
    return states[:, [0, 1, 2, 3]]


def test_last_step_holds_the_last_controls():
    hist = host_history(np.tile([0.5, 0.02], (29, 1)))
    plan = plan_host(hist, 0.1, 50, Behaviour.LAST_STEP)
    expected = rollout(hist[-1], np.tile([0.5, 0.02], (50, 1)), 0.1)
    np.testing.assert_allclose(plan, expected, atol=1e-6)


def test_average_holds_the_mean_controls():
    a = np.linspace(-1.0, 1.0, 29)  # mean 0
    hist = host_history(np.stack([a, np.zeros(29)], -1))
    avg = plan_host(hist, 0.1, 50, "average")
    last = plan_host(hist, 0.1, 50, "last_step")
    # mean acceleration ~0: speed roughly constant; last step ~+1 m/s^2: speeds up.
    assert abs(avg[-1, 3] - hist[-1, 3]) < 0.6
    assert last[-1, 3] - hist[-1, 3] == pytest.approx(5.0, abs=0.6)


def test_traditional_is_constant_velocity_and_ignores_grade():
    hist = host_history(np.tile([1.0, 0.05], (29, 1)))
    plan = plan_host(hist, 0.1, 50, Behaviour.TRADITIONAL, grade=0.05)
    t = np.arange(51) * 0.1
    x0, y0, psi, v = hist[-1]
    np.testing.assert_allclose(plan[:, 0], x0 + v * np.cos(psi) * t, atol=1e-9)
    np.testing.assert_allclose(plan[:, 1], y0 + v * np.sin(psi) * t, atol=1e-9)


def test_observed_constant_speed_on_a_climb_accelerates_on_the_flat():
    """The history's grade makes the commanded acceleration g sin(alpha); the flat ahead releases it."""
    hist = np.zeros((30, 4))
    hist[:, 0] = 20.0 * 0.1 * np.arange(30)
    hist[:, 3] = 20.0
    alpha = np.arctan(0.05)
    plan = plan_host(hist, 0.1, 50, Behaviour.LAST_STEP, history_grade_rad=alpha, grade=0.0)
    assert plan[-1, 3] == pytest.approx(20.0 + G_MPS2 * np.sin(alpha) * 5.0, rel=1e-6)
    same = plan_host(hist, 0.1, 50, Behaviour.LAST_STEP, history_grade_rad=alpha, grade=alpha)
    np.testing.assert_allclose(same[:, 3], 20.0, atol=1e-9)


def test_self_prediction_tracks_a_feasible_path():
    hist = host_history(np.zeros((29, 2)))
    future = rollout(hist[-1], np.tile([-0.8, 0.04], (50, 1)), 0.1)

    def predictor(history):
        return future[1:, :2]

    plan = plan_host(hist, 0.1, 50, Behaviour.SELF_PREDICTION, self_predictor=predictor)
    err = np.linalg.norm(plan[:, :2] - future[:, :2], axis=-1)
    assert err.max() < 0.3


def test_self_prediction_stays_dynamically_feasible():
    hist = host_history(np.zeros((29, 2)))
    path = hist[-1, :2] + np.stack([20.0 * 0.1 * np.arange(1, 51), np.full(50, 3.5)], -1)  # 3.5 m jump

    plan = plan_host(hist, 0.1, 50, Behaviour.SELF_PREDICTION, self_predictor=lambda h: path)
    yaw_rate = np.diff(plan[:, 2]) / 0.1
    lateral_accel = yaw_rate * plan[:-1, 3]
    assert np.abs(lateral_accel).max() <= 6.0 + 1e-6
    assert plan[-1, 1] == pytest.approx(3.5, abs=0.5)  # it does reach the predicted lane


def test_self_prediction_needs_a_predictor():
    with pytest.raises(ValueError, match="self_predictor"):
        plan_host(host_history(np.zeros((29, 2))), 0.1, 50, Behaviour.SELF_PREDICTION)


def test_batched_plans():
    hist = np.broadcast_to(host_history(np.tile([0.3, 0.0], (29, 1))), (7, 30, 4))
    for b in Behaviour:
        if b.longitudinal is not Behaviour.SELF_PREDICTION_PATH:
            assert plan_host(hist, 0.1, 50, b).shape == (7, 51, 4)


def test_extension_continues_constant_controls():
    modes = rollout(np.array([0.0, 0.0, 0.2, 18.0]), np.tile([0.6, 0.03], (80, 1)), 0.1)
    extended = extend_modes(modes[None, :51, :2], 0.1, 30)
    assert extended.shape == (1, 81, 2)
    np.testing.assert_allclose(extended[0, 51:], modes[51:, :2], atol=0.02)


def test_extension_feels_the_grade_past_the_horizon():
    modes = np.stack([20.0 * 0.1 * np.arange(51), np.zeros(51)], -1)[None, None]  # (1, 1, 51, 2)
    flat = extend_modes(modes, 0.1, 30)
    downhill = extend_modes(modes, 0.1, 30, grade=lambda s: np.where(s > 0.0, -0.05, 0.0))
    assert downhill[0, 0, -1, 0] > flat[0, 0, -1, 0]
    np.testing.assert_allclose(flat[0, 0, -1, 0], 100.0 + 20.0 * 3.0, atol=1e-6)


@pytest.mark.parametrize("a,w", [(0.6, 0.03), (-2.0, 0.1), (1.0, 0.0), (0.0, 1e-6), (-4.0, -0.2)])
def test_flat_extension_is_the_exact_solution_rk4_converges_to(a, w):
    from sumo_ai2.dynamics.closed_form import constant_control_positions

    x0 = np.array([5.0, -3.0, 0.7, 12.0])
    t = np.arange(1, 31) * 0.1
    exact = constant_control_positions(x0, np.array([a, w]), t)
    rk4 = rollout(x0, np.tile([a, w], (300, 1)), 0.01)[10::10, :2]
    np.testing.assert_allclose(exact, rk4, atol=2e-3)  # RK4 error (and its stop inside a step) at dt = 0.01


def test_flat_and_rk4_extensions_agree():
    modes = rollout(np.array([0.0, 0.0, 0.2, 18.0]), np.tile([0.6, 0.03], (50, 1)), 0.1)[None, :, :2]
    np.testing.assert_allclose(extend_modes(modes, 0.1, 30), extend_modes(modes, 0.1, 30, grade=0.0),
                               atol=1e-6)


def test_padded_samples_of_a_short_history_do_not_enter_the_controls():
    """A slow host (2 m/s) with 5 valid samples after 25 zero-padded ones: the plans keep 2 m/s."""
    hist = np.zeros((30, 4))
    hist[25:, 0] = 2.0 * 0.1 * np.arange(5)
    hist[25:, 3] = 2.0
    valid = np.arange(30) >= 25
    for b in (Behaviour.LAST_STEP, Behaviour.AVERAGE):
        plan = plan_host(hist, 0.1, 50, b, valid=valid)
        np.testing.assert_allclose(plan[:, 3], 2.0, atol=1e-9)


def test_compiled_path_tracking_equals_the_numpy_loop():
    """track_path with a GradeProfile runs the compiled kernel; the same profile behind a lambda the numpy loop.
    Paths that turn, brake hard (clipped), stand still and wrap the heading through +-pi."""
    from sumo_ai2.dynamics import GradeProfile, track_path

    rng = np.random.default_rng(4)
    k, n = 7, 60
    profile = GradeProfile(2.0, rng.uniform(-0.06, 0.06, (k, 120)))
    x0 = np.column_stack([rng.normal(0, 5, (k, 2)), rng.uniform(-np.pi, np.pi, k), rng.uniform(0, 30, k)])
    x0[0, 2], x0[1, 3] = np.pi - 0.01, 0.0  # heading about to wrap; a standing vehicle
    controls = np.stack([rng.normal(0, 3, (k, n)), rng.normal(0, 0.3, (k, n))], -1)
    controls[2, :, 0] = -12.0  # beyond the braking bound
    path = rollout(x0, controls, 0.1)[:, 1:, :2] + rng.normal(0, 0.2, (k, n, 2))
    path[1] = x0[1, :2]  # stays where it is
    fast = track_path(x0, path, 0.1, grade=profile)
    slow = track_path(x0, path, 0.1, grade=lambda s: profile(s))
    np.testing.assert_allclose(fast, slow, atol=1e-9)
    assert np.ptp(fast[0, :, 2]) > 0.1 and np.all(np.diff(fast[2, :, 3])[:5] < 0)
    np.testing.assert_allclose(track_path(x0[:, None], path[:, None], 0.1, grade=0.02)[:, 0],
                               track_path(x0, path, 0.1, grade=lambda s: np.full_like(s, 0.02)), atol=1e-9)
