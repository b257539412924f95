"""The road context of one analysis step: everything the step needs to know of the road, built once.

A :class:`RoadContext` is made for one frame (V vehicles) and its S hosts, in the world frame, by a road
reader: :class:`~sumo_ai2.sim.roads.NetworkRoads` with a network (a live run, or a recording with its network),
:class:`~sumo_ai2.analysis.learnt_roads.LearntRoads` without one (lanes learnt from the traffic, a flat road:
:meth:`RoadContext.flat`). The analysis step (:func:`~sumo_ai2.analysis.step.analyse`) reads it, and its
``slot_*`` methods give what it holds per scene slot (S, N) once the scenes are chosen (``agents``: each slot's
frame row, -1 for an empty slot). Nothing here reads SUMO.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from dataclasses import dataclass
from enum import IntEnum

import numpy as np

from sumo_ai2.arrays import wrap_angle
from sumo_ai2.dynamics.grade import GradeProfile
from sumo_ai2.dynamics.lane_extend import FramedLanes
from sumo_ai2.dynamics.lane_follow import LaneReference

AHEAD_M = 400.0
"""Length of the host lanes and grade profiles ahead [m], sampled every ``STEP_M``."""
STEP_M = 1.0
"""Spacing of the lane and grade samples ahead [m]."""
SLOT_LANE_M = 200.0
"""Length of each scene slot's lane ahead given to a predictor that follows lanes [m]."""
ONCOMING_RAD = np.radians(150.0)
"""Headings further apart than this are driving the other way [rad]."""


class HoldReason(IntEnum):
    """Why a vehicle is planned and predicted to stop at a stop line (:mod:`~sumo_ai2.sim.signals`)."""

    NONE = 0
    RED = 1  # the next signal shows red (or red-yellow) and the vehicle can still stop for it
    YIELD = 2  # a minor link SUMO reports not open: a foe with the right of way approaches


@dataclass(frozen=True)
class StopLines:
    """The vehicles of a frame held at a stop line.

    Attributes:
        reason: (V,) int8 :class:`HoldReason` of each vehicle (``NONE``: not held).
        stop_m: (V,) distance to its next stop line [m] (inf: none known).
    """

    reason: np.ndarray
    stop_m: np.ndarray

    @property
    def held(self) -> np.ndarray:
        """(V,) bool: held for any reason."""
        return self.reason != HoldReason.NONE


@dataclass(frozen=True)
class RoadContext:
    """The road around one analysis step's vehicles (V in the frame, S hosts), world frame.

    Attributes:
        hosts: (S,) int64 frame rows of the hosts.
        grade: grade ahead of each host (S rows, ``STEP_M`` samples over ``AHEAD_M``) [rad]; zeros on a flat road.
        accel_bounds: ((S,) largest acceleration, (S,) largest braking) of each host [m/s^2], or None (no bound).
        host_lanes: the hosts' lanes ahead (S rows, ``AHEAD_M``), or None (no behaviour follows its lane).
        vehicle_lanes: every vehicle's lane ahead (V rows, ``AHEAD_M``), or None (nothing needs the ambient
            vehicles' lanes: neither the predictor nor the extension past the horizon).
        routes_ahead: S sequences: the route edges after each host's current one (empty without a network).
        can_meet: ``(h (P,), o (P,)) -> (P,) bool`` over frame rows, which pairs can meet on the network
            (:mod:`~sumo_ai2.sim.candidates`, :mod:`~sumo_ai2.sim.junction_links`), or None (every pair).
        stops: the vehicles held at a stop line (V,), or None (none held: no signals read).
        lane_ids: (V,) object lane of each vehicle ('' parked), or None (lanes unknown: none is oncoming).
        heading_rad: (V,) heading of each vehicle [rad], or None (with ``lane_ids``).
    """

    hosts: np.ndarray
    grade: GradeProfile
    accel_bounds: tuple[np.ndarray, np.ndarray] | None = None
    host_lanes: LaneReference | None = None
    vehicle_lanes: LaneReference | None = None
    routes_ahead: tuple = ()
    can_meet: Callable | None = None
    stops: StopLines | None = None
    lane_ids: np.ndarray | None = None
    heading_rad: np.ndarray | None = None

    @classmethod
    def flat(cls, hosts: np.ndarray, **known) -> "RoadContext":
        """The "no network" form: a flat road, every pair can meet, nobody held; ``known`` gives what is known
        all the same (e.g. lanes learnt from the traffic, class acceleration bounds)."""
        hosts = np.asarray(hosts, np.int64)
        return cls(hosts, GradeProfile(STEP_M, np.zeros((len(hosts), int(AHEAD_M / STEP_M) + 1))),
                   routes_ahead=((),) * len(hosts), **known)

    def slot_holds(self, agents: np.ndarray) -> tuple[np.ndarray, np.ndarray] | None:
        """(reason (S, N) int8 :class:`HoldReason`, distance to the stop line (S, N) [m]) of every scene slot's
        vehicle (``NONE`` for empty slots), or None when nobody can be held."""
        if self.stops is None:
            return None
        slot = np.maximum(agents, 0)
        reason = np.where(agents >= 0, self.stops.reason[slot], HoldReason.NONE).astype(np.int8)
        return reason, self.stops.stop_m[slot]

    def slot_oncoming(self, agents: np.ndarray) -> np.ndarray | None:
        """(S, N) scene slots driving the other way (headings more than ``ONCOMING_RAD`` apart) in another lane
        than their host (:func:`~sumo_ai2.analysis.step.oncoming_cap`), or None (lanes unknown)."""
        if self.lane_ids is None:
            return None
        slot = np.maximum(agents, 0)
        host = slot[:, :1]
        apart = np.abs(wrap_angle(self.heading_rad[slot] - self.heading_rad[host]))
        out = (agents >= 0) & (apart > ONCOMING_RAD) & (self.lane_ids[slot] != self.lane_ids[host])
        out[:, 0] = False
        return out

    def slot_lanes(self, agents: np.ndarray, origin_xy: np.ndarray, heading_rad: np.ndarray) -> LaneReference | None:
        """Each scene slot's lane ahead (``SLOT_LANE_M``) in its scene's frame (S x N rows; empty slots invalid),
        for a predictor that follows lanes; None without ``vehicle_lanes``. ``origin_xy`` (S, 2) [m] and
        ``heading_rad`` (S,) are the scene frames (world frame)."""
        if self.vehicle_lanes is None:
            return None
        n = agents.shape[1]
        slots = self.vehicle_lanes.take(np.maximum(agents, 0).reshape(-1))
        keep = int(round(SLOT_LANE_M / slots.ds_m)) + 1
        slots = dataclasses.replace(slots, centre_xy=slots.centre_xy[:, :keep],
                                    valid=slots.valid & (agents.reshape(-1) >= 0))
        return slots.rotated(np.repeat(origin_xy, n, axis=0), np.repeat(heading_rad, n))

    def slot_framed_lanes(self, agents: np.ndarray, origin_xy: np.ndarray, heading_rad: np.ndarray
                          ) -> FramedLanes | None:
        """The slots' lanes seen from their scene frames, for extending ambient modes along them; None without
        ``vehicle_lanes``."""
        if self.vehicle_lanes is None:
            return None
        return FramedLanes(self.vehicle_lanes, agents, np.asarray(origin_xy, float), np.asarray(heading_rad, float))
