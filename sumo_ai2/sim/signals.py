"""Vehicles held at a stop line: by a red traffic light, or by a right of way they must yield (live runs).

A vehicle is **held** when it can still stop before the stop line (distance ``d`` to the line <= ``reach_m``
and ``v^2 / (2 d) <= decel_mps2``, 9 m/s^2, SUMO's default emergency deceleration of a car) and either

- **red**: the next signal on its route (``vehicle.getNextTLS``) shows red (``r``/``R``) or red-yellow
  (``u``) for its link. SUMO's drivers decide at amber and do not run a red light they can physically stop
  for; amber (``y``) is not red: a driver may still go.
- **must yield** (``yields``): the link at the end of its lane (the first of ``vehicle.getNextLinks``) is a
  minor one (not ``hasPrio``) that SUMO reports **not open**: a foe with the right of way is approaching and
  SUMO's junction model will not let this vehicle enter before it (priority junctions, right-before-left,
  all-way stops, minor links of signals such as a permissive left turn ``g``). ``isOpen`` is SUMO's own
  answer for the vehicle's current request, so the rule follows SUMO's gap acceptance instead of guessing
  it. A vehicle already inside the junction (on an internal lane) is committed and never held by a yield.

The stop line distance is returned so a held vehicle's futures stop at it (plans and predicted modes).
Recorded trajectories carry no link states: ``sumo-ai2 analyze`` has no held vehicles.
"""

from __future__ import annotations

import numpy as np

from sumo_ai2.records.road_context import HoldReason, StopLines
from sumo_ai2.sim._libsumo import libsumo, vehicle_getter

RED_STATES = frozenset("rRu")


class SignalReader:
    """Callable: ``(frame, yields)`` -> :class:`~sumo_ai2.records.road_context.StopLines` of the frame's N
    vehicles: what holds each (:class:`~sumo_ai2.records.road_context.HoldReason`) and its distance to the stop
    line [m] (inf if none).

    ``red``: read the signals (False for a network without traffic lights: no ``getNextTLS`` calls).
    ``yields`` (per call): apply the must-yield rule (pass False where the network has no junction foes).
    """

    def __init__(self, reach_m: float = 100.0, decel_mps2: float = 9.0, red: bool = True) -> None:
        self.reach_m, self.decel_mps2, self.red = float(reach_m), float(decel_mps2), bool(red)
        self._next_tls = vehicle_getter("getNextTLS")
        self._next_links = vehicle_getter("getNextLinks")
        self._lane_length: dict[str, float] = {}

    def _length(self, lane_id: str) -> float:
        length = self._lane_length.get(lane_id)
        if length is None:
            length = self._lane_length[lane_id] = float(libsumo().lane.getLength(lane_id))
        return length

    def __call__(self, frame, yields: bool = False) -> StopLines:
        ids = frame.ids
        n = len(ids)
        dist = np.full(n, np.inf)
        red = np.zeros(n, dtype=bool)
        must_yield = np.zeros(n, dtype=bool)
        for k, vid in enumerate(ids):
            if self.red:
                nxt = self._next_tls(vid)
                if nxt:
                    _, _, d, state = nxt[0]
                    dist[k] = max(float(d), 0.0)
                    red[k] = state in RED_STATES
            lane = frame.lane_id[k]
            if yields and not red[k] and lane and not lane.startswith(":"):
                links = self._next_links(vid)
                if links:
                    has_prio, is_open, state = links[0][1], links[0][2], links[0][5]
                    if not is_open and not has_prio and state not in RED_STATES:
                        must_yield[k] = True
                        dist[k] = max(self._length(lane) - float(frame.lane_pos_m[k]), 0.0)
        v = np.asarray(frame.speed_mps, dtype=float)
        with np.errstate(divide="ignore", invalid="ignore"):
            can_stop = (dist <= self.reach_m) & ((dist < 0.5) | (v * v / (2.0 * np.maximum(dist, 1e-6))
                                                               <= self.decel_mps2))
        reason = np.where(red & can_stop, HoldReason.RED, np.where(must_yield & can_stop, HoldReason.YIELD,
                                                                     HoldReason.NONE)).astype(np.int8)
        return StopLines(reason, dist)
