"""Each vehicle's own acceleration bounds from its SUMO vType (live runs): ``accel`` and ``emergencyDecel``.

A user's vTypes may differ from SUMO's class defaults (:data:`sumo_ai2.dynamics.class_limits.CLASS_LIMITS`,
what recordings without vTypes use); read once per vehicle and kept while it is in the network.
"""

from __future__ import annotations

import numpy as np

from sumo_ai2.sim._libsumo import vehicle_getter


class VTypeLimits:
    """Callable: ``(frame, index (H,))`` -> (accel_max (H,) [m/s^2], decel_max (H,) [m/s^2], positive)."""

    def __init__(self) -> None:
        self._accel = vehicle_getter("getAccel")
        self._decel = vehicle_getter("getEmergencyDecel")
        self._known: dict[str, tuple[float, float]] = {}

    def __call__(self, frame, index: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        if len(self._known) > 2 * len(frame.ids) + 1000:  # forget the vehicles that left
            present = set(frame.ids)
            self._known = {k: v for k, v in self._known.items() if k in present}
        out = np.empty((len(index), 2))
        for r, i in enumerate(np.asarray(index, dtype=int)):
            vid = frame.ids[i]
            got = self._known.get(vid)
            if got is None:
                got = self._known[vid] = (float(self._accel(vid)), float(self._decel(vid)))
            out[r] = got
        return out[:, 0], out[:, 1]
