"""Path helpers, the build-network command and copying calibrated car-following parameters."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest
from lxml import etree

from sumo_ai2.cli import main
from sumo_ai2.errors import UserError
from sumo_ai2.paths import DEFAULT_SCENARIO, Scenario, networks_dir, repo_root, routes_dir, scenario_config
from sumo_ai2.sim.network import apply_calibration

VTYPES = routes_dir() / "vtypes.add.xml"
#: The shipped vtypes before the safety calibration: one ``<vType id="car">`` (a trajectory fit's target).
SINGLE_CAR = Path(__file__).resolve().parents[1] / "fixtures" / "vtypes_single_car.add.xml"


def test_paths_point_into_the_checkout():
    assert (repo_root() / "sumo_ai2" / "__init__.py").is_file()
    assert networks_dir() == repo_root() / "networks" and routes_dir() == repo_root() / "routes"
    assert scenario_config("capacity") == routes_dir() / "capacity.sumocfg"
    assert DEFAULT_SCENARIO is Scenario.CAPACITY
    with pytest.raises(UserError, match="unknown scenario 'rush' \\(choose one of: free, capacity, incident\\)"):
        scenario_config("rush")


def test_scenario_configs_use_the_conventions():
    for s in Scenario:
        root = etree.parse(str(scenario_config(s))).getroot()
        value = {e.tag: e.get("value") for e in root.iter() if e.get("value") is not None}
        assert value["step-length"] == "0.1" and value["seed"] == "42"
        assert value["lanechange.duration"] == "3" and value["collision.action"] == "warn"
        assert value["net-file"] == "../networks/highway/highway.net.xml"
        assert value["additional-files"] == "vtypes.add.xml" and value["route-files"] == f"{s.value}.rou.xml"


def test_build_network_check_only(capsys):
    assert main(["build-network", "--check-only"]) == 0
    out = capsys.readouterr().out
    assert "highway.net.xml: ok (freeway eb 4996 m, wb 4996 m; max grade 5.00 %" in out
    assert "overpass clearance 8.00 m" in out
    assert main(["build-network", "--name", "nope", "--check-only"]) == 2
    assert "nope/nope.net.xml: built network not found" in capsys.readouterr().err


def _calibration(tmp_path, **params):
    path = tmp_path / "calibrated.json"
    base = {"accel_mps2": 2.5007, "decel_mps2": 5.5326, "tau_s": 1.3282, "min_gap_m": 0.5076}
    path.write_text(json.dumps({"format": "sumo_ai2/calibration/1", "parameters": {**base, **params}}))
    return path


def test_apply_calibration_replaces_only_the_car_following_attributes(tmp_path):
    vtypes = tmp_path / "vtypes.add.xml"
    shutil.copy(SINGLE_CAR, vtypes)
    before = {t.get("id"): dict(t.attrib) for t in etree.parse(str(vtypes)).getroot().iter("vType")}
    new = {"accel_mps2": 2.1, "decel_mps2": 4.9, "tau_s": 1.1, "min_gap_m": 1.5}  # differ from the committed
    written = apply_calibration(_calibration(tmp_path, **new), vtypes)
    assert written == {"accel": 2.1, "decel": 4.9, "tau": 1.1, "minGap": 1.5}
    assert "ONE PLACE for the car's car-following parameters" in vtypes.read_text()  # comments survive
    after = {t.get("id"): dict(t.attrib) for t in etree.parse(str(vtypes)).getroot().iter("vType")}
    assert after["truck"] == before["truck"]
    changed = {k for k in before["car"] if before["car"][k] != after["car"][k]}
    assert changed == {"accel", "decel", "tau", "minGap"}
    assert after["car"]["tau"] == "1.1" and after["car"]["sigma"] == before["car"]["sigma"]


def test_apply_calibration_refuses_bad_input(tmp_path):
    vtypes = tmp_path / "vtypes.add.xml"
    shutil.copy(SINGLE_CAR, vtypes)
    good = vtypes.read_bytes()
    with pytest.raises(UserError, match=r"parameters.tau_s = -1.0 is not a positive number"):
        apply_calibration(_calibration(tmp_path, tau_s=-1.0), vtypes)
    (tmp_path / "bad.json").write_text("{")
    with pytest.raises(UserError, match="bad.json: cannot read JSON"):
        apply_calibration(tmp_path / "bad.json", vtypes)
    (tmp_path / "old.json").write_text(json.dumps({"format": "other", "parameters": {}}))
    with pytest.raises(UserError, match="field 'format' is not 'sumo_ai2/calibration/1'"):
        apply_calibration(tmp_path / "old.json", vtypes)
    with pytest.raises(UserError, match="no <vType id='bus'>"):
        apply_calibration(_calibration(tmp_path), vtypes, vtype_id="bus")
    assert vtypes.read_bytes() == good


def test_apply_calibration_refuses_the_shipped_population_with_a_reason():
    with pytest.raises(UserError, match="calibrated driver population"):
        apply_calibration(routes_dir() / "calibration" / "calibrated.json", VTYPES)
