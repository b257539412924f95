"""Exact solution of the bicycle model on a flat road under constant controls (the extension's fast path).

With constant commanded acceleration a and yaw rate omega on a flat road (alpha = 0), eq. ``state_space``
integrates in closed form. Writing the position as a complex number p = p_x + i p_y::

    v(t)   = v0 + a t                      (until the vehicle stops at t_s = -v0 / a when a < 0)
    psi(t) = psi0 + omega t
    p(t)   = p0 + e^{i psi0} [v0 F1(t) + a F2(t)],
    F1(t)  = int_0^t e^{i omega s} ds   = (e^{i omega t} - 1) / (i omega)
    F2(t)  = int_0^t s e^{i omega s} ds = (e^{i omega t} (1 - i omega t) - 1) / omega^2

with their Taylor series for |omega t| < 1e-2 (where the closed forms cancel catastrophically). After the stop
the position holds (vehicles do not reverse). RK4 converges to this solution (tested); it is used where the
road is flat, because it costs a few transcendental functions per sample instead of sixteen per step.
"""

from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True, nogil=True)
def _positions(x0, u, t_s, out):
    """Kernel: x0 (R, 4), u (R, 2), t_s (K,), out (R, K, 2) (module docstring)."""
    for r in range(x0.shape[0]):
        px, py, psi, v0 = x0[r, 0], x0[r, 1], x0[r, 2], x0[r, 3]
        a, w = u[r, 0], u[r, 1]
        stop = -v0 / a if a < 0 else np.inf
        c0, s0 = np.cos(psi), np.sin(psi)
        for k in range(t_s.shape[0]):
            t = min(t_s[k], stop)  # moving time: after a stop the position holds
            th = w * t
            if abs(th) < 1e-2:  # series: the closed forms cancel catastrophically here
                th2 = th * th
                f1r = t * (1 - th2 / 6)
                f1i = t * th * (0.5 - th2 / 24)
                f2r = t * t * (0.5 - th2 / 8)
                f2i = t * t * th * (1 / 3 - th2 / 30)
            else:
                c, s = np.cos(th), np.sin(th)
                f1r = s / w
                f1i = (1 - c) / w
                f2r = (c + th * s - 1) / (w * w)
                f2i = (s - th * c) / (w * w)
            re = v0 * f1r + a * f2r
            im = v0 * f1i + a * f2i
            out[r, k, 0] = px + c0 * re - s0 * im
            out[r, k, 1] = py + s0 * re + c0 * im


def constant_control_positions(x0: np.ndarray, u: np.ndarray, t_s: np.ndarray) -> np.ndarray:
    """Positions at times ``t_s`` after t0 under constant controls on a flat road.

    Args:
        x0: (..., 4) [p_x_m, p_y_m, psi_rad, v_mps] with v >= 0. u: (..., 2) [a_mps2, omega_radps].
        t_s: (K,) times >= 0 [s].

    Returns:
        (..., K, 2) positions [m] (a compiled loop: one pass, no temporaries).
    """
    lead = np.broadcast_shapes(np.shape(x0)[:-1], np.shape(u)[:-1])
    x = np.ascontiguousarray(np.broadcast_to(np.asarray(x0, dtype=float), lead + (4,)).reshape(-1, 4))
    uu = np.ascontiguousarray(np.broadcast_to(np.asarray(u, dtype=float), lead + (2,)).reshape(-1, 2))
    t = np.ascontiguousarray(np.asarray(t_s, dtype=float).reshape(-1))
    out = np.empty((x.shape[0], t.shape[0], 2))
    _positions(x, uu, t, out)
    return out.reshape(lead + (t.shape[0], 2))
