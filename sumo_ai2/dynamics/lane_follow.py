"""Road-aware host plans: a behaviour's longitudinal motion, driven along the road.

The paper's behaviours (Section 4.4) hold commanded controls [a, omega]. Holding the yaw rate for 5 s (plus the
extension) turns a lane-keeping wobble or a lane-change yaw into a circle that leaves the road. Here a behaviour
hypothesis supplies only the *longitudinal* motion: the distance its plan travels, s_k at t_k = k dt (its speed
profile, with the grade ahead). The lateral motion follows the road (documented choice, docs/method.md *Host behaviour hypotheses*):

    R_k = C(s* + s_k) + d(t_k) n(s* + s_k)                                   (reference point at step k)

with C(s) the centreline of the host's lane along its route (sampled every ``ds_m`` from the host's station s*,
the point of C nearest the host), n(s) its unit left normal and d(t) the lateral offset from that centreline,
a cubic Hermite from the current offset d_0 and rate d'_0 to a target d_T reached at t = T with zero rate:

    tau = min(t / T, 1)
    d(t) = (2 tau^3 - 3 tau^2 + 1) d_0 + (tau^3 - 2 tau^2 + tau) T d'_0 + (3 tau^2 - 2 tau^3) d_T   (t <= T)
    d(t) = d_T                                                                                    (t > T)

The reference is then driven by :func:`~sumo_ai2.dynamics.behaviours.track_path` (controls re-derived every
step, RK4 bicycle model, clipped to the physical bounds), so the plan stays dynamically feasible.

Target and duration (:func:`lane_change_target`): d'_0 = v sin(psi - theta_C) (heading against the
centreline's). A lane change is *under way* when |d'_0| >= ``rate_threshold_mps`` and the host moves away
from its lane's centre (d_0 d'_0 >= 0) towards a side that has a lane: it completes into that lane,
d_T = sign(d'_0) w (the adjacent centre, w the lane width). Otherwise the host keeps (or returns to) its lane,
d_T = 0. SUMO switches a vehicle's lane at the middle of a continuous lane change, so a host past the middle is
already on the target lane and moving towards its centre: d_T = 0 completes the change there too. The duration
is T = clip(1.5 |d_T - d_0| / r, ``min_duration_s``, ``max_duration_s``), r = d'_0's component towards d_T
(T = ``max_duration_s`` when d'_0 points away from it): 1.5 keeps the cubic monotone (r T <= 3 |d_T - d_0|).
"""

from __future__ import annotations

from dataclasses import dataclass

import math

import numpy as np
from numba import njit, prange

from sumo_ai2.arrays import check_array, wrap_angle


@dataclass(frozen=True)
class LaneFollowing:
    """Settings of the road-aware plans.

    Attributes:
        accel_relax_s: time constant with which the road-aware ``last_step`` / ``average`` acceleration relaxes
            to the speed-holding command (:func:`~sumo_ai2.dynamics.behaviours.plan_host`) [s]; None holds it.
        rate_threshold_mps: lateral speed from which a move away from the lane centre is a lane change [m/s].
            0.6 m/s, chosen by measurement: on the NGSIM I-80 car-following subset, which holds no
            lane change, the rule fired on 2.18 % of samples at 0.4 m/s and 0.54 % at 0.6 (0.18 % at 0.8),
            while on a SUMO recording (incident, seed 7) the share of samples 4 s before a sideways move of
            2 m or more that it caught went from 0.397 to 0.385 (0.362), precision 0.93 throughout: SUMO's
            changes run at over 1 m/s, real ones (about 4-5 s for 3.7 m) at 0.7-1.2 m/s.
        min_duration_s: shortest time to reach the target offset [s].
        max_duration_s: longest time to reach it [s] (3 s: the shipped scenarios' ``lanechange.duration``).
    """

    accel_relax_s: float | None = 2.0
    rate_threshold_mps: float = 0.6
    min_duration_s: float = 0.5
    max_duration_s: float = 3.0


DEFAULT_LANE_FOLLOWING = LaneFollowing()


@dataclass(frozen=True)
class LaneReference:
    """The road ahead of K hosts (any frame; the plans must be in the same one).

    Attributes:
        ds_m: spacing of the centreline samples [m].
        centre_xy: (K, P, 2) centreline points at arc lengths 0, ds, .., (P - 1) ds from each host's station
            (the centreline point nearest the host) [m]; past the last one the last segment is extended.
        offset_m: (K,) the host's lateral offset from the centreline, positive left [m].
        lane_width_m: (K,) width of the host's lane [m].
        has_left, has_right: (K,) bool, a lane exists on that side (a lane change can end there).
        valid: (K,) bool, False where no lane is known (parked, off the network): the behaviour's own plan is
            kept.
    """

    ds_m: float
    centre_xy: np.ndarray
    offset_m: np.ndarray
    lane_width_m: np.ndarray
    has_left: np.ndarray
    has_right: np.ndarray
    valid: np.ndarray

    def take(self, idx) -> "LaneReference":
        return LaneReference(self.ds_m, *(np.asarray(getattr(self, k))[idx] for k in (
            "centre_xy", "offset_m", "lane_width_m", "has_left", "has_right", "valid")))

    def rotated(self, origin_xy: np.ndarray, heading_rad: np.ndarray) -> "LaneReference":
        """The same reference in frames with origin (K, 2) and +x along heading (K,) (e.g. scene frames)."""
        c, s = np.cos(heading_rad)[:, None], np.sin(heading_rad)[:, None]
        d = self.centre_xy - origin_xy[:, None, :]
        xy = np.stack([c * d[..., 0] + s * d[..., 1], c * d[..., 1] - s * d[..., 0]], axis=-1)
        return LaneReference(self.ds_m, xy, self.offset_m, self.lane_width_m, self.has_left, self.has_right,
                             self.valid)


def centreline_at(centre_xy: np.ndarray, ds_m: float, s_m: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Points and unit tangents of sampled centrelines at arc lengths ``s_m``.

    Args:
        centre_xy: (..., P, 2) samples every ``ds_m`` (P >= 2). s_m: (..., T) arc lengths from the first [m];
            beyond the last sample the last segment is extended, before the first the first one.

    Returns:
        xy (..., T, 2) and tangent (..., T, 2) (the direction of the segment holding each point).
    """
    p = centre_xy.shape[-2]
    pos = np.asarray(s_m, dtype=float) / ds_m
    i0 = np.clip(np.floor(pos).astype(np.int64), 0, p - 2)
    frac = (pos - i0)[..., None]
    a = np.take_along_axis(centre_xy, i0[..., None].repeat(2, -1), axis=-2)
    b = np.take_along_axis(centre_xy, (i0 + 1)[..., None].repeat(2, -1), axis=-2)
    seg = b - a
    norm = np.linalg.norm(seg, axis=-1, keepdims=True)
    tangent = np.where(norm > 1e-9, seg / np.maximum(norm, 1e-12), np.array([1.0, 0.0]))
    return a + frac * seg, tangent


@njit(cache=True, nogil=True, parallel=True)
def along_kernel(centre, ds_m, rows, s_m, d_m, origin, cos_h, sin_h, out):
    """out[k, e] = C(s) + d n(s) on centreline rows[k], s = s_m[k, e],
    d = d_m[k, e] (the segment holding s; the end segments extended), written in the frame of origin[k]
    heading (cos_h[k], sin_h[k]) (origin 0, heading 0: the centrelines' own frame). The kernel of :func:`lane_reference_path` and of
    :func:`~sumo_ai2.dynamics.lane_extend.lane_extension`."""
    p = centre.shape[1]
    for k in prange(s_m.shape[0]):
        r = rows[k]
        ox, oy, c, s = origin[k, 0], origin[k, 1], cos_h[k], sin_h[k]
        for e in range(s_m.shape[1]):
            pos = s_m[k, e] / ds_m
            i0 = min(max(int(math.floor(pos)), 0), p - 2)
            ax, ay = centre[r, i0, 0], centre[r, i0, 1]
            sx, sy = centre[r, i0 + 1, 0] - ax, centre[r, i0 + 1, 1] - ay
            n = math.hypot(sx, sy)
            tx, ty = (sx / n, sy / n) if n > 1e-9 else (1.0, 0.0)
            f = pos - i0
            wx = ax + f * sx - d_m[k, e] * ty - ox
            wy = ay + f * sy + d_m[k, e] * tx - oy
            out[k, e, 0] = c * wx + s * wy
            out[k, e, 1] = c * wy - s * wx


def lateral_rate(speed_mps: np.ndarray, heading_rad: np.ndarray, centre_xy: np.ndarray) -> np.ndarray:
    """d'_0 = v sin(psi - theta_C) (...,) [m/s], theta_C the heading of the centreline's first segment."""
    seg = centre_xy[..., 1, :] - centre_xy[..., 0, :]
    theta = np.arctan2(seg[..., 1], seg[..., 0])
    return speed_mps * np.sin(wrap_angle(heading_rad - theta))


def lane_change_target(offset_m: np.ndarray, rate_mps: np.ndarray, lane_width_m: np.ndarray,
                       has_left: np.ndarray, has_right: np.ndarray,
                       settings: LaneFollowing = DEFAULT_LANE_FOLLOWING) -> tuple[np.ndarray, np.ndarray]:
    """Target offset d_T [m] and duration T [s] of the lateral plan (module docstring), all (...,)."""
    d0, r = np.asarray(offset_m, float), np.asarray(rate_mps, float)
    side_ok = np.where(r > 0, has_left, has_right)
    changing = (np.abs(r) >= settings.rate_threshold_mps) & (d0 * r >= 0.0) & side_ok
    target = np.where(changing, np.sign(r) * lane_width_m, 0.0)
    gap = target - d0
    toward = r * np.sign(gap)
    duration = np.where(toward > 1e-6, 1.5 * np.abs(gap) / np.maximum(toward, 1e-6), settings.max_duration_s)
    return target, np.clip(duration, settings.min_duration_s, settings.max_duration_s)


@njit(cache=True, nogil=True)
def _hermite(d0, r, d_t, big_t, t_s, out):
    """Kernel of :func:`lateral_offsets` on flat inputs (K,) and times (T,) -> out (K, T)."""
    for k in range(d0.shape[0]):
        for j in range(t_s.shape[0]):
            tau = min(max(t_s[j] / big_t[k], 0.0), 1.0)
            tau2 = tau * tau
            tau3 = tau2 * tau
            h01 = 3.0 * tau2 - 2.0 * tau3  # h00 = 1 - h01
            h10 = tau3 - 2.0 * tau2 + tau if tau < 1.0 else 0.0
            out[k, j] = d0[k] + h01 * (d_t[k] - d0[k]) + h10 * big_t[k] * r[k]


def lateral_offsets(offset_m, rate_mps, target_m, duration_s, t_s: np.ndarray) -> np.ndarray:
    """d(t) (..., T) of the Hermite cubic (module docstring) at times ``t_s`` (T,) [s]; inputs (...,)."""
    d0, r, d_t, big_t = np.broadcast_arrays(*(np.asarray(v, float) for v in (offset_m, rate_mps, target_m,
                                                                            duration_s)))
    t = np.ascontiguousarray(t_s, dtype=float).reshape(-1)
    out = np.empty((d0.size, t.size))
    _hermite(*(np.ascontiguousarray(v).reshape(-1) for v in (d0, r, d_t, big_t)), t, out)
    return out.reshape(d0.shape + (t.size,))


def lane_reference_path(plans: np.ndarray, ref: LaneReference, dt_s: float,
                        settings: LaneFollowing = DEFAULT_LANE_FOLLOWING) -> np.ndarray:
    """Reference points R_k (K, B, T, 2) for plans (K, B, T + 1, 4): their distance travelled, along the road.

    s_k is the length of each plan's path up to step k (its speed profile, whatever its yaw).
    """
    plans = check_array("plans", plans, trailing=(None, 4))
    x0 = plans[:, 0, 0]  # (K, 4): every behaviour starts from the same state
    step = np.linalg.norm(np.diff(plans[..., :2], axis=-2), axis=-1)  # (K, B, T)
    s = np.cumsum(step, axis=-1)
    rate = lateral_rate(x0[:, 3], x0[:, 2], ref.centre_xy)
    target, duration = lane_change_target(ref.offset_m, rate, ref.lane_width_m, ref.has_left, ref.has_right,
                                          settings)
    t = np.arange(1, plans.shape[-2]) * dt_s
    d = lateral_offsets(ref.offset_m, rate, target, duration, t)  # (K, T)
    k, b = s.shape[:2]
    out = np.empty((k * b, s.shape[-1], 2))
    along_kernel(np.ascontiguousarray(ref.centre_xy, dtype=np.float64), float(ref.ds_m), np.repeat(np.arange(k), b),
                 np.ascontiguousarray(s.reshape(k * b, -1)), np.repeat(d, b, axis=0), np.zeros((k * b, 2)),
                 np.ones(k * b), np.zeros(k * b), out)
    return out.reshape(k, b, -1, 2)  # C(s) + d n(s), as centreline_at gives C and its tangent
