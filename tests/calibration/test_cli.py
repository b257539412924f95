"""``sumo-ai2 calibrate`` end to end on the fixture, its files, and its errors."""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

import pytest
from lxml import etree

from sumo_ai2.cli import main
from sumo_ai2.sim._libsumo import libsumo, sumo_binary
from sumo_ai2.calibration.trajectory import VTYPE_ID
from sumo_ai2.sim.replay import track_network

ROOT = Path(__file__).resolve().parents[2]
NET = ROOT / "networks" / "calibration" / "calibration.net.xml"
FIXTURE = ROOT / "tests" / "fixtures" / "ngsim_pairs_small.csv"
ARGS = ["--maxiter", "2", "--popsize", "2", "--split-frame", "700"]


@pytest.fixture(scope="module")
def outputs(tmp_path_factory):
    out = tmp_path_factory.mktemp("calib")
    assert main(["calibrate", "--data", str(FIXTURE), "--out", str(out), *ARGS]) == 0
    return out, json.loads((out / "calibrated.json").read_text())


def test_json_records_data_split_and_both_fits(outputs):
    _, report = outputs
    assert report["data"] == {"file": FIXTURE.name, "sha256": hashlib.sha256(FIXTURE.read_bytes()).hexdigest()}
    assert report["pairs"]["calibration"] == 2 and report["pairs"]["validation"] == 1
    for subset, n in (("calibration", 2), ("validation", 1)):
        for label in ("calibrated", "sumo_defaults"):
            assert report["goodness_of_fit"][subset][label]["n_pairs"] == n
    assert report["sumo_defaults"] == {"accel_mps2": 2.6, "decel_mps2": 4.5, "tau_s": 1.0, "min_gap_m": 2.5}
    assert report["optimiser"]["n_evaluations"] == (2 + 1) * 2 * 4


def test_vtype_file_loads_in_sumo_with_the_json_parameters(outputs):
    out, report = outputs
    ls = libsumo()
    ls.start([str(sumo_binary("sumo")), "-n", str(NET), "-a", str(out / "car_following.add.xml"),
              "--no-step-log", "--no-warnings"])
    try:
        p = report["parameters"]
        assert ls.vehicletype.getAccel(VTYPE_ID) == pytest.approx(p["accel_mps2"], abs=1e-9)
        assert ls.vehicletype.getDecel(VTYPE_ID) == pytest.approx(p["decel_mps2"], abs=1e-9)
        assert ls.vehicletype.getApparentDecel(VTYPE_ID) == pytest.approx(p["decel_mps2"], abs=1e-9)
        assert ls.vehicletype.getTau(VTYPE_ID) == pytest.approx(p["tau_s"], abs=1e-9)
        assert ls.vehicletype.getMinGap(VTYPE_ID) == pytest.approx(p["min_gap_m"], abs=1e-9)
        assert ls.vehicletype.getImperfection(VTYPE_ID) == 0.0
    finally:
        ls.close()
    vtype = etree.parse(str(out / "car_following.add.xml")).getroot().find("vType")
    assert vtype.get("carFollowModel") == "KraussPS"
    assert {k: v for k, v in vtype.attrib.items() if k not in ("id", "vClass")} == report["sumo_attributes"]


def test_bad_path_exits_2_naming_the_file(tmp_path, capsys):
    assert main(["calibrate", "--data", str(tmp_path / "missing.csv"), "--out", str(tmp_path)]) == 2
    assert "missing.csv" in capsys.readouterr().err


def test_wrong_columns_exit_2_and_leave_good_outputs_alone(outputs, tmp_path, capsys):
    out, _ = outputs
    before = (out / "calibrated.json").read_bytes()
    bad = tmp_path / "wrong.csv"
    bad.write_text("Vehicle_ID,Frame_ID,Local_X\n1,1,1.0\n")
    assert main(["calibrate", "--data", str(bad), "--out", str(out), *ARGS]) == 2
    err = capsys.readouterr().err
    assert "wrong.csv" in err and "'Local_Y'" in err
    assert (out / "calibrated.json").read_bytes() == before


def test_track_network_builds_parallel_flat_single_lane_tracks(tmp_path):
    net = track_network(tmp_path, n_tracks=2)
    root = etree.parse(str(net)).getroot()
    lanes = {e.get("id"): e.findall("lane") for e in root.iter("edge") if not e.get("function")}
    assert sorted(lanes) == ["track0", "track1"]
    for edge_lanes in lanes.values():
        assert len(edge_lanes) == 1
        assert float(edge_lanes[0].get("length")) == pytest.approx(3000.0)
        assert float(edge_lanes[0].get("speed")) == pytest.approx(29.06)
    assert (tmp_path / "calibration.nod.xml").is_file() and (tmp_path / "calibration.edg.xml").is_file()
