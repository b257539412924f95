"""Beyond-horizon extension of ambient modes along their lanes (the road-aware counterpart of
:func:`~sumo_ai2.dynamics.extend.extension`).

Holding a mode's last yaw rate for the extension turns the lateral sway at the end of a predicted mode into a
straight or circular drift across the lanes, the same artefact the road-aware host plans remove
(:mod:`~sumo_ai2.dynamics.lane_follow`). Here a mode past the horizon keeps only its *longitudinal* control and
follows the lanes of its vehicle's road. Documented choices:

- End state from the mode's last three positions as in :func:`~sumo_ai2.dynamics.extend.end_state`: speed v,
  acceleration a (clipped to the physical bounds), heading psi.
- The end point P_T is projected onto the vehicle's lane centreline (its lane at t0 along its route ahead):
  station s_e and offset d_e (positive left); the lateral rate is r = v sin(psi - theta_C(s_e)).
- Distance along the centreline: s(t) = v t + a t^2 / 2 under constant acceleration, held once the speed
  reaches zero (a vehicle does not reverse); the speed along the lane is taken as v (the heading error at the
  horizon end is small wherever the mode is on a lane).
- Lateral: the nearest lane centre c = w round(d_e / w) (w the lane width at t0: a mode that ended in the
  next lane stays there), then the lane-change rule of the host plans relative to c
  (:func:`~sumo_ai2.dynamics.lane_follow.lane_change_target`: a move away from c at
  ``rate_threshold_mps`` or more completes into the lane beyond, if one exists: known only for the own lane,
  c = 0; elsewhere assumed), and the Hermite cubic d(t) from d_e with rate r to the target
  (:func:`~sumo_ai2.dynamics.lane_follow.lateral_offsets`).
- Position: C(s_e + s(t)) + d(t) n(s_e + s(t)).
- A mode is extended this way only where its lane is known (``ref.valid``) and its end point lies within
  ``MAX_OFFSET_LANES`` lane widths of the lane's centre (a mode that left the road, or a vehicle turning off
  its route, keeps the controls extension): ``used`` says which.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit, prange

from sumo_ai2.arrays import wrap_angle
from sumo_ai2.dynamics.controls import DEFAULT_LIMITS, ControlLimits
from sumo_ai2.dynamics.extend import end_state
from sumo_ai2.dynamics.reach import lane_bend
from sumo_ai2.dynamics.lane_follow import (DEFAULT_LANE_FOLLOWING, LaneFollowing, LaneReference, along_kernel,
                                           lane_change_target, lateral_offsets)

MAX_OFFSET_LANES = 2.5


@njit(cache=True, nogil=True, parallel=True)
def _project(centre, ds_m, rows, points, out):
    """Kernel of :func:`project`: out[k] = (s, d, theta) of points[k] on centreline rows[k]."""
    p = centre.shape[1]
    for k in prange(points.shape[0]):
        r, px, py = rows[k], points[k, 0], points[k, 1]
        guess = int(round(math.hypot(px - centre[r, 0, 0], py - centre[r, 0, 1]) / ds_m))
        lo, hi = max(guess - 4, 0), min(guess + 20, p - 1)
        best, i = np.inf, lo
        for j in range(lo, hi + 1):
            d2 = (centre[r, j, 0] - px) ** 2 + (centre[r, j, 1] - py) ** 2
            if d2 < best:
                best, i = d2, j
        if (i == lo and lo > 0) or (i == hi and hi < p - 1):  # at the window's edge (a bend): every sample
            for j in range(p):
                d2 = (centre[r, j, 0] - px) ** 2 + (centre[r, j, 1] - py) ** 2
                if d2 < best:
                    best, i = d2, j
        best = np.inf
        for j in (max(i - 1, 0), min(i, p - 2)):  # the segments before and after sample i
            ax, ay = centre[r, j, 0], centre[r, j, 1]
            sx, sy = centre[r, j + 1, 0] - ax, centre[r, j + 1, 1] - ay
            length = max(math.hypot(sx, sy), 1e-12)
            tx, ty = sx / length, sy / length
            rx, ry = px - ax, py - ay
            along = rx * tx + ry * ty
            if j > 0:
                along = max(along, 0.0)
            if j < p - 2:
                along = min(along, length)
            dist = math.hypot(rx - along * tx, ry - along * ty)
            if dist < best:
                best = dist
                cross = tx * ry - ty * rx
                out[k, 0] = j * ds_m + along * ds_m / length
                out[k, 1] = dist if cross > 0 else (-dist if cross < 0 else 0.0)
                out[k, 2] = math.atan2(ty, tx)


def project(centre_xy: np.ndarray, ds_m: float, point_xy: np.ndarray,
            rows: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Station s [m], signed offset d [m] (positive left) and tangent heading theta [rad] of points on sampled
    centrelines.

    Args:
        centre_xy: (R, P, 2) centreline samples every ``ds_m`` (P >= 2). point_xy: (K, 2) points.
        rows: (K,) the centreline of each point (default: point k on centreline k, K = R).

    Returns:
        s, d, theta, each (K,): the nearest point of the polyline. The nearest sample is looked for from 4
        samples before to 20 after the point's distance from the centreline's start (the chord, at most the arc
        length); where it is at that window's edge (a bend), among all samples. The segments either side of it
        are projected on; before the first sample or past the last the end segments are extended.
    """
    k = len(point_xy)
    rows = np.arange(k) if rows is None else np.asarray(rows, dtype=np.int64)
    out = np.zeros((k, 3))
    _project(np.ascontiguousarray(centre_xy, dtype=np.float64), float(ds_m), rows,
             np.ascontiguousarray(point_xy, dtype=np.float64), out)
    return out[:, 0], out[:, 1], out[:, 2]


def lane_extension(last_xy: np.ndarray, ref: LaneReference, dt_s: float, n_extra: int,
                   limits: ControlLimits = DEFAULT_LIMITS, settings: LaneFollowing = DEFAULT_LANE_FOLLOWING,
                   rows: np.ndarray | None = None, frame=None) -> tuple[np.ndarray, np.ndarray]:
    """The ``n_extra`` positions past the horizon end of K modes, along their lanes (module docstring).

    Args:
        last_xy: (K, 3, 2) each mode's last three positions at spacing ``dt_s`` [m].
        ref: the lanes of the modes' vehicles, in the modes' frame (centrelines from each vehicle's station at
            t0). rows: (K,) the row of ``ref`` of each mode (default: row k for mode k).
        dt_s: spacing [s]. n_extra: steps to add (>= 1).
        frame: None, or (origin (K, 2) [m], heading (K,) [rad]) of a frame to give each mode's positions in
            (e.g. its scene's, :class:`FramedLanes`).

    Returns:
        xy (K, n_extra, 2) [m] (in ``frame`` if given) and used (K,) bool: False where the lane does not apply
        (module docstring); those rows hold the lane positions anyway and are to be replaced by the controls
        extension.
    """
    k = len(last_xy)
    rows = np.arange(k) if rows is None else np.asarray(rows)
    x0, accel, _ = end_state(last_xy, dt_s, limits)
    v = x0[:, 3]
    a = np.clip(accel, limits.a_min_mps2, limits.a_max_mps2)
    t = np.arange(1, n_extra + 1) * dt_s  # (E,)
    t_stop = np.where(a < 0, v / np.maximum(-a, 1e-9), np.inf)
    tt = np.minimum(t[None, :], t_stop[:, None])  # (K, E)
    s = v[:, None] * tt + 0.5 * a[:, None] * tt**2
    s_e, d_e, theta = project(ref.centre_xy, ref.ds_m, x0[:, :2], rows)
    rate = v * np.sin(wrap_angle(x0[:, 2] - theta))
    w = np.asarray(ref.lane_width_m)[rows]
    c = w * np.round(d_e / w)
    own = c == 0
    target, duration = lane_change_target(d_e - c, rate, w, np.where(own, np.asarray(ref.has_left)[rows], True),
                                          np.where(own, np.asarray(ref.has_right)[rows], True), settings)
    d = c[:, None] + lateral_offsets(d_e - c, rate, target, duration, t)  # (K, E)
    xy = np.empty(d.shape + (2,))
    origin, heading = (np.zeros((k, 2)), np.zeros(k)) if frame is None else frame
    along_kernel(np.ascontiguousarray(ref.centre_xy, dtype=np.float64), float(ref.ds_m), rows.astype(np.int64),
           s_e[:, None] + s, d, np.ascontiguousarray(origin, dtype=np.float64), np.cos(heading), np.sin(heading), xy)
    used = np.asarray(ref.valid, bool)[rows] & (np.abs(d_e) <= MAX_OFFSET_LANES * w)
    return xy, used


@dataclass(frozen=True)
class FramedLanes:
    """Vehicles' lanes in the world frame, seen from scene frames: what the analysis step needs to extend
    ambient modes (in their scenes' frames) along their lanes without copying a centreline per scene slot.

    Attributes:
        ref: V rows, one per vehicle, world frame. rows: (S, N) the row of each scene slot's vehicle (< 0: none).
        origin_xy: (S, 2) scene origins [m]; heading_rad: (S,) scene +x directions [rad] (world frame).
    """

    ref: LaneReference
    rows: np.ndarray
    origin_xy: np.ndarray
    heading_rad: np.ndarray

    def bend(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Per scene slot (S, N): whether its vehicle has a known lane, the unit direction (S, N, 2) of that
        lane's first segment in the scene frame, its e_C and its width [m] (the lane bound of
        :func:`~sumo_ai2.dynamics.reach.reachable`)."""
        direction, err = lane_bend(self.ref.centre_xy, self.ref.ds_m)
        rows = np.maximum(self.rows, 0)
        ok = (self.rows >= 0) & np.asarray(self.ref.valid, bool)[rows] & np.isfinite(err[rows])
        c, s = np.cos(self.heading_rad)[:, None], np.sin(self.heading_rad)[:, None]
        d = direction[rows]  # (S, N, 2) world frame
        scene = np.stack([c * d[..., 0] + s * d[..., 1], c * d[..., 1] - s * d[..., 0]], axis=-1)
        return ok, scene, np.where(ok, err[rows], 0.0), np.asarray(self.ref.lane_width_m, float)[rows]

    def extend(self, last_xy: np.ndarray, scene: np.ndarray, slot: np.ndarray, dt_s: float,
               n_extra: int) -> tuple[np.ndarray, np.ndarray]:
        """:func:`lane_extension` of modes (K, 3, 2) given in the frames of scenes ``scene`` (K,), of the
        vehicles in slots ``slot`` (K,): xy (K, n_extra, 2) in the same frames, and used (K,)."""
        c, s = np.cos(self.heading_rad[scene])[:, None], np.sin(self.heading_rad[scene])[:, None]
        o = self.origin_xy[scene][:, None]
        world = o + np.stack([c * last_xy[..., 0] - s * last_xy[..., 1], s * last_xy[..., 0] + c * last_xy[..., 1]], -1)
        rows = self.rows[scene, slot]
        ok = (rows >= 0) & np.asarray(self.ref.valid, bool)[np.maximum(rows, 0)]  # modes with a known lane
        if ok.all():  # a live run's usual case: no subset, no copies
            return lane_extension(world, self.ref, dt_s, n_extra, rows=rows,
                                  frame=(self.origin_xy[scene], self.heading_rad[scene]))
        xy, used = np.zeros((len(rows), n_extra, 2)), np.zeros(len(rows), bool)
        if ok.any():  # the others keep the controls extension: nothing to project (recordings without a network)
            xy[ok], used[ok] = lane_extension(world[ok], self.ref, dt_s, n_extra, rows=rows[ok],
                                              frame=(self.origin_xy[scene[ok]], self.heading_rad[scene[ok]]))
        return xy, used
