"""Vehicles held by a red traffic light (SUMO's ``vehicle.getNextTLS``), for the analysis' junction rule.

A vehicle is **held** when the next signal on its route shows red (``r``/``R``) or red-yellow (``u``) for its
link and it can still stop before the stop line: distance ``d`` to the line <= ``reach_m`` and
``v^2 / (2 d) <= decel_mps2`` (9 m/s^2, SUMO's default emergency deceleration of a car: SUMO's drivers decide
at amber and do not run a red light they can physically stop for). Amber (``y``) is not red: a driver may
still go. The stop line distance is returned so a held vehicle's futures stop at it.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from sumo_ai2.sim._libsumo import vehicle_getter

RED_STATES = frozenset("rRu")


class SignalReader:
    """Callable: ``(ids, speed (N,))`` -> (held (N,) bool, distance to the stop line [m] (N,), inf if none)."""

    def __init__(self, reach_m: float = 100.0, decel_mps2: float = 9.0) -> None:
        self.reach_m, self.decel_mps2 = float(reach_m), float(decel_mps2)
        self._next_tls = vehicle_getter("getNextTLS")

    def __call__(self, ids: Sequence[str], speed_mps: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        n = len(ids)
        dist = np.full(n, np.inf)
        red = np.zeros(n, dtype=bool)
        for k, vid in enumerate(ids):
            nxt = self._next_tls(vid)
            if nxt:
                _, _, d, state = nxt[0]
                dist[k] = max(float(d), 0.0)
                red[k] = state in RED_STATES
        v = np.asarray(speed_mps, dtype=float)
        with np.errstate(divide="ignore", invalid="ignore"):
            can_stop = (dist <= self.reach_m) & ((dist < 0.5) | (v * v / (2.0 * np.maximum(dist, 1e-6))
                                                               <= self.decel_mps2))
        return red & can_stop, dist
