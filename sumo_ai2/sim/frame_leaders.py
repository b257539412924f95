"""Each vehicle's leader along its lanes, found in a recorded frame (no running SUMO): the offline twin of
:class:`~sumo_ai2.sim.leaders.LeaderReader`.

Rule (SUMO's leader search as recorded data allow it): the leader of a vehicle on lane L at front position p
is the vehicle on L with the smallest front position > p; when L holds none, the lanes of the vehicle's path
ahead (:meth:`~sumo_ai2.sim.grade.GradeMap.path_lanes` along its route ahead, junction-internal lanes
included) are searched in order, the first vehicle (smallest front position) of the first lane that holds one
being the leader, up to ``search_m`` ahead. The gap is bumper to bumper: the leader's front position minus
its length minus p, plus the lengths of the lanes between. Two vehicles at the same front position on one
lane (a recording's rounding) are ordered by their place in the frame. Differences from SUMO: a leader that
straddles a lane boundary counts on the lane of its front only; vehicles on a foe's path are not leaders
(as in SUMO's ``getLeader``).
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Callable, Sequence

import numpy as np


class FrameLeaders:
    """Callable: ``frame`` -> (leader index (N,) int64, -1 = none; bumper-to-bumper gap [m] (N,), inf = none).

    Args:
        grade_map: the network (:class:`~sumo_ai2.sim.grade.GradeMap`): lane lengths and paths.
        routes: ``(ids, current edges) -> [edges ahead of each vehicle]`` (e.g. a recording's own future edges).
        search_m: how far ahead along the lanes a leader is searched [m].
    """

    def __init__(self, grade_map, routes: Callable[[Sequence[str], Sequence[str]], list[tuple[str, ...]]],
                 search_m: float = 100.0) -> None:
        self.grade_map, self.routes, self.search_m = grade_map, routes, float(search_m)

    def __call__(self, frame) -> tuple[np.ndarray, np.ndarray]:
        n = len(frame.ids)
        leader = np.full(n, -1, dtype=np.int64)
        gap = np.full(n, np.inf)
        pos, length = np.asarray(frame.lane_pos_m, float), np.asarray(frame.length_m, float)
        on_lane: dict[str, list[int]] = defaultdict(list)
        for k, lane in enumerate(frame.lane_id):
            if lane and self.grade_map.has_lane(lane):
                on_lane[lane].append(k)
        first: dict[str, int] = {}
        last: list[int] = []
        for lane, rows in on_lane.items():
            rows = np.asarray(rows)[np.argsort(pos[rows], kind="stable")]
            leader[rows[:-1]] = rows[1:]
            gap[rows[:-1]] = pos[rows[1:]] - length[rows[1:]] - pos[rows[:-1]]
            first[lane] = int(rows[0])
            last.append(int(rows[-1]))
        if not last:
            return leader, gap
        ahead = self.routes([frame.ids[k] for k in last], [frame.edge_id[k] for k in last])
        for k, edges in zip(last, ahead):
            lane = frame.lane_id[k]
            dist = self.grade_map.lane_profile(lane)[2] - pos[k]
            for nxt in self.grade_map.path_lanes(lane, edges)[1:]:
                if dist > self.search_m:
                    break
                j = first.get(nxt)
                if j is not None and j != k:
                    leader[k], gap[k] = j, dist + pos[j] - length[j]
                    break
                dist += self.grade_map.lane_profile(nxt)[2]
        return leader, gap


class HeadingLeaders:
    """No network (a ``.trj``, NGSIM or HighD recording): the leader of a vehicle is the nearest vehicle with the
    same lane label ahead along the road's direction (``direction(edge)``, e.g. learnt from the traffic; the
    follower's heading where it gives None), its centre within ``half_width_m`` of the follower's axis and at
    most ``search_m`` ahead; the gap is that distance minus the two half lengths. Lanes are straight over the
    gap (true of motorway recordings); across a lane label's end (a link boundary) no leader is found.

    Callable: ``frame`` -> (leader index (N,) int64, -1 = none; bumper-to-bumper gap [m] (N,), inf = none).
    """

    def __init__(self, search_m: float = 100.0, half_width_m: float = 1.8, direction=None) -> None:
        self.search_m, self.half_width_m = float(search_m), float(half_width_m)
        self.direction = direction or (lambda edge: None)

    def __call__(self, frame) -> tuple[np.ndarray, np.ndarray]:
        n = len(frame.ids)
        leader = np.full(n, -1, dtype=np.int64)
        gap = np.full(n, np.inf)
        groups: dict[str, list[int]] = defaultdict(list)
        for k, lane in enumerate(frame.lane_id):
            if lane:
                groups[lane].append(k)
        xy, length = np.asarray(frame.xyz_m)[:, :2], np.asarray(frame.length_m, float)
        u = np.column_stack([np.cos(frame.heading_rad), np.sin(frame.heading_rad)])
        axes = {e: self.direction(e) for e in set(frame.edge_id)}
        for k, e in enumerate(frame.edge_id):
            if axes[e] is not None:
                u[k] = axes[e]
        for rows in groups.values():
            if len(rows) < 2:
                continue
            r = np.asarray(rows)
            rel = xy[r][None, :, :] - xy[r][:, None, :]  # (k, k, 2): from follower i to vehicle j
            lon = np.einsum("ijc,ic->ij", rel, u[r])
            lat = rel[..., 0] * u[r][:, None, 1] - rel[..., 1] * u[r][:, None, 0]
            ok = (lon > 0) & (np.abs(lat) <= self.half_width_m) & (lon <= self.search_m)
            lon = np.where(ok, lon, np.inf)
            best = lon.argmin(axis=1)
            has = np.isfinite(lon[np.arange(len(r)), best])
            leader[r[has]] = r[best[has]]
            gap[r[has]] = lon[np.arange(len(r)), best][has] - 0.5 * (length[r[has]] + length[r[best[has]]])
        return leader, gap
