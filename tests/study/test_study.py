"""sumo-ai2 study: a grid of real SUMO runs on real Dask workers, resumable, with tables that match each run."""

from __future__ import annotations

import json

import numpy as np
import pandas as pd
import pytest

from sumo_ai2.cli import main
from sumo_ai2.study.plan import load_study

STUDY = """
[study]
name = "tiny"
scenario = "free"
seeds = [SEEDS]
workers = 2

[set]
"scenario.duration_s" = 5
"analysis.warmup_s" = 60

[grid]
"scenario.scale" = [1.0, 0.5]
"""


def write_study(folder, seeds="1", extra=""):
    path = folder / "study_tiny.toml"
    path.write_text(STUDY.replace("SEEDS", seeds) + extra)
    return path


@pytest.fixture(scope="module")
def tiny(tmp_path_factory):
    folder = tmp_path_factory.mktemp("study")
    out = folder / "out"
    assert main(["study", str(write_study(folder)), "--out", str(out), "--no-progress"]) == 0
    return folder, out


def test_runs_match_their_folders(tiny):
    _, out = tiny
    runs = pd.read_parquet(out / "study_runs.parquet")
    assert list(runs["scenario.scale"]) == [1.0, 0.5] and list(runs["point"]) == [0, 1]
    for _, row in runs.iterrows():
        folder = out / "runs" / row["run_id"]
        summary = json.loads((folder / "summary.json").read_text())
        assert summary["complete"] and summary["seed"] == 1 and summary["extra"]["scale"] == row["scenario.scale"]
        assert (row["vehicles"], row["conflicts"]) == (summary["vehicles"], summary["conflicts"])
        net = pd.read_parquet(folder / "network.parquet")
        hours = net["vehicle_seconds"].sum() / 3600
        assert row["vehicle_hours"] == pytest.approx(hours)
        assert row["conflicts_per_veh_h"] == pytest.approx(net["conflicts"].sum() / hours)
    full, half = runs["vehicles"]
    assert 0.3 * full < half < 0.7 * full  # SUMO's --scale 0.5 keeps about half of the vehicles
    points = pd.read_csv(out / "study_points.csv")
    assert list(points["runs"]) == [1, 1] and np.isnan(points["p_vs_base"]).all()  # one seed: no test


def test_a_second_call_runs_nothing(tiny, capsys):
    folder, out = tiny
    before = {p: p.stat().st_mtime_ns for p in (out / "runs").glob("*/summary.json")}
    assert main(["study", str(folder / "study_tiny.toml"), "--out", str(out), "--no-progress"]) == 0
    assert "0 run now, 2 earlier, 0 failed" in capsys.readouterr().err
    assert {p: p.stat().st_mtime_ns for p in (out / "runs").glob("*/summary.json")} == before


def test_more_seeds_keep_the_finished_runs(tmp_path, tiny):
    folder, _ = tiny
    first = load_study(folder / "study_tiny.toml")
    more = load_study(write_study(tmp_path, seeds="1, 2"))
    assert len(more.runs) == 4 and {r.run_id for r in first.runs} <= {r.run_id for r in more.runs}


def test_a_failed_run_is_reported_and_the_study_exits_1(tmp_path, capsys):
    path = write_study(tmp_path, extra='"analysis.checkpoint" = ["highway", "/no/such/model.pt"]\n')
    out = tmp_path / "out"
    assert main(["study", str(path), "--out", str(out), "--no-progress"]) == 1
    err = capsys.readouterr().err
    bad = [r for r in load_study(path).runs if "model.pt" in " ".join(r.overrides)]
    assert f"{bad[0].run_id} failed: sumo-ai2 run: error:" in err and "model.pt" in err
    assert len(pd.read_parquet(out / "study_runs.parquet")) == 2  # the two good runs are in the table


def test_bad_key_is_one_line_before_any_run(tmp_path, capsys):
    path = write_study(tmp_path, extra='"analysis.no_such_key" = [1, 2]\n')
    assert main(["study", str(path), "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and str(path) in err and "no_such_key" in err
    assert not (tmp_path / "out").exists()


def test_an_incomplete_run_runs_again(tiny, capsys):
    folder, out = tiny
    first = sorted((out / "runs").glob("run-*/summary.json"))[0]
    doc = json.loads(first.read_text())
    first.write_text(json.dumps({**doc, "complete": False}))  # as an interrupted run leaves it
    assert main(["study", str(folder / "study_tiny.toml"), "--out", str(out), "--no-progress"]) == 0
    assert "1 run now, 1 earlier, 0 failed" in capsys.readouterr().err
    assert json.loads(first.read_text())["complete"] is True


@pytest.mark.parametrize("name,damage", [
    ("hfttc.parquet", lambda b: b[: len(b) // 2]),  # a table cut short (its footer lost)
    ("summary.json", lambda b: b[:-7]),  # a summary cut short
    ("conflicts.parquet", lambda b: b"PAR1" + bytes(len(b) - 8) + b"PAR1"),  # a table of zeros
])
def test_a_run_with_a_corrupted_file_runs_again(tiny, capsys, name, damage):
    """A study trusts a finished run only when its files read: a damaged one is run again, not tabled."""
    folder, out = tiny
    victim = sorted((out / "runs").glob("run-*/"))[1]
    path = victim / name
    path.write_bytes(damage(path.read_bytes()))
    assert main(["study", str(folder / "study_tiny.toml"), "--out", str(out), "--no-progress"]) == 0
    assert "1 run now, 1 earlier, 0 failed" in capsys.readouterr().err
    assert json.loads((victim / "summary.json").read_text())["complete"] is True
    pd.read_parquet(victim / "hfttc.parquet")
    pd.read_parquet(victim / "conflicts.parquet")


def test_ctrl_c_stops_the_runs_in_progress_cleanly(tmp_path):
    """SIGINT to the whole process group (a terminal's Ctrl-C): runs stop once, files valid, incomplete."""
    import glob
    import os
    import signal
    import subprocess
    import sys
    import time

    from sumo_ai2.paths import repo_root

    path = write_study(tmp_path).read_text().replace('"scenario.duration_s" = 5', '"scenario.duration_s" = 60')
    (tmp_path / "study_tiny.toml").write_text(path)
    out = tmp_path / "out"
    proc = subprocess.Popen([sys.executable, "-m", "sumo_ai2", "study", str(tmp_path / "study_tiny.toml"), "--out",
                             str(out), "--no-progress"], cwd=repo_root(), start_new_session=True,
                            stderr=subprocess.PIPE, text=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    deadline = time.time() + 240
    while len(glob.glob(str(out / "runs" / "*" / "summary.json"))) < 2 and time.time() < deadline:
        time.sleep(0.5)
    time.sleep(3)  # both runs are analysing now
    os.killpg(proc.pid, signal.SIGINT)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 130, err[-2000:]
    assert "stopping 2 run(s) in progress" in err and "Traceback" not in err
    summaries = [json.loads(p.read_text()) for p in (out / "runs").glob("*/summary.json")]
    assert len(summaries) == 2
    assert all(not s["complete"] and s["extra"]["stopped"] == "interrupted by the user" for s in summaries)
    for folder in (out / "runs").glob("run-*/"):
        pd.read_parquet(folder / "conflicts.parquet")  # valid tables of the part that ran
    assert not list((out / "runs").glob("*.pid"))


def test_crash_table_per_point_is_the_crashes_command_on_its_runs(tiny, tmp_path):
    _, out = tiny
    crashes = pd.read_csv(out / "study_crashes.csv")
    runs = pd.read_parquet(out / "study_runs.parquet")
    assert list(crashes["point"]) == [0, 1] and list(crashes["runs"]) == [1, 1]
    for _, row in crashes.iterrows():
        run_id = runs.loc[runs["point"] == row["point"], "run_id"].iloc[0]
        doc_path = tmp_path / f"crashes_{row['point']}.json"
        assert main(["crashes", str(out / "runs" / run_id), "--seed", str(row["point"]), "--out", str(doc_path)]) == 0
        net = json.loads(doc_path.read_text())["network"]
        assert row["verdict"] == net["verdict"]
        if net["verdict"] == "estimated":
            assert row["crashes_per_million_veh_h"] == pytest.approx(net["crashes_per_million_veh_h"])
        else:
            assert np.isnan(row["crashes_per_million_veh_h"]) and np.isnan(row["ratio_to_base"])
