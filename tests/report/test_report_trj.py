"""SSAM .trj: frames of a real SUMO run written and read back field by field, both byte orders, overpass z."""

import csv
import math

import numpy as np
import pytest

from sumo_ai2.analysis.scenario import load_scenario
from sumo_ai2.errors import UserError
from sumo_ai2.report.trj import TrjWriter, read_trj
from sumo_ai2.sim.session import SumoSession
from sumo_ai2.sim.state import FramePuller


@pytest.fixture(scope="module")
def frames():
    """30 steps of the free-flow scenario after 90 s: freeway traffic and the local road on the overpass."""
    sc = load_scenario("free")
    out = []
    with SumoSession(sumocfg=sc.sumocfg, seed=3) as s:
        pull = FramePuller()
        for k in range(930):
            s.step()
            if k >= 900:
                out.append(pull())
    assert any(e.startswith("loc_") for f in out for e in f.edge_id)
    return out


@pytest.mark.parametrize("order,version", [("little", 3.0), ("big", 3.0), ("little", 1.04)])
def test_written_frames_read_back_field_by_field(frames, tmp_path, order, version):
    path = tmp_path / "t.trj"
    with TrjWriter(path, (-10.5, -80.2, 5010.0, 80.0), version=version, byte_order=order) as w:
        for f in frames:
            w.write(f)
    data = path.read_bytes()
    assert data[:2] == (b"\x00L" if order == "little" else b"\x00B")
    z = version == 3.0
    header = 7 if z else 6
    vehicle_size = 1 + 4 + 4 + 1 + 8 * 4 + (8 if z else 0)  # 50 bytes with z, 42 without
    n = sum(len(f) for f in frames)
    assert len(data) == header + 22 + 5 * len(frames) + n * vehicle_size  # no padding, no length fields
    trj = read_trj(path)
    assert (trj.byte_order, trj.with_z, trj.units, trj.scale) == (order, z, 1, 1.0)
    assert trj.version == pytest.approx(version) and trj.bounds == (-11, -81, 5010, 80)
    ids = {r["sumo_id"]: int(r["trj_id"]) for r in csv.DictReader(open(str(path) + ".ids.csv"))
           if r["kind"] == "vehicle"}
    links = {r["sumo_id"]: int(r["trj_id"]) for r in csv.DictReader(open(str(path) + ".ids.csv"))
             if r["kind"] == "link"}
    assert min(links.values()) == 1 and min(ids.values()) == 1  # SSAM reads 0 as unknown
    decks = 0
    for f, t, rec in zip(frames, trj.times_s, trj.vehicles):
        assert t == np.float32(f.time_s) and len(rec) == len(f)
        np.testing.assert_array_equal(rec["id"], [ids[v] for v in f.ids])
        np.testing.assert_array_equal(rec["link"], [links[e] for e in f.edge_id])
        np.testing.assert_array_equal(rec["lane"], f.lane_index + 1)
        u = np.column_stack([np.cos(f.heading_rad), np.sin(f.heading_rad)])
        front = f.xyz_m[:, :2] + 0.5 * f.length_m[:, None] * u
        rear = f.xyz_m[:, :2] - 0.5 * f.length_m[:, None] * u
        np.testing.assert_allclose(np.column_stack([rec["front_x"], rec["front_y"]]), front, atol=1e-3)
        np.testing.assert_allclose(np.column_stack([rec["rear_x"], rec["rear_y"]]), rear, atol=1e-3)
        np.testing.assert_allclose(rec["length"], f.length_m, rtol=1e-6)
        np.testing.assert_allclose(rec["width"], f.width_m, rtol=1e-6)
        np.testing.assert_allclose(rec["speed"], f.speed_mps, rtol=1e-6, atol=1e-6)
        np.testing.assert_allclose(rec["accel"], f.accel_mps2, rtol=1e-6, atol=1e-6)
        if z:
            np.testing.assert_allclose(rec["front_z"], f.xyz_m[:, 2], atol=1e-4)
            np.testing.assert_allclose(rec["rear_z"], f.xyz_m[:, 2] - f.length_m * np.sin(f.slope_rad), atol=1e-4)
            local = np.array([e.startswith("loc_") and abs(y) < 40 for e, y in zip(f.edge_id, f.xyz_m[:, 1])])
            freeway_near = np.array([not e.startswith("loc_") and abs(x - 4750.0) < 60 for e, x in
                                     zip(f.edge_id, f.xyz_m[:, 0])])
            if local.any() and freeway_near.any():  # the deck is 8 m above the freeway it crosses
                decks += 1
                assert rec["front_z"][local].min() - rec["front_z"][freeway_near].max() > 5.0


    assert decks > 0 or not z


def test_a_truncated_or_foreign_file_is_a_clear_error(tmp_path, frames):
    path = tmp_path / "t.trj"
    with TrjWriter(path, (0, 0, 10, 10)) as w:
        w.write(frames[0])
    cut = tmp_path / "cut.trj"
    cut.write_bytes(path.read_bytes()[:-7])
    with pytest.raises(UserError, match=r"cut.trj: not a valid SSAM .trj file: truncated"):
        read_trj(cut)
    other = tmp_path / "x.trj"
    other.write_bytes(b"<?xml version='1.0'?>")
    with pytest.raises(UserError, match="no FORMAT record"):
        read_trj(other)
    assert math.isfinite(read_trj(path).times_s[0])


def test_export_trj_of_an_fcd_output_matches_the_live_frames(tmp_path):
    """The same run's fcd-output (SUMO's own writer, 2-decimal text) converted by `sumo-ai2 export-trj` and the
    live libsumo frames written directly give the same records within the fcd-output's rounding."""
    from sumo_ai2.cli import main

    sc = load_scenario("free")
    fcd = tmp_path / "fcd.xml.gz"
    live = []
    with SumoSession(sumocfg=sc.sumocfg, seed=3, extra_args=("--fcd-output", str(fcd),
                                                            "--fcd-output.acceleration", "true",
                                                            "--device.fcd.begin", "90")) as s:
        pull = FramePuller()
        for k in range(920):
            s.step()
            if k >= 900:
                live.append(pull())
    out = tmp_path / "fcd.trj"
    assert main(["export-trj", str(fcd), "--out", str(out), "--sumocfg", str(sc.sumocfg)]) == 0
    trj = read_trj(out)
    by_time = dict(zip(np.round(trj.times_s.astype(float), 1), trj.vehicles))
    ids = {r["sumo_id"]: int(r["trj_id"]) for r in csv.DictReader(open(str(out) + ".ids.csv"))
           if r["kind"] == "vehicle"}
    back = {v: k for k, v in ids.items()}
    checked = 0
    for f in live:
        rec = by_time[round(f.time_s, 1)]
        order = [f.ids.index(back[int(i)]) for i in rec["id"]]
        assert sorted(order) == list(range(len(f)))
        u = np.column_stack([np.cos(f.heading_rad), np.sin(f.heading_rad)])[order]
        front = f.xyz_m[order, :2] + 0.5 * f.length_m[order, None] * u
        np.testing.assert_allclose(np.column_stack([rec["front_x"], rec["front_y"]]), front, atol=0.02)
        np.testing.assert_allclose(rec["length"], f.length_m[order])  # sizes from the scenario's vTypes
        np.testing.assert_allclose(rec["width"], f.width_m[order])
        np.testing.assert_allclose(rec["speed"], f.speed_mps[order], atol=0.01)
        np.testing.assert_allclose(rec["accel"], f.accel_mps2[order], atol=0.01)
        np.testing.assert_allclose(rec["front_z"], f.xyz_m[order, 2], atol=0.01)
        checked += len(f)
    assert checked > 100


def test_export_trj_bad_input_is_one_line_and_leaves_no_file(tmp_path, capsys):
    from sumo_ai2.cli import main

    bad = tmp_path / "bad.xml"
    bad.write_text('<fcd-export><timestep time="0.00"><vehicle id="a" x="1" y="2" angle="90" speed="1"/>'
                   '</timestep><timestep time="0.10"><vehicle id="a" x="oops"/></timestep></fcd-export>')
    out = tmp_path / "bad.trj"
    assert main(["export-trj", str(bad), "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "bad.xml: line 1: not an fcd-output timestep" in err[0]
    assert not out.exists() and not list(tmp_path.glob(".*"))
