"""Beyond-horizon extension of ambient modes along their lanes (issue 18, the road-aware counterpart of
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

from dataclasses import dataclass

import numpy as np

from sumo_ai2.arrays import wrap_angle
from sumo_ai2.dynamics.controls import DEFAULT_LIMITS, ControlLimits
from sumo_ai2.dynamics.extend import end_state
from sumo_ai2.dynamics.lane_follow import (DEFAULT_LANE_FOLLOWING, LaneFollowing, LaneReference, centreline_at,
                                           lane_change_target, lateral_offsets)

MAX_OFFSET_LANES = 2.5


COARSE_SAMPLES = 8


def _gather(centre_xy: np.ndarray, rows: np.ndarray, idx: np.ndarray) -> np.ndarray:
    """centre_xy[rows[k], idx[k, ...]] (K, ..., 2) without copying whole centrelines."""
    flat = centre_xy.reshape(-1, 2)
    return np.take(flat, rows.reshape((-1,) + (1,) * (idx.ndim - 1)) * centre_xy.shape[1] + idx, axis=0)


def _nearest(centre_xy, rows, point_xy, window, edges: bool = True) -> np.ndarray:
    """The sample nearest each point among ``window`` (K, J) sample indices (clipped to the centreline);
    with ``edges``, -1 where it is at an end of the window that is not an end of the centreline."""
    p = centre_xy.shape[1]
    window = np.clip(window, 0, p - 1)
    j = np.argmin(np.sum((_gather(centre_xy, rows, window) - point_xy[:, None]) ** 2, axis=-1), axis=1)
    i = window[np.arange(len(window)), j]
    if edges:
        at_edge = ((j == 0) & (window[:, 0] > 0)) | ((j == window.shape[1] - 1) & (window[:, -1] < p - 1))
        i = np.where(at_edge, -1, i)
    return i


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
        length); where it is at that window's edge (a bend), among every ``COARSE_SAMPLES``-th sample and then
        its neighbours (a lane does not come back within 8 m of itself). The segments either side of it are
        projected on; before the first sample or past the last the end segments are extended.
    """
    k, p = len(point_xy), centre_xy.shape[1]
    rows = np.arange(k) if rows is None else np.asarray(rows)
    # first guess: the chord from the centreline's start (at most the arc length), a window mostly ahead of it
    chord = np.linalg.norm(point_xy - centre_xy[rows, 0], axis=-1) / ds_m
    i = _nearest(centre_xy, rows, point_xy, np.round(chord).astype(np.int64)[:, None] + np.arange(-4, 21))
    lost = np.nonzero(i < 0)[0]  # the nearest sample at the window's edge (a bend): every 8th sample, then around
    if lost.size:
        coarse = np.broadcast_to(np.arange(0, p, COARSE_SAMPLES), (lost.size, -(-p // COARSE_SAMPLES)))
        near = np.abs(_nearest(centre_xy, rows[lost], point_xy[lost], coarse, edges=False))
        i[lost] = np.abs(_nearest(centre_xy, rows[lost], point_xy[lost],
                                  near[:, None] + np.arange(-COARSE_SAMPLES, COARSE_SAMPLES + 1), edges=False))
    best = None
    for j in (np.clip(i - 1, 0, p - 2), np.clip(i, 0, p - 2)):  # the segment before and after sample i
        a, b = centre_xy[rows, j], centre_xy[rows, j + 1]
        seg = b - a
        length = np.maximum(np.linalg.norm(seg, axis=-1), 1e-12)
        tangent = seg / length[:, None]
        rel = point_xy - a
        along = np.clip(np.sum(rel * tangent, axis=-1), np.where(j == 0, -np.inf, 0.0),
                        np.where(j == p - 2, np.inf, length))
        dist = np.linalg.norm(point_xy - (a + along[:, None] * tangent), axis=-1)
        cross = tangent[:, 0] * rel[:, 1] - tangent[:, 1] * rel[:, 0]
        cand = (j * ds_m + along * ds_m / length, np.sign(cross) * dist, np.arctan2(tangent[:, 1], tangent[:, 0]),
                dist)
        best = cand if best is None else tuple(np.where(cand[3] < best[3], c, o) for c, o in zip(cand, best))
    return best[0], best[1], best[2]


def lane_extension(last_xy: np.ndarray, ref: LaneReference, dt_s: float, n_extra: int,
                   limits: ControlLimits = DEFAULT_LIMITS, settings: LaneFollowing = DEFAULT_LANE_FOLLOWING,
                   rows: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """The ``n_extra`` positions past the horizon end of K modes, along their lanes (module docstring).

    Args:
        last_xy: (K, 3, 2) each mode's last three positions at spacing ``dt_s`` [m].
        ref: the lanes of the modes' vehicles, in the modes' frame (centrelines from each vehicle's station at
            t0). rows: (K,) the row of ``ref`` of each mode (default: row k for mode k).
        dt_s: spacing [s]. n_extra: steps to add (>= 1).

    Returns:
        xy (K, n_extra, 2) [m] and used (K,) bool: False where the lane does not apply (module docstring); those
        rows hold the lane positions anyway and are to be replaced by the controls extension.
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
    xy, tangent = centreline_at(ref.centre_xy, ref.ds_m, s_e[:, None] + s, rows)
    normal = np.stack([-tangent[..., 1], tangent[..., 0]], axis=-1)
    used = np.asarray(ref.valid, bool)[rows] & (np.abs(d_e) <= MAX_OFFSET_LANES * w)
    return xy + d[..., None] * normal, used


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

    def extend(self, last_xy: np.ndarray, scene: np.ndarray, slot: np.ndarray, dt_s: float,
               n_extra: int) -> tuple[np.ndarray, np.ndarray]:
        """:func:`lane_extension` of modes (K, 3, 2) given in the frames of scenes ``scene`` (K,), of the
        vehicles in slots ``slot`` (K,): xy (K, n_extra, 2) in the same frames, and used (K,)."""
        c, s = np.cos(self.heading_rad[scene])[:, None], np.sin(self.heading_rad[scene])[:, None]
        o = self.origin_xy[scene][:, None]
        world = o + np.stack([c * last_xy[..., 0] - s * last_xy[..., 1], s * last_xy[..., 0] + c * last_xy[..., 1]], -1)
        rows = self.rows[scene, slot]
        xy, used = lane_extension(world, self.ref, dt_s, n_extra, rows=np.maximum(rows, 0))
        d = xy - o
        local = np.stack([c * d[..., 0] + s * d[..., 1], c * d[..., 1] - s * d[..., 0]], axis=-1)
        return local, used & (rows >= 0)
