"""Which pair-modes can still breach past the prediction horizon (the analysis step's extension filter).

An ambient mode without a breach within the horizon is extended (eq. state_space_horizon) either by its last
controls (:func:`~sumo_ai2.dynamics.extend.extension`) or along its lane
(:func:`~sumo_ai2.dynamics.lane_extend.lane_extension`). Integrating every such mode costs more than the rest of
the HF-TTC stage, and most of them cannot come near their host in the extension time t. This module bounds, per
pair-mode and without integrating it, how far each extended path can leave a straight line, and keeps the
pair-mode only if the two straight lines come within the breach distance plus those bounds.

For a path p(tau) and a velocity w, dev = max over tau in [0, t] of |p(tau) - p(0) - w tau|. Then the relative
position of ambient a and host h satisfies |d(tau)| >= |g + (w_a - w_h) tau| - dev_a - dev_h (g their offset at
the horizon end), and a breach (|lon| <= r_long, |lat| <= r_lat in the host frame) needs |d| <= hypot(r_long,
r_lat). The straight lines' closest approach over [0, t] is solved in closed form. The bounds (all from the
same end state as the extensions: :func:`~sumo_ai2.dynamics.extend.end_state`, speed v, heading psi, clipped
acceleration a and yaw rate omega):

- host: its extension is known (its plan runs past the horizon): dev_h is measured on the samples against its
  last step's velocity.
- controls extension, w = v (cos psi, sin psi): the speed changes by at most |a| tau and the heading by
  |omega| tau, so dev <= |a| t^2 / 2 + |omega| (v t^2 / 2 + |a| t^3 / 3).
- lane extension, w = v T0 with T0 the direction of the lane's first segment at the vehicle (every mode of a
  vehicle follows the same sampled centreline C): C advances by (P_j+1 - P_j) / ds per metre of station, so
  C(s_e + s) - C(s_e) - s T0 is at most s e_C with e_C = max_j |(P_j+1 - P_j) / ds - T0| (0 on a straight
  lane; :func:`lane_bend`); the distance travelled s = v t + a t^2 / 2 (held at a stop) differs from v t by at
  most |a| t^2 / 2; the lateral cubic moves the offset by at most one lane width (a lane change starts from
  within half a width of the centre it leaves, on the side it moves to; a return to the centre starts within
  half a width of it) plus (4/27) T |r| (the Hermite rate term, T <= 3 s the longest lane change, r = v
  sin(psi - theta) the lateral rate, |sin(psi - theta)| <= |sin(psi - theta_0)| + pi e_C); the normal turns
  with the lane, which moves an offset of at most 2.5 widths (the extension's own limit) by 2.5 w 8 e_C (its
  start included).
- a mode of a vehicle with a lane may end off it (then it keeps the controls extension): it is kept if either
  test keeps it.
- between samples the HF-TTC kernel interpolates the offsets in the host's turning frame, which can pass up to
  |dpsi| |d| closer than the straight interpolant: the breach distance is widened by the host's largest heading
  step over the extension (and the relative speed it can reach), and 0.5 m is added for float32 modes.

The bounds use no tolerance tuned on data; the one term not proved is the relative step speed in the turning
widening, taken generously (the host's largest step speed plus twice the ambient's largest speed plus 2 m/s;
it is multiplied by the host's heading step, about 0.001 rad on a highway). The analysis test holds the
filtered HF-TTC equal to extending every pair-mode without a breach, on straight and bending lanes.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, prange

from sumo_ai2.dynamics.controls import DEFAULT_LIMITS, ControlLimits
from sumo_ai2.dynamics.lane_follow import DEFAULT_LANE_FOLLOWING, LaneFollowing

SLACK_M = 0.5
"""Added to the breach distance: float32 modes, the end state computed in float64 here and float32 there."""
HERMITE_RATE_MAX = 4.0 / 27.0
"""Largest value of the Hermite rate basis tau (1 - tau)^2 on [0, 1]."""


@njit(cache=True, nogil=True)
def _bend(centre, ds_m, t0, err):
    """Kernel of :func:`lane_bend`."""
    for v in range(centre.shape[0]):
        fx, fy = (centre[v, 1, 0] - centre[v, 0, 0]) / ds_m, (centre[v, 1, 1] - centre[v, 0, 1]) / ds_m
        first = math.sqrt(fx * fx + fy * fy)
        if first <= 1e-9:
            t0[v, 0], t0[v, 1], err[v] = 1.0, 0.0, np.inf
            continue
        tx, ty = fx / first, fy / first
        worst = 0.0
        for j in range(centre.shape[1] - 1):
            sx = (centre[v, j + 1, 0] - centre[v, j, 0]) / ds_m - tx
            sy = (centre[v, j + 1, 1] - centre[v, j, 1]) / ds_m - ty
            worst = max(worst, math.sqrt(sx * sx + sy * sy))
        t0[v, 0], t0[v, 1], err[v] = tx, ty, worst


def lane_bend(centre_xy: np.ndarray, ds_m: float) -> tuple[np.ndarray, np.ndarray]:
    """(V, 2) unit direction T0 of each centreline's first segment and (V,) e_C = max_j |(P_j+1 - P_j) / ds - T0|
    (module docstring) of centrelines (V, P, 2) sampled every ``ds_m`` (P >= 2); e_C = inf where the first
    segment has no length."""
    centre = np.ascontiguousarray(centre_xy, dtype=np.float64)
    t0, err = np.empty((centre.shape[0], 2)), np.empty(centre.shape[0])
    _bend(centre, float(ds_m), t0, err)
    return t0, err


@njit(cache=True, nogil=True)
def _closest(gx, gy, wx, wy, t_s):
    """Smallest |g + w tau| over tau in [0, t_s]."""
    ww = wx * wx + wy * wy
    tau = 0.0 if ww < 1e-12 else min(max(-(gx * wx + gy * wy) / ww, 0.0), t_s)
    return math.sqrt((gx + wx * tau) ** 2 + (gy + wy * tau) ** 2)


@njit(cache=True, nogil=True)
def _host_line(path, t_end, n_ext, dt_s):
    """Of one host path (T', 3): its position at ``t_end``, its last step's velocity there, the largest
    distance of its extension's samples from that straight line, its largest heading step and step speed."""
    hx, hy = path[t_end, 0], path[t_end, 1]
    vx, vy = (hx - path[t_end - 1, 0]) / dt_s, (hy - path[t_end - 1, 1]) / dt_s
    dev, turn, vmax = 0.0, 0.0, 0.0
    for k in range(1, n_ext + 1):
        p, q = path[t_end + k], path[t_end + k - 1]
        dev = max(dev, math.sqrt((p[0] - hx - vx * k * dt_s) ** 2 + (p[1] - hy - vy * k * dt_s) ** 2))
        turn = max(turn, abs((p[2] - q[2] + math.pi) % (2.0 * math.pi) - math.pi))
        vmax = max(vmax, math.sqrt((p[0] - q[0]) ** 2 + (p[1] - q[1]) ** 2) / dt_s)
    return hx, hy, vx, vy, dev, turn, vmax


@njit(cache=True, nogil=True)
def _mode_lines(x1, y1, x2, y2, x3, y3, tx, ty, e_c, width, t_s, dt_s, a_min, a_max, w_max, a_lat, v_min, cubic_t_s):
    """The straight lines of one mode's extensions from its last three positions (module docstring): bounded,
    the end speed v, the largest speed v + max(a, 0) t, the unit heading (ux, uy), dev_c of its controls
    extension about v (ux, uy) and dev_l of its lane extension about v (tx, ty), (tx, ty) the lane's first
    direction and e_c its bend (dev_l is meaningless without a lane). bounded is False for a mode reversing
    within a step (no line to bound it by)."""
    ax, ay, bx, by = x2 - x1, y2 - y1, x3 - x2, y3 - y2
    len_a, len_b = math.sqrt(ax * ax + ay * ay), math.sqrt(bx * bx + by * by)
    v_a, v_b = len_a / dt_s, len_b / dt_s
    accel = (v_b - v_a) / dt_s
    v = max(v_b + 0.5 * accel * dt_s, 0.0)
    # heading psi = psi_b + omega dt / 2 (end_state's): the bisector of the two segments mirrored about the
    # last one, or psi_b when omega is 0 (a slow mode)
    ux, uy = (bx / len_b, by / len_b) if len_b > 0.0 else (1.0, 0.0)
    omega = 0.0
    if min(v_a, v_b) > v_min:
        omega = math.atan2(ax * by - ay * bx, ax * bx + ay * by) / dt_s
        hx, hy = ux + ax / len_a, uy + ay / len_a
        norm = math.sqrt(hx * hx + hy * hy)
        if norm < 1e-6:
            return False, v, v, ux, uy, np.inf, np.inf
        hx, hy = hx / norm, hy / norm
        along = hx * ux + hy * uy
        ux, uy = 2.0 * along * ux - hx, 2.0 * along * uy - hy
    a = min(max(accel, a_min), a_max)
    w_cap = min(w_max, a_lat / max(v, 1e-3))
    w = min(max(omega, -w_cap), w_cap)
    tt2 = 0.5 * t_s * t_s
    dev_c = abs(a) * tt2 + abs(w) * (v * tt2 + abs(a) * t_s ** 3 / 3.0)
    # |sin(psi - theta)| <= |sin(psi - theta_0)| + |theta - theta_0| <= |u x T0| + pi e_C
    err = abs(ux * ty - uy * tx) + math.pi * e_c
    dev_l = (v * t_s + max(a, 0.0) * tt2) * e_c + abs(a) * tt2 + width \
        + HERMITE_RATE_MAX * cubic_t_s * v * min(1.0, err) + 20.0 * width * e_c
    return True, v, v + max(a, 0.0) * t_s, ux, uy, dev_c, dev_l


@njit(cache=True, nogil=True, parallel=True)
def _reachable(modes, ttc, valid, host_path, n_ext, r_breach, lane_ok, lane_dir, lane_err, lane_w, dt_s, a_min,
               a_max, w_max, a_lat, v_min, cubic_t_s, out):
    """Kernel of :func:`reachable` (shapes there); out (S, B, N, M) bool."""
    n_s, n_b, n_n, n_m, n_t = modes.shape[0], modes.shape[1], modes.shape[2], modes.shape[3], modes.shape[4]
    t_s = n_ext * dt_s
    for s in prange(n_s):
        for b in range(n_b):
            hx, hy, hvx, hvy, host_dev, turn, host_vmax = _host_line(host_path[s, b], n_t - 1, n_ext, dt_s)
            for n in range(n_n):
                tx, ty = lane_dir[s, n, 0], lane_dir[s, n, 1]
                for m in range(n_m):
                    out[s, b, n, m] = False
                    if not valid[s, n] or not math.isinf(ttc[s, b, n, m]):
                        continue
                    x3, y3 = modes[s, b, n, m, n_t - 1, 0], modes[s, b, n, m, n_t - 1, 1]
                    bounded, v, v_top, ux, uy, dev_c, dev_l = _mode_lines(
                        modes[s, b, n, m, n_t - 3, 0], modes[s, b, n, m, n_t - 3, 1], modes[s, b, n, m, n_t - 2, 0],
                        modes[s, b, n, m, n_t - 2, 1], x3, y3, tx, ty, lane_err[s, n], lane_w[s, n], t_s, dt_s,
                        a_min, a_max, w_max, a_lat, v_min, cubic_t_s)
                    if not bounded or turn >= 0.5:  # no line, or a host turning this fast between samples
                        out[s, b, n, m] = True
                        continue
                    # |d_k - d_k-1| / dt: the host's step speed and (generously: lane jumps, the cubic) twice the
                    # ambient's largest speed plus 2 m/s
                    rel_v = host_vmax + 2.0 * v_top + 2.0
                    limit = (r_breach[s, n] + turn * dt_s * rel_v) / (1.0 - turn) + host_dev + SLACK_M
                    gx, gy = x3 - hx, y3 - hy
                    out[s, b, n, m] = _closest(gx, gy, v * ux - hvx, v * uy - hvy, t_s) - dev_c < limit or (
                        lane_ok[s, n] and _closest(gx, gy, v * tx - hvx, v * ty - hvy, t_s) - dev_l < limit)


def mode_lines(last_xy: np.ndarray, lane_dir: np.ndarray, lane_err: np.ndarray, lane_width_m: np.ndarray,
               n_ext: int, dt_s: float, limits: ControlLimits = DEFAULT_LIMITS,
               settings: LaneFollowing = DEFAULT_LANE_FOLLOWING) -> dict:
    """The straight lines and deviation bounds of K modes' extensions (module docstring), as the filter uses
    them: ``last_xy`` (K, 3, 2) [m]; the lanes' first directions (K, 2), e_C (K,) and widths (K,) [m].
    Returns arrays (K,): bounded, v [m/s], (K, 2) heading, dev_c and dev_l [m]."""
    out = {k: [] for k in ("bounded", "v", "heading", "dev_c", "dev_l")}
    for (p1, p2, p3), d, e, w in zip(np.asarray(last_xy, float), lane_dir, lane_err, lane_width_m):
        ok, v, _, ux, uy, dev_c, dev_l = _mode_lines(
            p1[0], p1[1], p2[0], p2[1], p3[0], p3[1], float(d[0]), float(d[1]), float(e), float(w), n_ext * dt_s,
            float(dt_s), limits.a_min_mps2, limits.a_max_mps2, limits.omega_max_radps, limits.a_lat_max_mps2,
            limits.min_speed_mps, settings.max_duration_s)
        for k, x in zip(out, (ok, v, (ux, uy), dev_c, dev_l)):
            out[k].append(x)
    return {k: np.asarray(v) for k, v in out.items()}


def reachable(ttc: np.ndarray, host_path: np.ndarray, modes: np.ndarray, r_long: np.ndarray, r_lat: np.ndarray,
              n_ext: int, dt_s: float, valid: np.ndarray, lanes=None, limits: ControlLimits = DEFAULT_LIMITS,
              settings: LaneFollowing = DEFAULT_LANE_FOLLOWING) -> np.ndarray:
    """(S, B, N, M) bool: the pair-modes without a breach within the horizon that can breach in the extension
    (module docstring).

    Args:
        ttc: (S, B, N, M) HF-TTC within the horizon [s] (inf: none). modes: (S, B, N, M, T, 2) ambient modes
            within the horizon [m] (T >= 3). host_path: (S, B, >= T + n_ext, 3) host plans [x, y, heading].
        r_long, r_lat: (S, N) breach thresholds [m]. n_ext: extension steps of ``dt_s`` [s]. valid: (S, N).
        lanes: None (every mode extended by its controls), or ((S, N) bool slot has a lane, (S, N, 2) its first
            segment's unit direction in the scene frame, (S, N) its e_C, (S, N) its lane width [m])
            (:meth:`~sumo_ai2.dynamics.lane_extend.FramedLanes.bend`).
    """
    if host_path.shape[-2] < modes.shape[-2] + n_ext:
        raise ValueError(f"host_path: {host_path.shape[-2]} samples, need {modes.shape[-2] + n_ext}")
    s, n = valid.shape
    if lanes is None:
        lanes = (np.zeros((s, n), bool), np.zeros((s, n, 2)), np.zeros((s, n)), np.zeros((s, n)))
    ok, direction, err, width = lanes
    out = np.empty(ttc.shape, bool)
    _reachable(np.ascontiguousarray(modes), np.ascontiguousarray(ttc, dtype=float), np.ascontiguousarray(valid),
               np.asarray(host_path, dtype=float), int(n_ext),
               np.ascontiguousarray(np.hypot(r_long, r_lat), dtype=float), np.ascontiguousarray(ok, dtype=bool),
               np.ascontiguousarray(direction, dtype=float), np.ascontiguousarray(err, dtype=float),
               np.ascontiguousarray(width, dtype=float), float(dt_s), limits.a_min_mps2,
               limits.a_max_mps2, limits.omega_max_radps, limits.a_lat_max_mps2, limits.min_speed_mps,
               settings.max_duration_s, out)
    return out
