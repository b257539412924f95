"""Grade ahead along the route: closed form on the graded test road, and SUMO's own slope while driving."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sumo_ai2.dynamics.grade import GradeProfile
from sumo_ai2.errors import UserError
from sumo_ai2.sim._libsumo import libsumo
from sumo_ai2.sim.grade import GradeMap, grade_ahead_of
from sumo_ai2.sim.session import SumoSession
from sumo_ai2.sim.state import FramePuller

UP, DOWN = math.atan(0.04), math.atan(-0.02)


def test_closed_form_profile_and_hold_after_route_end(scenario):
    gm = GradeMap(scenario["net"])
    grade = gm.grade_ahead(["e0_1", "e1_2"], np.array([900.0, 500.0]), [("e1", "e2"), ("e2",)],
                           horizon_m=2000.0, step_m=1.0)
    assert grade.shape == (2, 2001)
    d = np.arange(2001.0)
    up_len = 1000.0 * math.hypot(1.0, 0.04)  # 3-D length of the 4 % edge
    # vehicle 0: 100 m flat, the junction, ~1000.8 m at +4 %, 500 m at -2 %, then the route ends
    np.testing.assert_array_equal(grade[0, d < 99], 0.0)
    np.testing.assert_allclose(grade[0, (d > 101) & (d < 100 + up_len - 1)], UP, rtol=1e-9)
    np.testing.assert_allclose(grade[0, d > 100 + up_len + 1], DOWN, rtol=1e-9)  # held past 1601 m
    # vehicle 1: half way up e1 (3-D lane position 500 m)
    np.testing.assert_allclose(grade[1, d < up_len - 500 - 1], UP, rtol=1e-9)
    np.testing.assert_allclose(grade[1, d > up_len - 500 + 1], DOWN, rtol=1e-9)
    # the breakpoint lies where the 3-D lengths put it
    first_down = np.argmax(grade[1] < 0)
    assert abs(first_down - (up_len - 500.0)) <= 1.5


def test_profile_follows_sumo_slope_while_driving(scenario):
    """Predicted grade at the distance driven equals SUMO's slope when the whole car is on one segment."""
    gm = GradeMap(scenario["net"])
    with SumoSession(net=scenario["net"], routes=[scenario["routes"]]) as s:
        v = libsumo().vehicle
        for _ in range(250):
            s.step()
        frame = FramePuller()()
        ids = list(frame.ids)
        profile = GradeProfile(0.5, grade_ahead_of(gm, frame, np.arange(len(ids)), horizon_m=2600.0, step_m=0.5))
        assert profile.grade_rad.shape == (len(ids), 5201)
        start = np.array([v.getDistance(k) for k in ids])
        compared = set()
        for _ in range(600):
            s.step()
            for k, vid in enumerate(ids):
                if vid not in v.getIDList():
                    continue
                length = v.getLength(vid)
                x_centre = v.getPosition(vid)[0] - length / 2
                if min(abs(x_centre - 1000.0), abs(x_centre - 2000.0)) < length / 2 + 2.0:
                    continue  # SUMO's slope is the front-to-back slope: ramps over one car length
                travelled = np.array([v.getDistance(vid) - start[k]])
                predicted = profile(np.full((len(ids), 1), travelled[0]))[k, 0]
                assert predicted == pytest.approx(math.radians(v.getSlope(vid)), abs=1e-9)
                compared.add(round(predicted, 6))
    assert compared >= {0.0, round(UP, 6), round(DOWN, 6)}


def test_bad_network_is_user_error(tmp_path):
    with pytest.raises(UserError, match="network file .*none.net.xml: not found"):
        GradeMap(tmp_path / "none.net.xml")
    broken = tmp_path / "broken.net.xml"
    broken.write_text("<net><edge")
    with pytest.raises(UserError, match="broken.net.xml: cannot read"):
        GradeMap(broken)


def test_a_parked_vehicle_lane_gets_a_flat_profile_not_a_crash(scenario):
    """libsumo reports lane '' for a vehicle parked off the road (a bus at a stop with parking="1")."""
    gm = GradeMap(scenario["net"])
    grade = gm.grade_ahead(["", "e0_1", "nope_0"], np.array([0.0, 900.0, 0.0]), [(), ("e1",), ()],
                           horizon_m=200.0, step_m=1.0)
    np.testing.assert_array_equal(grade[[0, 2]], 0.0)
    assert np.isclose(grade[1], UP).any()
    assert not gm.has_lane("") and gm.has_lane("e0_1")
