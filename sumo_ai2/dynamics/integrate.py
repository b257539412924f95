"""Fourth-order Runge-Kutta integration of the bicycle model with piecewise-constant controls.

Paper Section 3.1.2: with ``u`` held constant over each step ``dt``::

    k1 = f(x_n, u_n)
    k2 = f(x_n + dt/2 k1, u_n)
    k3 = f(x_n + dt/2 k2, u_n)
    k4 = f(x_n + dt k3, u_n)
    x_{n+1} = x_n + dt/6 (k1 + 2 k2 + 2 k3 + k4)

The distance travelled ``s`` (ds/dt = v) is integrated alongside the state by the same stages, and the grade
in each stage is evaluated at that stage's ``s``: the grade profile is an input along the path, not a
constant of the rollout.

Two implementations of the same scheme: a compiled kernel (numba) for grades given as a table (None, a
constant, or a :class:`~sumo_ai2.dynamics.grade.GradeProfile`: the analyzer's case, about 100x a Python loop)
and a numpy loop over steps for an arbitrary grade callable. Tests hold them equal.
"""

from __future__ import annotations

import numpy as np
from numba import njit, prange

from sumo_ai2.arrays import check_array
from sumo_ai2.dynamics.bicycle import CONTROL_DIM, G_MPS2, STATE_DIM, derivative
from sumo_ai2.dynamics.grade import GradeFn, GradeLike, GradeProfile, as_grade_fn


def _augmented_derivative(z: np.ndarray, u: np.ndarray, grade_fn: GradeFn) -> np.ndarray:
    """d/dt [p_x, p_y, psi, v, s] with alpha = grade_fn(s). z: (..., 5), u: (..., 2)."""
    dx = derivative(z[..., :STATE_DIM], u, grade_fn(z[..., STATE_DIM]))
    return np.concatenate([dx, np.maximum(z[..., 3:4], 0.0)], axis=-1)


def rk4_step(z: np.ndarray, u: np.ndarray, dt_s: float, grade_fn: GradeFn) -> np.ndarray:
    """One RK4 step of the augmented state ``z = [p_x, p_y, psi, v, s]`` (..., 5) under control ``u`` (..., 2).

    The speed is clamped at 0 after the step (vehicles stop, they do not reverse).
    """
    k1 = _augmented_derivative(z, u, grade_fn)
    k2 = _augmented_derivative(z + 0.5 * dt_s * k1, u, grade_fn)
    k3 = _augmented_derivative(z + 0.5 * dt_s * k2, u, grade_fn)
    k4 = _augmented_derivative(z + dt_s * k3, u, grade_fn)
    z_next = z + dt_s / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
    z_next[..., 3] = np.maximum(z_next[..., 3], 0.0)
    return z_next


@njit(cache=True, nogil=True, inline="always")
def _derivative_one(px, py, psi, v, a, w, alpha):
    """The augmented derivative (bicycle.derivative plus ds/dt) for one vehicle, as a tuple."""
    vp = max(v, 0.0)
    dv = a - G_MPS2 * np.sin(alpha)
    if v <= 0.0 and dv < 0.0:
        dv = 0.0
    return vp * np.cos(psi), vp * np.sin(psi), w, dv, vp


@njit(cache=True, nogil=True, inline="always")
def _grade_at(table, row, step_m, s):
    pos = min(max(s / step_m, 0.0), table.shape[1] - 1.0)
    lo = int(pos)
    hi = min(lo + 1, table.shape[1] - 1)
    w = pos - lo
    return (1.0 - w) * table[row, lo] + w * table[row, hi]


@njit(cache=True, nogil=True, inline="always")
def _rk4_table(px, py, psi, v, s, a, w, dt, table, r, step_m):
    """One RK4 step of one vehicle under controls (a, w) on grade table row r -> (px, py, psi, v, s); the speed
    clamped at 0 after the step, as in :func:`rk4_step`."""
    h = 0.5 * dt
    k1 = _derivative_one(px, py, psi, v, a, w, _grade_at(table, r, step_m, s))
    k2 = _derivative_one(px + h * k1[0], py + h * k1[1], psi + h * k1[2], v + h * k1[3], a, w,
            _grade_at(table, r, step_m, s + h * k1[4]))
    k3 = _derivative_one(px + h * k2[0], py + h * k2[1], psi + h * k2[2], v + h * k2[3], a, w,
            _grade_at(table, r, step_m, s + h * k2[4]))
    k4 = _derivative_one(px + dt * k3[0], py + dt * k3[1], psi + dt * k3[2], v + dt * k3[3], a, w,
            _grade_at(table, r, step_m, s + dt * k3[4]))
    c = dt / 6.0
    return (px + c * (k1[0] + 2.0 * k2[0] + 2.0 * k3[0] + k4[0]),
            py + c * (k1[1] + 2.0 * k2[1] + 2.0 * k3[1] + k4[1]),
            psi + c * (k1[2] + 2.0 * k2[2] + 2.0 * k3[2] + k4[2]),
            max(v + c * (k1[3] + 2.0 * k2[3] + 2.0 * k3[3] + k4[3]), 0.0),
            s + c * (k1[4] + 2.0 * k2[4] + 2.0 * k3[4] + k4[4]))


@njit(cache=True, nogil=True, parallel=True)
def _rollout_table(x0, u, dt, table, rows, step_m, out):
    """x0 (P, 4), u (P, T, 2), grade table (G, S) sampled every step_m, rows (P,) -> out (P, T + 1, 4)."""
    n_p, n_t = u.shape[0], u.shape[1]
    for p in prange(n_p):
        px, py, psi, v = x0[p, 0], x0[p, 1], x0[p, 2], x0[p, 3]
        s = 0.0
        r = rows[p]
        out[p, 0, 0], out[p, 0, 1], out[p, 0, 2], out[p, 0, 3] = px, py, psi, v
        for n in range(n_t):
            px, py, psi, v, s = _rk4_table(px, py, psi, v, s, u[p, n, 0], u[p, n, 1], dt, table, r, step_m)
            out[p, n + 1, 0], out[p, n + 1, 1], out[p, n + 1, 2], out[p, n + 1, 3] = px, py, psi, v


def _grade_table(grade, lead: tuple):
    """(table (G, S), rows (P,), step_m) for a tabulated grade, or None for an arbitrary callable."""
    n = int(np.prod(lead)) if lead else 1
    if grade is None or not callable(grade):
        value = 0.0 if grade is None else float(grade)
        as_grade_fn(value)  # validates the angle
        return np.full((1, 1), value), np.zeros(n, np.int64), 1.0
    if isinstance(grade, GradeProfile):
        k = grade.grade_rad.shape[0]
        if lead[:1] != (k,):
            raise ValueError(f"grade: a GradeProfile of {k} vehicles needs leading dimension {k}, got {lead}")
        rows = np.broadcast_to(np.arange(k).reshape((k,) + (1,) * (len(lead) - 1)), lead).reshape(-1)
        return np.ascontiguousarray(grade.grade_rad), np.ascontiguousarray(rows), float(grade.step_m)
    return None


def rollout(x0: np.ndarray, controls: np.ndarray, dt_s: float, grade: GradeLike = None) -> np.ndarray:
    """Integrate the bicycle model from ``x0`` under piecewise-constant ``controls``.

    Args:
        x0: (..., 4) initial state [p_x_m, p_y_m, psi_rad, v_mps].
        controls: (..., T, 2) [a_mps2, omega_radps] held constant over each step; leading dims broadcast
            against ``x0``'s (e.g. hosts x behaviours x samples).
        dt_s: step length [s], > 0.
        grade: None (flat), a float grade angle [rad], or a callable mapping distance travelled [m]
            (array of the broadcast leading shape) to the grade angle [rad] (same shape).

    Returns:
        (..., T + 1, 4) states; index 0 is ``x0``.

    Raises:
        ValueError: naming the argument, for wrong shapes, NaNs or a non-positive ``dt_s``.
    """
    x0 = check_array("x0", x0, trailing=(STATE_DIM,))
    controls = check_array("controls", controls, trailing=(None, CONTROL_DIM))
    if not (np.isfinite(dt_s) and dt_s > 0):
        raise ValueError(f"dt_s must be a positive number, got {dt_s!r}")
    try:
        lead = np.broadcast_shapes(x0.shape[:-1], controls.shape[:-2])
    except ValueError:
        raise ValueError(
            f"x0 leading shape {x0.shape[:-1]} does not broadcast with controls leading shape "
            f"{controls.shape[:-2]}"
        ) from None
    n_steps = controls.shape[-2]
    tab = _grade_table(grade, lead)
    if tab is not None:
        x_flat = np.ascontiguousarray(np.broadcast_to(x0, lead + (STATE_DIM,)).reshape(-1, STATE_DIM))
        u_flat = np.ascontiguousarray(np.broadcast_to(controls, lead + controls.shape[-2:])
                                      .reshape(-1, n_steps, CONTROL_DIM))
        out = np.empty((x_flat.shape[0], n_steps + 1, STATE_DIM))
        _rollout_table(x_flat, u_flat, float(dt_s), tab[0], tab[1], tab[2], out)
        return out.reshape(lead + (n_steps + 1, STATE_DIM))
    grade_fn = as_grade_fn(grade)
    z = np.zeros(lead + (STATE_DIM + 1,))
    z[..., :STATE_DIM] = x0
    u_all = np.broadcast_to(controls, lead + controls.shape[-2:])
    out = np.empty(lead + (n_steps + 1, STATE_DIM))
    out[..., 0, :] = z[..., :STATE_DIM]
    for n in range(n_steps):
        z = rk4_step(z, u_all[..., n, :], dt_s, grade_fn)
        out[..., n + 1, :] = z[..., :STATE_DIM]
    return out
