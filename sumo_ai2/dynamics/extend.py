"""Beyond-horizon extension of predicted trajectories (paper eq. ``state_space_horizon``).

Past the prediction horizon T_p a mode keeps its last inferred controls u(t0 + T_p) = [a, omega] constant and
is integrated by RK4 with the gradient-aware bicycle model. The last state and controls are inferred from the
last three positions of the mode (segment speeds and headings at 10 Hz):

    v_- = |P_{T-1} - P_{T-2}| / dt,  v_+ = |P_T - P_{T-1}| / dt,  a = (v_+ - v_-) / dt
    psi_-, psi_+ = headings of those segments,                     omega = wrap(psi_+ - psi_-) / dt
    state at P_T: speed v_+ + a dt / 2, heading psi_+ + omega dt / 2

The observed (net) acceleration becomes commanded by adding g sin(alpha) at the horizon end, so the speed is
continuous there and the grade ahead then changes it. On a flat road (``grade=None``) the same ODE is solved
exactly (:mod:`sumo_ai2.dynamics.closed_form`) instead of by RK4: identical up to RK4's error, and far cheaper
for the (hosts x behaviours x agents x modes) trajectories of an analysis step.
"""

from __future__ import annotations

import numpy as np

from sumo_ai2.arrays import check_array, wrap_angle
from sumo_ai2.dynamics.bicycle import G_MPS2
from sumo_ai2.dynamics.closed_form import constant_control_positions
from sumo_ai2.dynamics.controls import DEFAULT_LIMITS, ControlLimits, clip_controls
from sumo_ai2.dynamics.grade import GradeLike, as_grade_fn
from sumo_ai2.dynamics.integrate import rollout


def extend_modes(modes_xy: np.ndarray, dt_s: float, n_extra: int, grade: GradeLike = None,
                 limits: ControlLimits = DEFAULT_LIMITS) -> np.ndarray:
    """Append ``n_extra`` RK4 steps to each predicted mode.

    Args:
        modes_xy: (..., M, T, 2) predicted positions at spacing ``dt_s`` (T >= 2).
        dt_s: spacing [s]. n_extra: steps to add (>= 0).
        grade: grade as a function of distance travelled past the horizon end (see :func:`rollout`);
            a callable receives distances of shape (..., M).

    Returns:
        (..., M, T + n_extra, 2) positions.
    """
    xy = check_array("modes_xy", modes_xy, trailing=(None, None, 2))
    if xy.shape[-2] < 2:
        raise ValueError(f"modes_xy: need at least 2 samples per mode, got shape {xy.shape}")
    if n_extra <= 0:
        return xy.copy()
    return np.concatenate([xy, extension(xy[..., -3:, :], dt_s, n_extra, grade, limits)], axis=-2)


def end_state(last_xy: np.ndarray, dt_s: float, limits: ControlLimits = DEFAULT_LIMITS):
    """State and controls at the horizon end (module docstring) from each mode's last two or three positions
    ``last_xy`` (..., 2 or 3, 2): x0 (..., 4) = [x, y, psi, v] at the last position, and the observed
    acceleration a and yaw rate omega (...,) (0 from two positions)."""
    seg = np.diff(last_xy[..., -3:, :], axis=-2)  # (..., 2 or 1, 2)
    speed = np.linalg.norm(seg, axis=-1) / dt_s
    heading = np.arctan2(seg[..., 1], seg[..., 0])
    if seg.shape[-2] == 2:
        accel = (speed[..., 1] - speed[..., 0]) / dt_s
        dpsi = wrap_angle(heading[..., 1] - heading[..., 0])
        omega = np.where(speed.min(axis=-1) > limits.min_speed_mps, dpsi / dt_s, 0.0)
    else:
        accel = np.zeros(speed.shape[:-1])
        omega = np.zeros(speed.shape[:-1])
    v_end = np.maximum(speed[..., -1] + 0.5 * accel * dt_s, 0.0)
    psi_end = heading[..., -1] + 0.5 * omega * dt_s
    x0 = np.stack([last_xy[..., -1, 0], last_xy[..., -1, 1], psi_end, v_end], axis=-1)
    return x0, accel, omega


def extension(last_xy: np.ndarray, dt_s: float, n_extra: int, grade: GradeLike = None,
              limits: ControlLimits = DEFAULT_LIMITS) -> np.ndarray:
    """The ``n_extra`` positions past the horizon end only (module docstring), from each mode's last two or
    three positions ``last_xy`` (..., M, 2 or 3, 2) -> (..., M, n_extra, 2). :func:`extend_modes` appends
    them; the analysis step extends only the pair-modes that need it from a gathered (K, 1, 3, 2) array."""
    x0, accel, omega = end_state(last_xy, dt_s, limits)
    v_end = x0[..., 3]
    if grade is None:
        u = clip_controls(np.stack([accel, omega], axis=-1), v_end, limits)
        return constant_control_positions(x0, u, np.arange(1, n_extra + 1) * dt_s)
    grade_fn = as_grade_fn(grade)
    accel_cmd = accel + G_MPS2 * np.sin(grade_fn(np.zeros_like(accel)))
    u = clip_controls(np.stack([accel_cmd, omega], axis=-1), v_end, limits)
    states = rollout(x0, np.broadcast_to(u[..., None, :], u.shape[:-1] + (n_extra, 2)), dt_s, grade=grade)
    return states[..., 1:, :2]
