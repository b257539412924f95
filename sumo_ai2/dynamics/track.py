"""Path tracking: a predicted or reference path driven by the bicycle model with controls re-derived every step.

Two implementations of the same scheme (:func:`track_path`), as for :func:`~sumo_ai2.dynamics.integrate.rollout`:
a compiled kernel (numba) for grades given as a table (None, a constant, or a
:class:`~sumo_ai2.dynamics.grade.GradeProfile`: the analyzer's case) and a numpy loop over steps for an arbitrary
grade callable. Tests hold them equal.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, prange

from sumo_ai2.arrays import check_array, wrap_angle
from sumo_ai2.dynamics.bicycle import G_MPS2
from sumo_ai2.dynamics.controls import DEFAULT_LIMITS, ControlLimits, clip_controls
from sumo_ai2.dynamics.grade import GradeLike, as_grade_fn
from sumo_ai2.dynamics.integrate import _grade_at, _grade_table, _rk4_table, rk4_step

NEAR_M = 0.05
"""Closer than this to the lookahead point, the heading is held (atan2 of a vanishing chord is noise)."""


def track_path(x0: np.ndarray, path_xy: np.ndarray, dt_s: float, grade: GradeLike = None,
               lookahead_steps: int = 3, limits: ControlLimits = DEFAULT_LIMITS) -> np.ndarray:
    """Follow a predicted path with controls re-derived at every step, integrated by RK4.

    At step k (state p, psi, v on the path P_0 = p(t0), P_1..P_n):
        a_k     = (v*_{k+1} - v_k) / dt + g sin(alpha(s_k)),  v*_{k+1} = mean speed of the path segments
                  around P_{k+1} (|P_{k+1} - P_k| / dt and |P_{k+2} - P_{k+1}| / dt)
        omega_k = 2 wrap(atan2(P_{k+L} - p) - psi) / (L dt),  L = min(lookahead_steps, n - k)
    (on a circular arc the chord to L steps ahead turns by L omega dt / 2, so omega is recovered exactly), then
    both are clipped to the physical bounds of ``limits``.

    Args:
        x0: (..., 4) current state. path_xy: (..., n, 2) predicted positions at t0 + dt .. t0 + n dt.
        dt_s: step [s]. grade: as in :func:`~sumo_ai2.dynamics.integrate.rollout`.

    Returns:
        (..., n + 1, 4) states; index 0 is ``x0``.
    """
    x0 = check_array("x0", x0, trailing=(4,))
    path = check_array("path_xy", path_xy, trailing=(None, 2))
    lead = np.broadcast_shapes(x0.shape[:-1], path.shape[:-2])
    n = path.shape[-2]
    pts = np.concatenate([np.broadcast_to(x0[..., None, :2], lead + (1, 2)),
                          np.broadcast_to(path, lead + path.shape[-2:])], axis=-2)  # (..., n+1, 2)
    seg_speed = np.linalg.norm(np.diff(pts, axis=-2), axis=-1) / dt_s  # (..., n)
    v_target = seg_speed.copy()
    v_target[..., :-1] = 0.5 * (seg_speed[..., :-1] + seg_speed[..., 1:])
    tab = _grade_table(grade, lead)
    if tab is not None:
        out = np.empty(lead + (n + 1, 4))
        _track_table(np.ascontiguousarray(np.broadcast_to(x0, lead + (4,)).reshape(-1, 4)),
                     np.ascontiguousarray(pts.reshape(-1, n + 1, 2)), np.ascontiguousarray(v_target.reshape(-1, n)),
                     float(dt_s), int(lookahead_steps), tab[0], tab[1], tab[2], _limits(limits),
                     out.reshape(-1, n + 1, 4))
        return out
    grade_fn = as_grade_fn(grade)
    z = np.zeros(lead + (5,))
    z[..., :4] = x0
    out = np.empty(lead + (n + 1, 4))
    out[..., 0, :] = z[..., :4]
    for k in range(n):
        steps = min(lookahead_steps, n - k)
        delta = pts[..., k + steps, :] - z[..., :2]
        far = np.linalg.norm(delta, axis=-1) > NEAR_M
        psi_d = np.where(far, np.arctan2(delta[..., 1], delta[..., 0]), z[..., 2])
        omega = 2.0 * wrap_angle(psi_d - z[..., 2]) / (steps * dt_s)
        accel = (v_target[..., k] - z[..., 3]) / dt_s + G_MPS2 * np.sin(grade_fn(z[..., 4]))
        u = clip_controls(np.stack([accel, omega], axis=-1), z[..., 3], limits)
        z = rk4_step(z, u, dt_s, grade_fn)
        out[..., k + 1, :] = z[..., :4]
    return out


def _limits(limits: ControlLimits) -> np.ndarray:
    """The bounds :func:`~sumo_ai2.dynamics.controls.clip_controls` applies, as the kernel's (4,) array."""
    return np.array([limits.a_min_mps2, limits.a_max_mps2, limits.omega_max_radps, limits.a_lat_max_mps2])


@njit(cache=True, nogil=True, parallel=True)
def _track_table(x0, pts, v_target, dt, lookahead, table, rows, step_m, bounds, out):
    """x0 (P, 4), pts (P, n + 1, 2) with pts[:, 0] = x0's position, v_target (P, n), grade table (G, S) sampled
    every step_m, rows (P,), bounds [a_min, a_max, omega_max, a_lat_max] -> out (P, n + 1, 4)."""
    n_p, n = v_target.shape
    for p in prange(n_p):
        px, py, psi, v = x0[p, 0], x0[p, 1], x0[p, 2], x0[p, 3]
        s = 0.0
        r = rows[p]
        out[p, 0, 0], out[p, 0, 1], out[p, 0, 2], out[p, 0, 3] = px, py, psi, v
        for k in range(n):
            steps = min(lookahead, n - k)
            dx, dy = pts[p, k + steps, 0] - px, pts[p, k + steps, 1] - py
            psi_d = math.atan2(dy, dx) if math.hypot(dx, dy) > NEAR_M else psi
            turn = (psi_d - psi + math.pi) % (2.0 * math.pi) - math.pi
            w = 2.0 * turn / (steps * dt)
            a = (v_target[p, k] - v) / dt + G_MPS2 * math.sin(_grade_at(table, r, step_m, s))
            a = min(max(a, bounds[0]), bounds[1])
            w_cap = min(bounds[2], bounds[3] / max(v, 1e-3))
            w = min(max(w, -w_cap), w_cap)
            px, py, psi, v, s = _rk4_table(px, py, psi, v, s, a, w, dt, table, r, step_m)
            out[p, k + 1, 0], out[p, k + 1, 1], out[p, k + 1, 2], out[p, k + 1, 3] = px, py, psi, v
