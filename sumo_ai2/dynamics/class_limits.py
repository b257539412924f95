"""Acceleration limits by vehicle class, and a plan's speed profile held within them.

A host plan extrapolates the host's observed controls (``last_step``, ``average``), follows a learnt path
(``self_prediction``) or tracks its lane; the tracking controller and the learnt path know nothing of the
vehicle, so a bus could be planned to pull away at 5 m/s^2. :func:`limit_acceleration` keeps every plan's
speed profile within the vehicle's own bounds, ``-emergency_decel <= dv/dt <= accel``, and lays the new
distances along the plan's own path (its geometry is kept; past its end, along its last heading).

The bounds (:data:`CLASS_LIMITS`) are SUMO's vehicle-class defaults (``accel`` and ``emergencyDecel`` of
the vType documentation, "Vehicle Type Parameter Defaults"); a live run takes each vehicle's own vType values
from the simulation instead (``sim/vtype_limits.py``), so a user's vTypes count.
"""

from __future__ import annotations

import numpy as np

#: vClass -> (largest acceleration [m/s^2], emergency deceleration [m/s^2], a positive number).
CLASS_LIMITS: dict[str, tuple[float, float]] = {
    "passenger": (2.6, 9.0), "private": (2.6, 9.0), "taxi": (2.6, 9.0), "evehicle": (2.6, 9.0),
    "emergency": (2.6, 9.0), "authority": (2.6, 9.0), "army": (2.6, 9.0), "vip": (2.6, 9.0),
    "delivery": (2.6, 9.0), "custom1": (2.6, 9.0), "custom2": (2.6, 9.0),
    "truck": (1.3, 7.0), "trailer": (1.1, 7.0), "bus": (1.2, 7.0), "coach": (2.0, 7.0),
    "motorcycle": (6.0, 10.0), "moped": (1.1, 7.0), "bicycle": (1.2, 7.0), "scooter": (1.2, 7.0),
    "tram": (1.0, 7.0), "rail_urban": (1.0, 7.0), "rail": (0.25, 5.0), "rail_electric": (0.5, 5.0),
    "rail_fast": (0.5, 5.0),
}
DEFAULT_LIMITS = (2.6, 9.0)  # an unknown class: a passenger car's


def class_limits(vclass) -> tuple[np.ndarray, np.ndarray]:
    """(N,) vehicle classes -> (accel_max (N,) [m/s^2], decel_max (N,) [m/s^2], positive)."""
    rows = np.array([CLASS_LIMITS.get(str(c), DEFAULT_LIMITS) for c in vclass], dtype=float).reshape(-1, 2)
    return rows[:, 0], rows[:, 1]


def limit_acceleration(plans: np.ndarray, dt_s: float, accel_max_mps2, decel_max_mps2) -> np.ndarray:
    """Plans whose speed profiles stay within each host's acceleration bounds.

    Args:
        plans: (S, B, T + 1, 4) [x_m, y_m, heading_rad, speed_mps]; index 0 is the host now (kept).
        dt_s: step [s].
        accel_max_mps2, decel_max_mps2: (S,) bounds [m/s^2], both positive (decel_max: the largest braking).

    Returns:
        (S, B, T + 1, 4) plans; rows already within the bounds are returned unchanged (bit for bit).
    """
    plans = np.asarray(plans, dtype=float)
    s, b, t1, _ = plans.shape
    a_max = np.broadcast_to(np.asarray(accel_max_mps2, float), (s,))[:, None]
    d_max = np.broadcast_to(np.asarray(decel_max_mps2, float), (s,))[:, None]
    v = plans[..., 3]  # (S, B, T + 1)
    dv = np.diff(v, axis=-1)
    tol = 1e-9
    bad = ((dv > a_max[..., None] * dt_s + tol) | (dv < -d_max[..., None] * dt_s - tol)).any(axis=-1)  # (S, B)
    if not bad.any():
        return plans
    out = plans.copy()
    si, bi = np.nonzero(bad)
    rows = plans[si, bi]  # (R, T + 1, 4)
    up, down = a_max[si] * dt_s, d_max[si] * dt_s  # (R, 1)
    v_new = rows[..., 3].copy()
    for k in range(1, t1):  # sequential in time, batched over the rows
        prev = v_new[:, k - 1:k]
        v_new[:, k:k + 1] = np.minimum(np.maximum(rows[:, k:k + 1, 3], np.maximum(prev - down, 0.0)), prev + up)
    # distance along the plan from its own speeds (trapezoid), so an unchanged prefix maps onto itself
    s_old = np.concatenate([np.zeros((len(si), 1)), np.cumsum(0.5 * (rows[:, 1:, 3] + rows[:, :-1, 3]) * dt_s, axis=1)],
                           axis=1)
    s_new = np.concatenate([np.zeros((len(si), 1)), np.cumsum(0.5 * (v_new[:, 1:] + v_new[:, :-1]) * dt_s, axis=1)],
                           axis=1)
    for r in range(len(si)):
        row, so, sn = rows[r], s_old[r], s_new[r]
        psi = np.unwrap(row[:, 2])
        x, y, h = (np.interp(sn, so, row[:, 0]), np.interp(sn, so, row[:, 1]), np.interp(sn, so, psi))
        past = sn > so[-1]  # beyond the plan's own path: straight on along its last heading
        if past.any():
            extra = sn[past] - so[-1]
            x[past] = row[-1, 0] + extra * np.cos(psi[-1])
            y[past] = row[-1, 1] + extra * np.sin(psi[-1])
            h[past] = psi[-1]
        out[si[r], bi[r], :, :3] = np.stack([x, y, h], axis=-1)
    out[si, bi, :, 3] = v_new
    return out
