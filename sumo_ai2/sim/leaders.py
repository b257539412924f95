"""Each vehicle's leader along its lanes, as SUMO's car-following and SSM device see it.

``vehicle.getLeader(id, range)`` looks along the vehicle's current lane and the lanes its route continues on
(junction-internal lanes included) and returns the nearest vehicle ahead and the distance from the follower's
front bumper **plus its minGap** to the leader's rear bumper; the bumper-to-bumper gap is that distance plus the
follower's minGap (read once per vehicle). SUMO may return a leader beyond ``range``; callers filter by gap.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from sumo_ai2.sim._libsumo import vehicle_getter


class LeaderReader:
    """Callable: ``ids`` (SUMO's order) -> (leader index into ``ids`` (N,) int64, -1 = none; gap [m] (N,))."""

    def __init__(self, range_m: float) -> None:
        self.range_m = float(range_m)
        self._get_leader = vehicle_getter("getLeader")
        self._get_min_gap = vehicle_getter("getMinGap")
        self._min_gap: dict[str, float] = {}

    def __call__(self, ids: Sequence[str]) -> tuple[np.ndarray, np.ndarray]:
        n = len(ids)
        if len(self._min_gap) > 2 * n + 64:  # forget vehicles that left
            self._min_gap = {k: self._min_gap[k] for k in ids if k in self._min_gap}
        index = {vid: k for k, vid in enumerate(ids)}
        leader = np.full(n, -1, dtype=np.int64)
        gap = np.full(n, np.inf)
        for k, vid in enumerate(ids):
            found = self._get_leader(vid, self.range_m)  # libsumo: ("", -1) without a leader; TraCI: None
            lead, dist = found if found else ("", -1.0)
            if not lead or lead not in index:
                continue
            mg = self._min_gap.get(vid)
            if mg is None:
                mg = self._min_gap[vid] = float(self._get_min_gap(vid))
            leader[k], gap[k] = index[lead], dist + mg
        return leader, gap
