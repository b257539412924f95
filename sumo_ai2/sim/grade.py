"""Road grade ahead of vehicles along their routes, for the dynamics' grade input alpha(s).

A lane's 3-D shape is piecewise linear, so its grade is piecewise constant: segment j between shape points
p_j and p_{j+1} has

    grade_j = atan2(z_{j+1} - z_j, |p_{j+1} - p_j|_xy),

starting at lane position s_j = (3-D length of segments before j) * lane_length / (3-D shape length)
(SUMO measures lane positions along the 3-D lane, scaled to the lane's length). A path is the vehicle's lane
followed by the connection (via internal junction lanes) into each later route edge; its breakpoints are the
lanes' breakpoints shifted by the lengths before them. Per-lane profiles and per-path profiles are cached, so
a step costs one ``searchsorted`` per distinct path. Beyond the route end the last grade is held.

Distances start at the vehicle's geometric centre (front position minus half its length); a centre still
behind the start of its lane takes the lane's first grade.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np

from sumo_ai2.errors import UserError
from sumo_ai2.sim._libsumo import libsumo


class GradeMap:
    """Grade profiles of one SUMO network (read once with sumolib, internal lanes included)."""

    def __init__(self, net_file: Path) -> None:
        import sumolib

        if not Path(net_file).is_file():
            raise UserError(f"network file {net_file}: not found")
        try:
            self._net = sumolib.net.readNet(str(net_file), withInternal=True)
        except Exception as exc:  # sumolib raises whatever its SAX parser raises
            raise UserError(f"network file {net_file}: cannot read: {' '.join(str(exc).split())}") from None
        self._lanes: dict[str, tuple[np.ndarray, np.ndarray, float]] = {}
        self._paths: dict[tuple[str, tuple[str, ...]], tuple[np.ndarray, np.ndarray]] = {}
        self._lane_paths: dict[tuple[str, tuple[str, ...]], tuple[str, ...]] = {}
        self._known: dict[str, bool] = {}

    def has_lane(self, lane_id: str) -> bool:
        """True for a lane of the network ('' for a parked vehicle, or an unknown id, is not)."""
        known = self._known.get(lane_id)
        if known is None:
            try:
                self._net.getLane(lane_id)
                known = True
            except (ValueError, KeyError, IndexError):
                known = False
            self._known[lane_id] = known
        return known

    @property
    def net(self):
        """The sumolib network (internal lanes included)."""
        return self._net

    def lane_profile(self, lane_id: str) -> tuple[np.ndarray, np.ndarray, float]:
        """(segment starts s_j [m], grades [rad], lane length [m]) of one lane (module docstring)."""
        cached = self._lanes.get(lane_id)
        if cached is not None:
            return cached
        lane = self._net.getLane(lane_id)
        shape = np.asarray(lane.getShape3D(), dtype=np.float64).reshape(-1, 3)
        d = np.diff(shape, axis=0)
        run_m = np.hypot(d[:, 0], d[:, 1])
        seg_m = np.sqrt(run_m**2 + d[:, 2] ** 2)
        length_m = float(lane.getLength())
        scale = length_m / seg_m.sum() if seg_m.sum() > 0 else 0.0
        starts = np.concatenate([[0.0], np.cumsum(seg_m)[:-1]]) * scale if len(seg_m) else np.zeros(1)
        grades = np.arctan2(d[:, 2], run_m) if len(seg_m) else np.zeros(1)
        cached = (starts, grades, length_m)
        self._lanes[lane_id] = cached
        return cached

    def _next_lane(self, lane_id: str, edge_id: str) -> str | None:
        """The lane a vehicle on ``lane_id`` enters next on its way to edge ``edge_id`` (internal or not)."""
        lane = self._net.getLane(lane_id)
        conns = [c for c in lane.getOutgoing() if c.getToLane().getEdge().getID() == edge_id]
        if not conns:  # the vehicle must change lanes first: take the connection from the nearest lane
            edge = lane.getEdge()
            candidates = [c for c in edge.getConnections(self._net.getEdge(edge_id))] if (
                self._net.hasEdge(edge_id)) else []
            if not candidates:
                return None
            conns = [min(candidates, key=lambda c: abs(c.getFromLane().getIndex() - lane.getIndex()))]
        via = conns[0].getViaLaneID()
        return via if via else conns[0].getToLane().getID()

    def path_lanes(self, lane_id: str, edges_ahead: Sequence[str]) -> tuple[str, ...]:
        """The lanes (internal ones included) from ``lane_id`` along the later route edges ``edges_ahead``."""
        key = (lane_id, tuple(edges_ahead))
        cached = self._lane_paths.get(key)
        if cached is not None:
            return cached
        lanes: list[str] = []
        lane: str | None = lane_id
        pending = list(edges_ahead)
        for _ in range(4 * len(pending) + 4):  # each edge is reached through at most a few internal lanes
            if lane is None:
                break
            lanes.append(lane)
            if not pending:
                break
            current_edge = self._net.getLane(lane).getEdge().getID()
            if current_edge == pending[0]:
                pending.pop(0)
                if not pending:
                    break
            lane = self._next_lane(lane, pending[0])
        cached = tuple(lanes)
        self._lane_paths[key] = cached
        return cached

    def path_profile(self, lane_id: str, edges_ahead: Sequence[str]) -> tuple[np.ndarray, np.ndarray]:
        """(breakpoints [m] from the start of ``lane_id``, grades [rad]) along lane + later route edges."""
        key = (lane_id, tuple(edges_ahead))
        cached = self._paths.get(key)
        if cached is not None:
            return cached
        starts, grades, offset = [], [], 0.0
        for lane in self.path_lanes(lane_id, edges_ahead):
            s, g, length_m = self.lane_profile(lane)
            starts.append(s + offset)
            grades.append(g)
            offset += length_m
        cached = (np.concatenate(starts), np.concatenate(grades))
        self._paths[key] = cached
        return cached

    def grade_ahead(
        self,
        lane_ids: Sequence[str],
        start_m: np.ndarray,
        edges_ahead: Sequence[Sequence[str]],
        horizon_m: float = 250.0,
        step_m: float = 1.0,
    ) -> np.ndarray:
        """Grade sampled every ``step_m`` along each path from its start (pure: no libsumo).

        Args:
            lane_ids: (K,) lane each vehicle is on.
            start_m: (K,) position on that lane where the profile starts [m].
            edges_ahead: K sequences of the route edges after the current one.
            horizon_m: profile length [m]; S = floor(horizon_m / step_m) + 1 samples.
            step_m: sample spacing [m].

        Returns:
            grade_rad (K, S): grade at distances 0, step_m, 2 step_m, ... ahead (0 for a vehicle whose lane
            is not a lane of the network, e.g. '' while it is parked).
        """
        offsets = np.arange(int(np.floor(horizon_m / step_m + 1e-9)) + 1) * step_m  # (S,)
        out = np.empty((len(lane_ids), len(offsets)))
        groups: dict[tuple[str, tuple[str, ...]], list[int]] = {}
        for k, (lane, ahead) in enumerate(zip(lane_ids, edges_ahead)):
            groups.setdefault((lane, tuple(ahead)), []).append(k)
        start_m = np.asarray(start_m, dtype=np.float64)
        for (lane, ahead), rows in groups.items():
            if not self.has_lane(lane):
                out[rows] = 0.0
                continue
            breaks, grades = self.path_profile(lane, ahead)
            s = np.maximum(start_m[rows], 0.0)[:, None] + offsets[None, :]  # (k, S)
            j = np.clip(np.searchsorted(breaks, s, side="right") - 1, 0, len(grades) - 1)
            out[rows] = grades[j]
        return out


def grade_ahead_of(grade_map: GradeMap, frame, rows: np.ndarray, horizon_m: float = 250.0, step_m: float = 1.0,
                   ahead: Sequence[Sequence[str]] | None = None) -> np.ndarray:
    """(K, S) grade [rad] ahead of the vehicles ``rows`` of a :class:`~sumo_ai2.sim.state.VehicleFrame`, from
    their centres (the frame's lane and front position minus half the length; the routes ahead from libsumo
    unless ``ahead`` gives them, e.g. from :func:`routes_ahead`)."""
    rows = np.asarray(rows, dtype=np.int64)
    lanes = [frame.lane_id[r] for r in rows]
    starts = frame.lane_pos_m[rows] - 0.5 * frame.length_m[rows]
    if ahead is None:
        ahead = routes_ahead([frame.ids[r] for r in rows])
    return grade_map.grade_ahead(lanes, starts, ahead, horizon_m, step_m)


def routes_ahead(vehicle_ids: Sequence[str]) -> list[tuple[str, ...]]:
    """The route edges after each running SUMO vehicle's current one (reads libsumo)."""
    v = libsumo().vehicle
    out = []
    for vid in vehicle_ids:
        route, index = v.getRoute(vid), v.getRouteIndex(vid)
        out.append(tuple(route[index + 1:]))
    return out
