"""Stopping at a known point: the future of a vehicle held by a red light (closed form).

A vehicle at speed v0 that stops after distance d with constant deceleration a = v0^2 / (2 d) covers

    s(t) = v0 t - a t^2 / 2   for t <= v0 / a,     s(t) = d   afterwards,

with speed v(t) = max(v0 - a t, 0). Below 0.1 m/s or 0.1 m it holds its position (s = 0).
"""

from __future__ import annotations

import numpy as np


def stop_profile(v0_mps, d_m, t_s) -> tuple[np.ndarray, np.ndarray]:
    """Distance s (..., T) [m] and speed (..., T) [m/s] of stopping from v0 (...) within d (...) at times t (T,)."""
    v0 = np.maximum(np.asarray(v0_mps, dtype=float), 0.0)[..., None]
    d = np.maximum(np.asarray(d_m, dtype=float), 0.0)[..., None]
    t = np.asarray(t_s, dtype=float)
    moving = (v0 > 0.1) & (d > 0.1)
    a = np.where(moving, v0**2 / (2.0 * np.where(moving, d, 1.0)), 1.0)
    t_stop = np.where(moving, v0 / a, 0.0)
    tc = np.minimum(t, t_stop)
    s = np.where(moving, v0 * tc - 0.5 * a * tc**2, 0.0)
    v = np.where(moving, np.maximum(v0 - a * t, 0.0), 0.0)
    return s, v
