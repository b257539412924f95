"""The decoder's last steps at inference, compiled: priors, central mode and mode probabilities written straight
into the caller's output arrays (the analysis step's modes buffer).

:meth:`~sumo_ai2.predict.model.HGT._decode` adds each mode's constant-acceleration prior
(:meth:`~sumo_ai2.predict.model.HGT.anchors`) to the heads' residual paths and replaces mode 0 by the
probability-weighted mean of modes 1..M-1 (``central_mode``); the API then scattered each block of agents into
the (S, B, N, M, T, 2) output and took the softmax of the logits. Done with torch that is five passes over a
block's paths (the priors, their sum, the centre, the copy out, the zeros of the priors' broadcast) and an
advanced-index assignment, about a quarter of a default-scenario prediction; here it is one pass per path
sample. The numbers are those of the torch path up to float32 rounding
(``tests/predict/test_checkpoint_api.py::test_compiled_finish_and_shared_history_equal_the_model_path``).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, prange


@njit(cache=True, nogil=True, parallel=True)
def _finish(residual, logits, xy, vel, accel, t_s, central, s_idx, n_idx, out, prob):
    """Kernel of :func:`finish_rows` (shapes there)."""
    n_r, n_b, n_m, n_t = residual.shape[0], residual.shape[1], residual.shape[2], residual.shape[3]
    first = 1 if central and n_m > 1 else 0
    for r in prange(n_r):  # rows write distinct (scene, slot) entries
        s_m = np.empty((n_m, n_t))
        w = np.empty(n_m)
        centre = np.empty((n_t, 2))
        s, n = s_idx[r], n_idx[r]
        v0 = math.sqrt(vel[r, 0] * vel[r, 0] + vel[r, 1] * vel[r, 1])
        ux, uy = vel[r, 0] / max(v0, 1e-3), vel[r, 1] / max(v0, 1e-3)
        for m in range(n_m):  # HGT.anchors: distance along the heading, held once a braking prior stops
            a = accel[m]
            t_stop = v0 / max(-a, 1e-6) if a < 0 else np.inf
            for k in range(n_t):
                t = t_s[k]
                s_m[m, k] = v0 * t + 0.5 * a * t * t if t < t_stop else v0 * v0 / (2.0 * max(-a, 1e-6))
        for b in range(n_b):
            top = -np.inf
            for m in range(n_m):
                top = max(top, logits[r, b, m])
            total = 0.0
            for m in range(n_m):
                w[m] = math.exp(logits[r, b, m] - top)
                total += w[m]
            for m in range(n_m):
                prob[s, b, n, m] = w[m] / total
            if first:  # the centre's weights: softmax over modes 1..M-1
                top = -np.inf
                for m in range(1, n_m):
                    top = max(top, logits[r, b, m])
                total = 0.0
                for m in range(1, n_m):
                    w[m] = math.exp(logits[r, b, m] - top)
                    total += w[m]
                for m in range(1, n_m):
                    w[m] /= total
            for k in range(n_t):
                centre[k, 0] = 0.0
                centre[k, 1] = 0.0
            for m in range(first, n_m):  # each mode's path written in order (contiguous)
                for k in range(n_t):
                    px = residual[r, b, m, k, 0] + xy[r, 0] + s_m[m, k] * ux
                    py = residual[r, b, m, k, 1] + xy[r, 1] + s_m[m, k] * uy
                    out[s, b, n, m, k, 0] = px
                    out[s, b, n, m, k, 1] = py
                    centre[k, 0] += w[m] * px
                    centre[k, 1] += w[m] * py
            if first:
                for k in range(n_t):
                    out[s, b, n, 0, k, 0] = centre[k, 0]
                    out[s, b, n, 0, k, 1] = centre[k, 1]


def finish_rows(residual: np.ndarray, logits: np.ndarray, xy: np.ndarray, vel: np.ndarray, accel: np.ndarray,
                t_s: np.ndarray, central: bool, s_idx: np.ndarray, n_idx: np.ndarray, out: np.ndarray,
                prob: np.ndarray) -> None:
    """Priors, central mode and probabilities of R decoded agents, written into ``out`` and ``prob`` (in place).

    Args:
        residual: (R, B, M, T, 2) the heads' residual paths [m]; logits: (R, B, M) their mode logits (any
            strides: the heads' mode-major views).
        xy, vel: (R, 2) the agents' positions [m] and velocities [m/s] at t0 (scene frame).
        accel: (M,) the priors' accelerations [m/s^2]; t_s: (T,) the path times [s]; central: mode 0 is the
            probability-weighted mean of the others.
        s_idx, n_idx: (R,) the scene and slot of each agent in ``out`` (S, B, N, M, T, 2) and ``prob``
            (S, B, N, M).
    """
    _finish(residual, logits, np.ascontiguousarray(xy, dtype=np.float64),
            np.ascontiguousarray(vel, dtype=np.float64), np.ascontiguousarray(accel, dtype=np.float64),
            np.ascontiguousarray(t_s, dtype=np.float64), bool(central), np.ascontiguousarray(s_idx, dtype=np.int64),
            np.ascontiguousarray(n_idx, dtype=np.int64), out, prob)
