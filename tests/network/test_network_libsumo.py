"""The highway net and the scenarios in a real libsumo run: slopes, trucks on the climb, configs, lane changes."""

from __future__ import annotations

import math

import libsumo
import numpy as np
import pytest

from sumo_ai2.paths import Scenario, networks_dir, routes_dir, scenario_config

NET = networks_dir() / "highway" / "highway.net.xml"
VTYPES = routes_dir() / "vtypes.add.xml"
G_MPS2 = 9.80665
STRAIGHT = ("eb_in", "eb_weave", "eb_out", "wb_in", "wb_weave", "wb_out")


def _run(args: list[str], steps: int, each_step) -> None:
    libsumo.start(["sumo", "--no-step-log", "true", "--no-warnings", "true", *args])
    try:
        for _ in range(steps):
            libsumo.simulationStep()
            each_step()
    finally:
        libsumo.close()


@pytest.fixture(scope="module")
def probes(tmp_path_factory):
    """One truck and one car up the EB climb and one car over the overpass; samples (x, y, z, v, slope)."""
    rou = tmp_path_factory.mktemp("probe") / "probe.rou.xml"
    rou.write_text(
        '<routes>\n'
        '  <route id="eb" edges="eb_in eb_weave eb_out"/> <route id="nb" edges="loc_nb"/>\n'
        '  <vehicle id="truck" type="truck" depart="0" departLane="0" departSpeed="25" route="eb"/>\n'
        '  <vehicle id="car" type="car" depart="0" departLane="2" departSpeed="30" route="eb"/>\n'
        '  <vehicle id="local" type="car" depart="0" departSpeed="13" route="nb"/>\n'
        '</routes>\n')
    samples = {v: [] for v in ("truck", "car", "local")}

    def record():
        for v in libsumo.vehicle.getIDList():
            x, y, z = libsumo.vehicle.getPosition3D(v)
            samples[v].append((x, y, z, libsumo.vehicle.getSpeed(v), libsumo.vehicle.getSlope(v)))

    _run(["-n", str(NET), "-a", str(VTYPES), "-r", str(rou), "--step-length", "0.1", "--seed", "1"], 1500, record)
    return {v: np.array(s) for v, s in samples.items()}


def test_get_slope_is_atan_of_the_drawn_grade(probes):
    """getSlope [deg] = degrees(atan(dz/ds)) on the tangent grades (front bumper, so keep off the curves)."""
    for v in ("truck", "car"):
        x, slope = probes[v][:, 0], probes[v][:, 4]
        for lo, hi, grade in ((100.0, 1150.0, 0.0), (1450.0, 2050.0, 0.05), (2550.0, 3050.0, -0.04)):
            inside = (x > lo) & (x < hi)
            assert inside.sum() > 20
            np.testing.assert_allclose(slope[inside], math.degrees(math.atan(grade)), atol=1e-3)


def test_truck_is_capped_on_the_climb_by_krauss_ps(probes):
    """KraussPS: v <= sqrt((a - g sin(theta)) / a) * v_max; truck a = 0.8 m/s2, v_max = 25 m/s on 5 %."""
    x, v = probes["truck"][:, 0], probes["truck"][:, 3]
    v_cap = math.sqrt((0.8 - G_MPS2 * math.sin(math.atan(0.05))) / 0.8) * 25.0  # 15.57 m/s
    flat, climb = v[(x > 600) & (x < 1150)], v[(x > 1800) & (x < 2050)]
    assert climb.max() <= v_cap + 0.05
    assert climb.mean() > v_cap - 2.0  # it is the cap that holds it, not something else
    assert flat.mean() > 23.0 and flat.mean() - climb.mean() > 7.0
    car_x, car_v = probes["car"][:, 0], probes["car"][:, 3]  # a car (a = 2.6) keeps its speed
    car_flat, car_climb = car_v[(car_x > 600) & (car_x < 1150)], car_v[(car_x > 1800) & (car_x < 2050)]
    assert car_climb.mean() > 0.95 * car_flat.mean()


def test_local_road_crosses_on_the_bridge_deck(probes):
    x, y, z, _, slope = probes["local"].T
    deck = np.abs(y) < 20.0
    assert deck.sum() > 10
    np.testing.assert_allclose(z[deck], 32.0, atol=1e-6)
    np.testing.assert_allclose(x, 4750.0 + 1.8, atol=1e-6)  # right-hand lane of the two-way local road
    climb = (y > -185) & (y < -95)  # tangent 5 % between the vertical curves
    np.testing.assert_allclose(slope[climb], math.degrees(math.atan(0.05)), atol=1e-3)


@pytest.mark.parametrize("scenario", list(Scenario), ids=lambda s: s.value)
def test_scenario_config_runs_60_s_with_continuous_lane_changes(scenario):
    last: dict[str, tuple[float, int]] = {}
    stats = {"jumps": 0.0, "lane_changes": 0, "collisions": 0, "departed": 0, "types": set()}

    def watch():
        stats["collisions"] += libsumo.simulation.getCollidingVehiclesNumber()
        for v in libsumo.simulation.getDepartedIDList():
            stats["departed"] += 1
            stats["types"].add(libsumo.vehicle.getTypeID(v))
        for v in libsumo.vehicle.getIDList():
            if libsumo.vehicle.getRoadID(v) not in STRAIGHT:
                last.pop(v, None)
                continue
            y, lane = libsumo.vehicle.getPosition(v)[1], libsumo.vehicle.getLaneIndex(v)
            if v in last:
                stats["jumps"] = max(stats["jumps"], abs(y - last[v][0]))
                stats["lane_changes"] += lane != last[v][1] and libsumo.vehicle.getRoadID(v) == last[v][2]
            last[v] = (y, lane, libsumo.vehicle.getRoadID(v))

    libsumo.start(["sumo", "-c", str(scenario_config(scenario)), "--no-warnings", "true"])
    try:
        assert libsumo.simulation.getDeltaT() == pytest.approx(0.1)
        for _ in range(600):
            libsumo.simulationStep()
            watch()
        assert libsumo.simulation.getTime() == pytest.approx(60.0)
    finally:
        libsumo.close()
    # cars are drawn from the calibrated population (car_0, car_1, ...), trucks keep their one type
    assert stats["departed"] > 60 and {t.split("_")[0] for t in stats["types"]} >= {"car", "truck"}
    assert stats["collisions"] == 0
    assert stats["lane_changes"] > 0
    # a 3.6 m lane change spread over 3 s moves at most ~0.12 m per 0.1 s step (default SUMO: 3.6 m at once)
    assert 0.0 < stats["jumps"] < 0.5


def _snapshot(seed: str | None) -> list[tuple[str, float]]:
    out: list[tuple[str, float]] = []
    extra = ["--seed", seed] if seed else []
    libsumo.start(["sumo", "-c", str(scenario_config("free")), "--no-warnings", "true", *extra])
    try:
        for _ in range(300):
            libsumo.simulationStep()
        out = sorted((v, libsumo.vehicle.getLanePosition(v)) for v in libsumo.vehicle.getIDList())
    finally:
        libsumo.close()
    return out


def test_runs_are_reproducible_and_the_seed_matters():
    first, again, other = _snapshot(None), _snapshot(None), _snapshot("7")
    assert len(first) > 20 and first == again
    assert first != other
