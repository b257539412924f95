"""Each vehicle's acceleration bounds come from its own vType in a live run (sim/vtype_limits.py)."""

from __future__ import annotations

import numpy as np

from sumo_ai2.dynamics.class_limits import CLASS_LIMITS
from sumo_ai2.sim.session import SumoSession
from sumo_ai2.sim.state import FramePuller
from sumo_ai2.sim.vtype_limits import VTypeLimits


def test_a_users_vtype_and_the_class_defaults(scenario, tmp_path):
    """The car vType is the user's (accel 1.7, emergencyDecel 6.5); the truck vType sets neither, so SUMO's
    truck defaults apply, which are the class table's."""
    routes = tmp_path / "r.rou.xml"
    routes.write_text(
        '<routes><vType id="car" vClass="passenger" accel="1.7" emergencyDecel="6.5"/>'
        '<vType id="truck" vClass="truck"/><route id="r" edges="e0 e1 e2"/>'
        '<vehicle id="c" type="car" route="r" depart="0"/><vehicle id="t" type="truck" route="r" depart="2"/>'
        "</routes>")
    with SumoSession(net=scenario["net"], routes=[routes]) as s:
        pull = FramePuller()
        for _ in range(40):
            s.step()
        frame = pull()
        accel, decel = VTypeLimits()(frame, np.arange(len(frame.ids)))
    got = dict(zip(frame.ids, zip(accel, decel)))
    assert got["c"] == (1.7, 6.5) and got["t"] == CLASS_LIMITS["truck"]
