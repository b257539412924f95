"""Lanes learnt from the traffic itself, for recordings without a network (NGSIM, HighD, SSAM ``.trj``).

Rule (documented choice; motorway recordings, whose lanes are straight over a few hundred metres): the
vehicles that share a lane label form that lane, those that share an edge (the recording's road or link) its
road. Over every frame seen so far (:meth:`TrafficLanes.update`) the road's direction is the sum of its
vehicles' displacements from one frame to the next (per-frame headings of recorded data are too noisy: a
0.01 rad error is 1 m sideways at 100 m), and a lane's centre line the straight line in that direction through
the mean position of every sample on it (vehicles keep, on average, to the lane centre). A vehicle's
:class:`~sumo_ai2.dynamics.lane_follow.LaneReference` is that line ahead of it, its offset its lateral distance
from it; a neighbouring lane exists on a side where another lane of the same road has its centre line 2-6 m
away (the nearest gives the lane width, 3.7 m otherwise). No reference (the behaviour's own plan is kept) for
a lane with under 30 samples, a road with under 50 m of displacement, or a vehicle more than 0.75 lane widths
from its lane's line (a curve, or a lane label that is not a lane).
"""

from __future__ import annotations

import numpy as np

from sumo_ai2.dynamics.lane_follow import LaneReference

MIN_SAMPLES = 30
MIN_TRAVEL_M = 50.0
MAX_JUMP_M = 10.0
DEFAULT_WIDTH_M = 3.7


class TrafficLanes:
    """Road directions and lane centre lines learnt from frames (module docstring)."""

    def __init__(self) -> None:
        self._travel: dict[str, np.ndarray] = {}  # edge -> summed displacement (2,)
        self._sums: dict[tuple[str, str], np.ndarray] = {}  # (edge, lane) -> [sum x, sum y, count]
        self._last: dict[str, tuple[str, np.ndarray]] = {}  # vehicle -> (edge, centre xy) of the previous frame

    def update(self, frame) -> None:
        """Learn from one frame (every frame, in time order)."""
        xy = np.asarray(frame.xyz_m)[:, :2]
        last = {}
        for k, (vid, edge, lane) in enumerate(zip(frame.ids, frame.edge_id, frame.lane_id)):
            if not lane:
                continue
            prev = self._last.get(vid)
            if prev is not None and prev[0] == edge:
                step = xy[k] - prev[1]
                if np.hypot(*step) <= MAX_JUMP_M:
                    self._travel[edge] = self._travel.get(edge, np.zeros(2)) + step
            acc = self._sums.setdefault((edge, lane), np.zeros(3))
            acc += (xy[k, 0], xy[k, 1], 1.0)
            last[vid] = (edge, xy[k].copy())
        self._last = last

    def direction(self, edge: str) -> np.ndarray | None:
        """The learnt unit direction (2,) of an edge's traffic, or None while under ``MIN_TRAVEL_M`` of it."""
        travel = self._travel.get(edge)
        if travel is None or np.hypot(*travel) < MIN_TRAVEL_M:
            return None
        return travel / np.hypot(*travel)

    def _axis(self, edge: str):
        u = self.direction(edge)
        if u is None:
            return None
        n = np.array([-u[1], u[0]])
        centres = {lane: float((acc[:2] / acc[2]) @ n) for (e, lane), acc in self._sums.items()
                   if e == edge and acc[2] >= MIN_SAMPLES}
        return u, n, centres

    def reference(self, frame, rows: np.ndarray, length_m: float = 400.0, ds_m: float = 1.0) -> LaneReference:
        """The learnt lane ahead of the frame's vehicles ``rows`` (K,), world frame."""
        rows = np.asarray(rows, dtype=np.int64)
        k, p = len(rows), int(np.floor(length_m / ds_m + 1e-9)) + 1
        centre = np.zeros((k, p, 2))
        offset, width = np.zeros(k), np.full(k, DEFAULT_WIDTH_M)
        has_left, has_right, valid = np.zeros(k, bool), np.zeros(k, bool), np.zeros(k, bool)
        xy = np.asarray(frame.xyz_m)[:, :2]
        steps = np.arange(p) * ds_m
        axes: dict[str, object] = {}
        for j, r in enumerate(rows):
            edge, lane = frame.edge_id[r], frame.lane_id[r]
            if edge not in axes:
                axes[edge] = self._axis(edge)
            got = axes[edge]
            if got is None or lane not in got[2]:
                continue
            u, n, centres = got
            mine = centres[lane]
            gaps = np.array([c - mine for other, c in centres.items() if other != lane])
            left, right = gaps[(gaps >= 2.0) & (gaps <= 6.0)], -gaps[(gaps <= -2.0) & (gaps >= -6.0)]
            near = np.concatenate([left, right])
            w = float(near.min()) if near.size else DEFAULT_WIDTH_M
            off = float(xy[r] @ n) - mine
            if abs(off) > 0.75 * w:
                continue
            centre[j] = (xy[r] - off * n)[None, :] + steps[:, None] * u[None, :]
            offset[j], width[j] = off, w
            has_left[j], has_right[j], valid[j] = left.size > 0, right.size > 0, True
        return LaneReference(ds_m, centre, offset, width, has_left, has_right, valid)
