"""The road context of an analysis step without a network: lanes learnt from the recording's traffic.

A recording without a network (SSAM ``.trj``, NGSIM, HighD, our Parquet files) gets the "no network" road
context (:meth:`~sumo_ai2.records.road_context.RoadContext.flat`: a flat road, every pair can meet, nobody
held) with the lanes :class:`~sumo_ai2.analysis.straight_lanes.TrafficLanes` learns from the traffic and SUMO's
class acceleration bounds.
"""

from __future__ import annotations

import numpy as np

from sumo_ai2.analysis.straight_lanes import TrafficLanes
from sumo_ai2.dynamics.class_limits import class_limits
from sumo_ai2.records.road_context import AHEAD_M, STEP_M, RoadContext


class LearntRoads:
    """Road contexts from lanes learnt from the frames (module docstring); one per analysis."""

    def __init__(self) -> None:
        self.lanes = TrafficLanes()

    def update(self, frame) -> None:
        """Learn the lanes from one frame (every frame, warm-up included, in time order)."""
        self.lanes.update(frame)

    def prime(self) -> None:
        """Nothing compiled to load."""

    def context(self, frame, hosts: np.ndarray, host_lanes: bool, vehicle_lanes: bool) -> RoadContext:
        """The flat road context of ``frame`` and its hosts (S,) (frame rows) with the learnt lanes asked for
        (``host_lanes``: the hosts'; ``vehicle_lanes``: every vehicle's)."""
        lanes = mine = None
        if vehicle_lanes:
            lanes = self.lanes.reference(frame, np.arange(len(frame.ids)), AHEAD_M, STEP_M)
            mine = lanes.take(hosts) if host_lanes else None
        elif host_lanes:
            mine = self.lanes.reference(frame, hosts, AHEAD_M, STEP_M)
        return RoadContext.flat(hosts, accel_bounds=class_limits([frame.vclass[h] for h in hosts]), host_lanes=mine,
                                vehicle_lanes=lanes, lane_ids=frame.lane_array,
                                heading_rad=np.asarray(frame.heading_rad))
