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
from numba import njit

from sumo_ai2.dynamics.lane_follow import LaneReference
from sumo_ai2.sim.grade import GradeMap


class LanePaths:
    """Centrelines of a network's lane paths (one per run; shares the :class:`GradeMap`'s network)."""

    def __init__(self, grade_map: GradeMap) -> None:
        self._map = grade_map
        self._lines: dict[tuple[str, tuple[str, ...]], tuple[np.ndarray, np.ndarray, int]] = {}
        self._lanes: dict[str, tuple[float, bool, bool]] = {}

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
        """(xy (Q, 2) [m], arc length (Q,) [m], number of points of the first lane) of a path's centreline."""
        key = (lane_id, tuple(edges_ahead))
        cached = self._lines.get(key)
        if cached is not None:
            return cached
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
        cached = (xy, arc, max(first, 2))
        self._lines[key] = cached
        return cached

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
        centre = np.zeros((k, p, 2))
        centre[..., 0] = np.arange(p) * ds_m
        offset, width = np.zeros(k), np.full(k, 3.2)
        has_left, has_right, valid = np.zeros(k, bool), np.zeros(k, bool), np.zeros(k, bool)
        centre_xy = np.asarray(centre_xy, dtype=np.float64)
        groups: dict[tuple[str, tuple[str, ...]], list[int]] = {}
        for i, (lane, ahead) in enumerate(zip(lane_ids, edges_ahead)):
            if self._map.has_lane(lane):
                groups.setdefault((lane, tuple(ahead)), []).append(i)
        for (lane, ahead), rows in groups.items():
            xy, arc, first = self.centreline(lane, ahead)
            station, off = _project(xy[:first], arc[:first], centre_xy[rows])
            _sample_into(xy, arc, station, float(ds_m), np.asarray(rows, dtype=np.int64), centre)
            offset[rows] = off
            width[rows], has_left[rows], has_right[rows] = self.lane_info(lane)
            valid[rows] = True
        return LaneReference(ds_m, centre, offset, width, has_left, has_right, valid)


def _project(xy: np.ndarray, arc: np.ndarray, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Station (R,) and signed left offset (R,) of points (R, 2) on the polyline xy (Q, 2) with arc (Q,)."""
    a, seg = xy[:-1], np.diff(xy, axis=0)  # (Q-1, 2)
    seg_len2 = np.maximum((seg**2).sum(-1), 1e-12)
    rel = points[:, None, :] - a[None]  # (R, Q-1, 2)
    u = np.clip((rel * seg).sum(-1) / seg_len2, 0.0, 1.0)
    foot = a[None] + u[..., None] * seg[None]
    dist = np.linalg.norm(points[:, None, :] - foot, axis=-1)
    j = np.argmin(dist, axis=1)
    r = np.arange(len(points))
    station = arc[j] + u[r, j] * np.sqrt(seg_len2[j])
    d = rel[r, j]
    cross = seg[j, 0] * d[:, 1] - seg[j, 1] * d[:, 0]
    return station, np.sign(cross) * dist[r, j]


@njit(cache=True, nogil=True)
def _sample_into(xy, arc, station, ds_m, rows, out):
    """out[rows[i], k] = the point at arc length station[i] + k ds_m of the polyline xy (Q, 2) with arc (Q,);
    past either end its end segment is extended. One forward walk along the polyline per row."""
    q, p = arc.shape[0], out.shape[1]
    for i in range(rows.shape[0]):
        j = 0
        for k in range(p):
            s = station[i] + k * ds_m
            while j < q - 2 and arc[j + 1] <= s:
                j += 1
            seg = max(arc[j + 1] - arc[j], 1e-12)
            f = (s - arc[j]) / seg
            out[rows[i], k, 0] = xy[j, 0] + f * (xy[j + 1, 0] - xy[j, 0])
            out[rows[i], k, 1] = xy[j, 1] + f * (xy[j + 1, 1] - xy[j, 1])
