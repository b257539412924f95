"""The simulation layer on the project's shipped highway scenario (ramps, junctions, vertical curves)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from sumo_ai2.sim._libsumo import libsumo
from sumo_ai2.sim.grade import GradeMap, grade_ahead_of
from sumo_ai2.sim.history import HistoryBuffer
from sumo_ai2.sim.session import SumoSession
from sumo_ai2.sim.state import FramePuller

FREE = Path(__file__).resolve().parents[2] / "routes" / "free.sumocfg"
STEP_M = 0.5

pytestmark = pytest.mark.skipif(not FREE.is_file(), reason="routes/free.sumocfg not built yet")


def test_grade_profile_equals_sumo_slope_along_routes():
    """Where a whole car lies on one constant-grade stretch of its predicted path, SUMO's slope equals it."""
    session = SumoSession(sumocfg=FREE)
    grade_map = GradeMap(session.net_file)
    with session:
        v = libsumo().vehicle
        for _ in range(400):
            session.step()
        frame0 = FramePuller()()
        ids = list(frame0.ids)
        grade = grade_ahead_of(grade_map, frame0, np.arange(len(ids)), 2500.0, STEP_M)
        start = {vid: v.getDistance(vid) for vid in ids}
        compared, errors, grades_seen = 0, [], set()
        buffer, puller = HistoryBuffer(64), FramePuller()
        for _ in range(600):
            session.step()
            frame = puller()
            buffer.update(frame)
            for k, vid in enumerate(ids):
                if vid not in buffer:
                    continue
                half = v.getLength(vid) / 2 + 1.0
                d = v.getDistance(vid) - start[vid]
                lo, hi = int(np.floor((d - half) / STEP_M)), int(np.ceil((d + half) / STEP_M))
                if lo < 0 or hi >= grade.shape[1] or np.ptp(grade[k, lo : hi + 1]) > 0:
                    continue  # SUMO's slope is front-to-back: compare only where the car spans one grade
                errors.append(grade[k, lo] - math.radians(v.getSlope(vid)))
                grades_seen.add(round(grade[k, lo], 4))
                compared += 1
    assert compared > 10_000 and len(grades_seen) > 5  # many vehicles over several distinct grades
    assert np.max(np.abs(errors)) < 1e-9
