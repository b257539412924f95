"""End to end: `sumo-ai2 run` on real SUMO scenarios with the shipped weights."""

import gzip
import json
import subprocess
import sys

import numpy as np
import pandas as pd
import pytest
import sumolib

from sumo_ai2.cli import main
from sumo_ai2.paths import repo_root

INCIDENT_X_M = 2896.0  # where the scripted incident vehicle stops (routes/incident.rou.xml, stop endPos 2900)


def run_cli(*args) -> int:
    return main(["run", "--no-progress", *args])


def test_outputs_are_complete(incident_run):
    summary = json.loads((incident_run / "summary.json").read_text())
    domain = summary["extra"]["domain"]  # the shipped highway is the shipped model's training domain
    assert domain["inside"] is True and domain["predictor"] == "model" and domain["reasons"] == []
    assert domain["network"]["traffic_lights"] == 0 and domain["network"]["fast_share"] > 0.9
    assert summary["complete"] is True and summary["analysis_steps"] == 50
    rate = summary["extra"]["analysis_rate"]  # the window's 250 frames of 0.1 s: --duration 25
    assert rate["analysed_s"] == pytest.approx(25.0) and 0 < rate["window_wall_s"] < summary["wall_s"]
    assert rate["wall_per_simulated_s"] == pytest.approx(rate["window_wall_s"] / 25.0)
    assert summary["conflicts"] == len(pd.read_parquet(incident_run / "conflicts.parquet"))
    for name in ("ssm.xml", "conflicts.csv", "hfttc.parquet", "network.parquet", "report.html"):
        assert (incident_run / name).stat().st_size > 0
    assert not list(incident_run.glob(".*tmp*"))


def test_incident_yields_a_rear_end_conflict_at_its_place(incident_run):
    c = pd.read_parquet(incident_run / "conflicts.parquet")
    near = c[(c["ConflictType"] == "rear-end") & ((c["ego"] == "incident") | (c["foe"] == "incident"))]
    assert len(near) > 0
    hf = near[[col for col in c.columns if col.startswith("min_hfttc_s_")]].min(axis=1)
    assert (hf < 3.0).any()
    x = near[["FirstX", "LastX"]].to_numpy()
    assert np.all(np.abs(x - INCIDENT_X_M) < 200.0)


def test_compare_reads_a_real_run(incident_run, tmp_path, capsys):
    """`sumo-ai2 compare` of a run with itself: every difference 0, every rate ratio 1 (p = 1)."""
    out = tmp_path / "compare.json"
    assert main(["compare", "--a", str(incident_run), "--b", str(incident_run), "--out", str(out)]) == 0
    doc = json.loads(out.read_text())
    c = pd.read_parquet(incident_run / "conflicts.parquet")
    ttc = doc["measures"]["TTC"]
    assert ttc["n_a"] == int(np.isfinite(c["TTC"]).sum()) > 0 and ttc["difference"] == 0.0
    hours = pd.read_parquet(incident_run / "network.parquet")["vehicle_seconds"].sum() / 3600
    rate = doc["rates"]["conflicts"]
    assert rate["total_a"] == len(c) and rate["rate_a"] == pytest.approx(len(c) / hours)
    assert rate["ratio"] == pytest.approx(1.0) and rate["p"] == pytest.approx(1.0)
    assert "| conflicts |" in capsys.readouterr().out


def test_ssm_xml_reads_like_sumos_own_file(incident_run):
    def read(path):
        rows = []
        for conflict in sumolib.xml.parse(str(path), "conflict"):
            m = conflict.minTTC[0]
            rows.append((conflict.begin, conflict.end, conflict.ego, conflict.foe, m.time, m.position, m.type,
                         m.value, m.speed, conflict.maxDRAC[0].value, conflict.PET[0].value))
        return rows

    ours, sumo = read(incident_run / "ssm.xml"), read(incident_run / "sumo_ssm.xml")
    assert ours and sumo
    for row in ours + sumo:
        float(row[0]), float(row[1])
        assert row[5] == "NA" or len(row[5].split(",")) in (2, 3)


def test_traditional_ttc_agrees_with_sumo_on_following_conflicts(incident_run):
    comparison = json.loads((incident_run / "summary.json").read_text())["extra"]["sumo_ssm_comparison"]
    assert comparison["matched"] >= 1
    assert comparison["median_abs_diff_s"] < 0.05  # the same quantity at the same time
    # both evaluate every 0.1 s step with SUMO's leader: the encounter minima agree as well
    assert comparison["min_matched"] == comparison["our_following_conflicts"] >= 1
    assert comparison["median_abs_min_diff_s"] < 0.01
    assert "Agreement with SUMO" in (incident_run / "report.html").read_text()


def test_same_seed_same_outputs(tmp_path):
    outs = []
    for k in range(2):  # the second run writes ssm.xml.gz
        out = tmp_path / f"r{k}"
        assert run_cli("--scenario", "free", "--out", str(out), "--duration", "5", "--set", "warmup_s=60",
                       "--set", f"gzip_ssm={'true' if k else 'false'}", *([] if k else ["--trj"])) == 0
        outs.append(out)
    for name in ("hfttc.parquet", "conflicts.parquet", "network.parquet"):
        pd.testing.assert_frame_equal(pd.read_parquet(outs[0] / name), pd.read_parquet(outs[1] / name))
    h = pd.read_parquet(outs[0] / "hfttc.parquet")
    assert len(h) > 0
    # write_distributions = "breach" (default): only pairs with a mode that breaches (a finite HF-TTC)
    assert h.groupby(["time_s", "host", "ambient"])["hfttc_s"].apply(lambda v: np.isfinite(v).any()).all()
    assert not (outs[1] / "ssm.xml").exists()
    assert (outs[0] / "ssm.xml").read_bytes() == gzip.decompress((outs[1] / "ssm.xml.gz").read_bytes())
    # --trj: every 0.1 s step of the analysed 5 s as an SSAM 3.0 file with z
    from sumo_ai2.report.trj import read_trj

    trj = read_trj(outs[0] / "trajectories.trj")
    assert trj.version == 3.0 and trj.with_z and len(trj.times_s) == 50
    np.testing.assert_allclose(np.diff(trj.times_s), 0.1, atol=1e-4)
    assert trj.times_s[0] == pytest.approx(60.0, abs=1e-4)
    seen = {int(i) for rec in trj.vehicles for i in rec["id"]}
    assert len(seen) == json.loads((outs[0] / "summary.json").read_text())["vehicles"]
    assert not (outs[1] / "trajectories.trj").exists()


def test_the_overpass_never_conflicts_with_the_freeway(tmp_path):
    out = tmp_path / "over"
    assert run_cli("--scenario", "free", "--out", str(out), "--duration", "30", "--set", "warmup_s=90",
                   "--set", "hosts.edges=['loc_nb', 'loc_sb']", "--set", "radius_m=150",
                   "--set", "ttc_threshold_s=10", "--set", "p_conflict_level=0.0",
                   "--set", "write_distributions='all'") == 0
    h = pd.read_parquet(out / "hfttc.parquet")
    local = ("loc_nb", "loc_sb")
    assert len(h) > 0 and h["host"].str.startswith(local).all()
    # every pair analysed from an overpass host is another local-road vehicle: freeway vehicles are other levels
    assert h["ambient"].str.startswith(local).all()


@pytest.mark.parametrize("args,needle", [
    (["--scenario", "does-not-exist"], "unknown scenario"),
    (["--set", "radius_m=-1"], "radius_m"),
    (["--set", "colour=red"], "unknown key"),
])
def test_bad_input_exits_2_with_one_line_and_no_folder(tmp_path, args, needle):
    out = tmp_path / "never"
    proc = subprocess.run([sys.executable, "-m", "sumo_ai2", "run", "--out", str(out), *args],
                          capture_output=True, text=True, cwd=repo_root())
    assert proc.returncode == 2
    assert needle in proc.stderr and proc.stderr.strip().count("\n") == 0
    assert "Traceback" not in proc.stderr and not out.exists()


def test_corrupt_checkpoint_exits_2_and_leaves_no_folder(tmp_path):
    bad = tmp_path / "bad.pt"
    bad.write_bytes(b"not a checkpoint")
    out = tmp_path / "never"
    proc = subprocess.run([sys.executable, "-m", "sumo_ai2", "run", "--out", str(out), "--set",
                           f'checkpoint="{bad}"'], capture_output=True, text=True, cwd=repo_root())
    assert proc.returncode == 2 and str(bad) in proc.stderr and not out.exists()


def test_the_drivers_say_where_they_come_from(incident_run):
    """Cars are drawn from the safety calibration, the truck and the scripted car are not: counted against
    SUMO's own vehroute-output of the run (every vehicle with its type)."""
    from lxml import etree

    summary = json.loads((incident_run / "summary.json").read_text())
    drivers = summary["extra"]["drivers"]
    with gzip.open(incident_run / "vehroutes.xml.gz") as f:
        types = [v.get("type") for v in etree.parse(f).getroot().iter("vehicle")]
    cars = sum(t.startswith("car_") and t != "car_incident" for t in types)
    assert drivers["vehicles"] == len(types) and drivers["calibrated_vehicles"] == cars > 0
    assert drivers["records"] == {"routes/calibration/safety.json": cars}
    assert set(drivers["uncalibrated_types"]) == {"truck", "car_incident"} and drivers["verdict"] == "partly calibrated"
    page = (incident_run / "report.html").read_text()
    assert "How real the simulated traffic is" in page and "Drivers: partly calibrated" in page
    record = json.loads((repo_root() / "routes" / "calibration" / "safety.json").read_text())
    assert f"KS distances: time gap {record['evaluation']['validation']['ks']['time_gap_s']:.2f}" in page


def test_over_time_bins_are_chosen_from_the_analysed_window(incident_run):
    """25 s analysed after 240 s: time_bin_s 0 (automatic) picks the largest of 1, 2, 5, ... s that gives at least
    6 bins, 2 s here, so network.parquet (the report's "Over time") has 13 bins on the window, none before it."""
    net = pd.read_parquet(incident_run / "network.parquet")
    begins = np.sort(net["t_begin_s"].unique())
    assert ((net["t_end_s"] - net["t_begin_s"]) == 2.0).all()
    assert len(begins) >= 6 and begins[0] >= 240.0 - 2.0 and begins[-1] < 240.0 + 25.0
