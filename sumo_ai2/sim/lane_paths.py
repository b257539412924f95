"""Lane centrelines ahead of SUMO vehicles along their routes: the road-aware host plans' reference.

A vehicle's path is its lane followed by the lanes (internal junction lanes included) into each later route
edge, as :meth:`~sumo_ai2.sim.grade.GradeMap.path_lanes` walks it for the grade. Its centreline is the lanes'
2-D shapes joined (repeated joints dropped), cached per (lane, route ahead). For each vehicle:

- station s*: the arc length of the point of the first lane's part of the centreline nearest the vehicle's
  centre (a centre behind the lane start takes s* = 0);
- offset d_0: signed distance of the centre from that point, positive left of the direction of travel
  (SUMO's ``getLateralLanePosition`` convention);
- samples at s* + k ds, k = 0 .. P - 1; past the path's end the last segment is extended straight.

The lane width is the network's; a lane exists on the left / right when the edge has a lane of index
+1 / -1 (a lane change can end there). A vehicle whose lane is not a lane of the network ('' while parked)
gets ``valid = False``.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numba import njit, prange

from sumo_ai2.dynamics.lane_follow import LaneReference
from sumo_ai2.sim.grade import GradeMap


class LanePaths:
    """Centrelines of a network's lane paths (one per run; shares the :class:`GradeMap`'s network).

    Every centreline met is kept once in one packed store (points, arc lengths, and per path its span, the
    points of its first lane and its lane's width and neighbours), so that a step's K vehicles are projected
    and sampled by one compiled pass (:func:`_reference_into`) whatever the number of distinct paths."""

    def __init__(self, grade_map: GradeMap) -> None:
        self._map = grade_map
        self._lanes: dict[str, tuple[float, bool, bool]] = {}
        self._index: dict[tuple[str, tuple[str, ...]], int] = {}  # path key -> its row in the packed store
        self._points = np.zeros((64, 3))  # (Q, 3): x, y [m], arc length [m] of every stored path, path after path
        self._used = 0  # points stored
        self._paths = 0  # paths stored
        self._span = np.zeros((16, 3), np.int64)  # per path: first point, end point, points of the first lane
        self._info = np.zeros((16, 3))  # per path: lane width [m], has a lane on the left, on the right

    def lane_info(self, lane_id: str) -> tuple[float, bool, bool]:
        """(width [m], has a lane on the left, has one on the right) of a network lane."""
        info = self._lanes.get(lane_id)
        if info is None:
            lane = self._map.net.getLane(lane_id)
            n = len(lane.getEdge().getLanes())
            info = (float(lane.getWidth()), lane.getIndex() + 1 < n, lane.getIndex() > 0)
            self._lanes[lane_id] = info
        return info

    def centreline(self, lane_id: str, edges_ahead: Sequence[str]) -> tuple[np.ndarray, np.ndarray, int]:
        """(xy (Q, 2) [m], arc length (Q,) [m], number of points of the first lane) of a path's centreline
        (built anew: :meth:`reference` keeps each path once, in its packed store)."""
        parts, first = [], 0
        for i, lane in enumerate(self._map.path_lanes(lane_id, edges_ahead)):
            xy = np.asarray([p[:2] for p in self._map.net.getLane(lane).getShape()], dtype=np.float64)
            parts.append(xy)
            if i == 0:
                first = len(xy)
        xy = np.concatenate(parts)
        keep = np.concatenate([[True], np.linalg.norm(np.diff(xy, axis=0), axis=1) > 1e-6])
        first = int(keep[:first].sum())
        xy = xy[keep]
        if len(xy) < 2:  # a degenerate shape: a short stub along +x
            xy = np.vstack([xy[:1], xy[:1] + [1.0, 0.0]])
        arc = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(xy, axis=0), axis=1))])
        return xy, arc, max(first, 2)

    def _path_row(self, key: tuple[str, tuple[str, ...]]) -> int:
        """The packed store's row of a path (stored on first use); -1 for a lane the network does not have."""
        row = self._index.get(key)
        if row is not None:
            return row
        if not self._map.has_lane(key[0]):
            self._index[key] = -1
            return -1
        xy, arc, first = self.centreline(*key)
        q, row = len(xy), self._paths
        while self._used + q > len(self._points):
            self._points = np.concatenate([self._points, np.zeros_like(self._points)])
        if row >= len(self._span):
            self._span = np.concatenate([self._span, np.zeros_like(self._span)])
            self._info = np.concatenate([self._info, np.zeros_like(self._info)])
        self._points[self._used:self._used + q, :2], self._points[self._used:self._used + q, 2] = xy, arc
        self._span[row] = (self._used, self._used + q, first)
        self._info[row] = self.lane_info(key[0])
        self._used += q
        self._paths += 1
        self._index[key] = row
        return row

    def reference(self, lane_ids: Sequence[str], centre_xy: np.ndarray, edges_ahead: Sequence[Sequence[str]],
                  length_m: float = 400.0, ds_m: float = 1.0) -> LaneReference:
        """The :class:`LaneReference` (world frame) of K vehicles.

        Args:
            lane_ids: (K,) each vehicle's lane. centre_xy: (K, 2) geometric centres [m].
            edges_ahead: K sequences of the route edges after the current one.
            length_m: centreline length sampled ahead of each station [m]. ds_m: sample spacing [m].
        """
        k = len(lane_ids)
        p = int(np.floor(length_m / ds_m + 1e-9)) + 1
        path = np.fromiter((self._path_row((lane, tuple(ahead))) for lane, ahead in zip(lane_ids, edges_ahead)),
                           np.int64, k)
        centre, offset = np.empty((k, p, 2)), np.zeros(k)
        points = np.ascontiguousarray(centre_xy, dtype=np.float64).reshape(k, 2)
        _reference_into(self._points, self._span, path, points, float(ds_m), centre, offset)
        valid = path >= 0
        info = self._info[np.maximum(path, 0)]
        width = np.where(valid, info[:, 0], 3.2)
        return LaneReference(ds_m, centre, offset, width, valid & (info[:, 1] > 0), valid & (info[:, 2] > 0),
                             valid)


@njit(cache=True, nogil=True, parallel=True)
def _reference_into(points, span, path, centre_xy, ds_m, centre, offset):
    """Per vehicle i (K): the station s* and signed left offset of centre_xy[i] (K, 2) [m] on the first lane of
    its path ``path[i]`` into offset[i], and the path's points at s* + k ds_m, k = 0 .. P - 1, into centre[i]
    (K, P, 2) (past either end the end segment is extended). ``span[g]`` (first point, end point, points of the
    first lane) locates path g in ``points`` (Q, 3): x, y [m] and the arc length from the path's start [m]. A
    vehicle without a path (path[i] < 0) gets samples at k ds_m along +x and offset 0.

    Projection: the nearest foot over the first lane's segments (the first such segment on a tie), a segment's
    parameter clipped to [0, 1]; the offset's sign is that of the segment's cross product with the point."""
    n_p = centre.shape[1]
    for i in prange(path.shape[0]):
        g = path[i]
        if g < 0:
            for k in range(n_p):
                centre[i, k, 0] = k * ds_m
                centre[i, k, 1] = 0.0
            offset[i] = 0.0
            continue
        lo, hi, first = span[g, 0], span[g, 1], span[g, 2]
        px, py = centre_xy[i, 0], centre_xy[i, 1]
        best, jb, ub, cb = np.inf, lo, 0.0, 0.0
        for j in range(lo, lo + first - 1):
            sx, sy = points[j + 1, 0] - points[j, 0], points[j + 1, 1] - points[j, 1]
            len2 = max(sx * sx + sy * sy, 1e-12)
            rx, ry = px - points[j, 0], py - points[j, 1]
            u = min(max((rx * sx + ry * sy) / len2, 0.0), 1.0)
            dx, dy = px - (points[j, 0] + u * sx), py - (points[j, 1] + u * sy)
            dist = np.sqrt(dx * dx + dy * dy)
            if dist < best:
                best, jb, ub, cb = dist, j, u, sx * ry - sy * rx
        sx, sy = points[jb + 1, 0] - points[jb, 0], points[jb + 1, 1] - points[jb, 1]
        station = points[jb, 2] + ub * np.sqrt(max(sx * sx + sy * sy, 1e-12))
        offset[i] = np.sign(cb) * best
        j = lo
        for k in range(n_p):
            s = station + k * ds_m
            while j < hi - 2 and points[j + 1, 2] <= s:
                j += 1
            seg = max(points[j + 1, 2] - points[j, 2], 1e-12)
            f = (s - points[j, 2]) / seg
            centre[i, k, 0] = points[j, 0] + f * (points[j + 1, 0] - points[j, 0])
            centre[i, k, 1] = points[j, 1] + f * (points[j + 1, 1] - points[j, 1])
