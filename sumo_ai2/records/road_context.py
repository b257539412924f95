"""The road context of one analysis step: everything the step needs to know of the road, built once.

A :class:`RoadContext` is made for one frame (V vehicles) and its S hosts, in the world frame, by a road
reader: :class:`~sumo_ai2.sim.roads.NetworkRoads` with a network (a live run, or a recording with its network),
:class:`~sumo_ai2.analysis.learnt_roads.LearntRoads` without one (lanes learnt from the traffic, a flat road:
:meth:`RoadContext.flat`). The analysis step (:func:`~sumo_ai2.analysis.step.analyse`) reads it, and
:meth:`RoadContext.at_slots` gives what it holds per scene slot (S, N), :class:`SlotRoads`, once the scenes are
chosen (``agents``: each slot's frame row, -1 for an empty slot). Nothing here reads SUMO.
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

    def at_slots(self, agents: np.ndarray, origin_xy: np.ndarray, heading_rad: np.ndarray, predictor_lanes: bool,
                 extension_lanes: bool) -> SlotRoads:
        """The context per scene slot (:class:`SlotRoads`) once the scenes are chosen: ``agents`` (S, N) each slot's
        frame row (-1: empty), ``origin_xy`` (S, 2) [m] and ``heading_rad`` (S,) the scene frames (world frame);
        ``predictor_lanes`` / ``extension_lanes``: whether a predictor that follows lanes / the extension along
        lanes needs the slots' lanes."""
        rows, filled = np.maximum(agents, 0), agents >= 0  # (S, N) each slot's frame row, whether it has one
        hold = stop_m = oncoming = lanes = framed = None
        if self.stops is not None:
            hold = np.where(filled, self.stops.reason[rows], HoldReason.NONE).astype(np.int8)
            stop_m = self.stops.stop_m[rows]
        if self.lane_ids is not None:  # headings further apart than ONCOMING_RAD, in another lane than the host
            apart = np.abs(wrap_angle(self.heading_rad[rows] - self.heading_rad[rows[:, :1]]))
            oncoming = filled & (apart > ONCOMING_RAD) & (self.lane_ids[rows] != self.lane_ids[rows[:, :1]])
            oncoming[:, 0] = False
        if self.vehicle_lanes is not None and predictor_lanes:
            lanes = _slot_lanes(self.vehicle_lanes, rows, filled, origin_xy, heading_rad)
        if self.vehicle_lanes is not None and extension_lanes:
            framed = FramedLanes(self.vehicle_lanes, agents, np.asarray(origin_xy, float),
                                 np.asarray(heading_rad, float))
        return SlotRoads(hold, stop_m, oncoming, lanes, framed)


@dataclass(frozen=True)
class SlotRoads:
    """A :class:`RoadContext` per scene slot (S scenes of N slots; :meth:`RoadContext.at_slots`).

    Attributes:
        hold: (S, N) int8 :class:`HoldReason` of each slot's vehicle (``NONE`` for empty slots), or None (nobody
            can be held).
        stop_m: (S, N) its distance to the stop line [m], or None (with ``hold``).
        oncoming: (S, N) slots driving the other way in another lane than their host (never the host), or None
            (lanes unknown).
        lanes: each slot's lane ahead (``SLOT_LANE_M``) in its scene's frame, S x N rows (empty slots invalid), for
            a predictor that follows lanes; or None.
        framed: the slots' lanes seen from their scene frames, for extending ambient modes along them; or None.
    """

    hold: np.ndarray | None
    stop_m: np.ndarray | None
    oncoming: np.ndarray | None
    lanes: LaneReference | None
    framed: FramedLanes | None

    @property
    def held(self) -> np.ndarray | None:
        """(S, N) bool: slots held for any reason, or None."""
        return None if self.hold is None else self.hold != HoldReason.NONE


def _slot_lanes(vehicle_lanes: LaneReference, rows: np.ndarray, filled: np.ndarray, origin_xy: np.ndarray,
                heading_rad: np.ndarray) -> LaneReference:
    """:attr:`SlotRoads.lanes` from every vehicle's lane (V rows, world frame); ``rows``, ``filled`` (S, N)."""
    n = rows.shape[1]
    slots = vehicle_lanes.take(rows.reshape(-1))
    keep = int(round(SLOT_LANE_M / slots.ds_m)) + 1
    slots = dataclasses.replace(slots, centre_xy=slots.centre_xy[:, :keep], valid=slots.valid & filled.reshape(-1))
    return slots.rotated(np.repeat(origin_xy, n, axis=0), np.repeat(heading_rad, n))
