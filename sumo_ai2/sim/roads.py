"""The road context of an analysis step read from a SUMO network (a live run, or a recording with its network).

:class:`NetworkRoads` gathers, once per analysis step, what the step needs of the road
(:class:`~sumo_ai2.records.road_context.RoadContext`): each vehicle's route ahead (libsumo's in a live run, the
recording's own offline), the lanes ahead along those routes (:class:`~sumo_ai2.sim.lane_paths.LanePaths`), the
hosts' grade ahead (:func:`~sumo_ai2.sim.grade.grade_ahead_of`), which pairs can meet (related edges,
:mod:`~sumo_ai2.sim.candidates`; conflicting junction links, :mod:`~sumo_ai2.sim.junction_links`), the vehicles
held at stop lines (:class:`~sumo_ai2.sim.signals.SignalReader`) and the hosts' acceleration bounds.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from sumo_ai2.dynamics.class_limits import class_limits
from sumo_ai2.dynamics.grade import GradeProfile
from sumo_ai2.records.road_context import AHEAD_M, STEP_M, RoadContext
from sumo_ai2.sim.candidates import EdgeRelations
from sumo_ai2.sim.grade import GradeMap, grade_ahead_of, routes_ahead
from sumo_ai2.sim.junction_links import JunctionLinks
from sumo_ai2.sim.lane_paths import LanePaths


def _class_limits(frame, hosts: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """SUMO's class defaults (:mod:`~sumo_ai2.dynamics.class_limits`) of the hosts' vehicle classes."""
    return class_limits([frame.vclass[h] for h in hosts])


def _libsumo_routes(ids, edges) -> list:
    """The running vehicles' routes ahead, from libsumo (:func:`~sumo_ai2.sim.grade.routes_ahead`)."""
    return routes_ahead(ids)


class NetworkRoads:
    """Road contexts from a network (module docstring); one per run.

    Args:
        grade_map: the network read (:class:`~sumo_ai2.sim.grade.GradeMap`).
        related_edges: only vehicles on related edges can meet (``candidates = "network"``).
        junction_foes: at a shared junction only vehicles on conflicting links can meet.
        signals: ``(frame, yields) -> StopLines`` (:class:`~sumo_ai2.sim.signals.SignalReader`), or None (nobody
            is held: a recording, or ``signals = false``).
        routes: ``(ids, current edges) -> route edges after each one`` (a recording's
            :class:`~sumo_ai2.sim.recorded.RecordedRoutes`), or None: libsumo's.
        accel_limits: ``(frame, hosts) -> (accel_max (S,), decel_max (S,))`` [m/s^2] (a live run's
            :class:`~sumo_ai2.sim.vtype_limits.VTypeLimits`), or None: SUMO's class defaults.
    """

    def __init__(self, grade_map: GradeMap, related_edges: bool = True, junction_foes: bool = True,
                 signals=None, routes: Callable | None = None, accel_limits: Callable | None = None) -> None:
        self.grade_map = grade_map
        self.lane_paths = LanePaths(grade_map)
        self.relations = EdgeRelations(grade_map.net) if related_edges else None
        junctions = JunctionLinks(grade_map.net) if junction_foes else None
        self.junctions = junctions if junctions is not None and junctions.active else None
        self.signals = signals
        self.routes = routes or _libsumo_routes
        self.accel_limits = accel_limits or _class_limits

    def update(self, frame) -> None:
        """Nothing is learnt from the frames: the network says it all."""

    def prime(self) -> None:
        """Load the lane paths' compiled kernel (an empty query; :mod:`~sumo_ai2.analysis.prime`)."""
        self.lane_paths.reference([], np.zeros((0, 2)), [])

    def context(self, frame, hosts: np.ndarray, host_lanes: bool, vehicle_lanes: bool) -> RoadContext:
        """The road context of ``frame`` (V vehicles) and its hosts (S,) (frame rows); ``host_lanes`` /
        ``vehicle_lanes``: whether the hosts' / every vehicle's lanes ahead are needed."""
        every = self.junctions is not None or vehicle_lanes  # every vehicle's route ahead is needed
        if every:
            routes = self.routes(list(frame.ids), frame.edge_id)
            ahead = [routes[h] for h in hosts]
        else:
            ahead = self.routes([frame.ids[h] for h in hosts], [frame.edge_id[h] for h in hosts])
        lanes = None
        if vehicle_lanes:  # every vehicle's lane ahead, once: the hosts' plans and the slots' modes share it
            lanes = self.lane_paths.reference(list(frame.lane_id), frame.xyz_m[:, :2], routes, AHEAD_M, STEP_M)
            mine = lanes.take(hosts) if host_lanes else None
        elif host_lanes:
            mine = self.lane_paths.reference([frame.lane_id[h] for h in hosts], frame.xyz_m[hosts, :2], ahead,
                                             AHEAD_M, STEP_M)
        else:
            mine = None
        grade = GradeProfile(STEP_M, grade_ahead_of(self.grade_map, frame, hosts, horizon_m=AHEAD_M, step_m=STEP_M,
                                                    ahead=ahead))
        stops = None if self.signals is None else self.signals(frame, yields=self.junctions is not None)
        return RoadContext(hosts, grade, self.accel_limits(frame, hosts), mine, lanes, tuple(ahead),
                           self._can_meet(frame, routes if every else None), stops,
                           frame.lane_array, np.asarray(frame.heading_rad))

    def _can_meet(self, frame, routes) -> Callable | None:
        """``can_meet(h, o)`` over frame rows: related edges and, at a shared junction, conflicting links; None
        when neither applies. ``routes``: every vehicle's route ahead (needed with junction links)."""
        rel, junctions = self.relations, self.junctions
        if rel is None and junctions is None:
            return None
        edges = frame.edge_array
        index = None if rel is None else rel.index_of(frame.edge_id)  # each vehicle's edge looked up once
        links = None if junctions is None else junctions.links(frame.lane_id, routes)

        def can_meet(h, o):
            ok = rel.allowed_index(index[h], index[o]) if rel is not None else np.ones(len(h), dtype=bool)
            if links is not None:
                for k in np.nonzero(ok & (edges[h] != edges[o]))[0]:
                    ok[k] = junctions.can_meet(links[h[k]], links[o[k]])
            return ok

        return can_meet
