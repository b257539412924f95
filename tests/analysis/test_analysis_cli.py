"""`sumo-ai2 run` as a user meets it: a user's own flat network, and Ctrl-C in the middle of a run."""

import json
import os
import signal
import subprocess
import sys
import time

import pandas as pd
import pytest
from lxml import etree

from sumo_ai2.paths import repo_root
from sumo_ai2.sim.synthetic import build_road, write_dense_routes


def test_a_users_own_sumocfg_without_elevation(tmp_path):
    net = build_road(tmp_path / "net", [(1500.0, 0.0)], lanes=2)
    routes = write_dense_routes(tmp_path / "net" / "r.rou.xml", ["e0"], 30, 2, 1500.0, speed_mps=20.0)
    cfg = tmp_path / "net" / "mine.sumocfg"
    cfg.write_text(f'<configuration><input><net-file value="{net.name}"/><route-files value="{routes.name}"/>'
                   '</input><time><step-length value="1.0"/></time></configuration>')
    out = tmp_path / "run"
    proc = subprocess.run([sys.executable, "-m", "sumo_ai2", "run", "--no-progress", "--scenario", str(cfg),
                           "--duration", "10", "--out", str(out), "--set", "warmup_s=0"],  # 30 cars, all in at once
                          capture_output=True, text=True, cwd=repo_root())
    assert proc.returncode == 0, proc.stderr[-2000:]
    summary = json.loads((out / "summary.json").read_text())
    assert summary["complete"] is True and summary["scenario"] == "mine" and summary["vehicles"] == 30
    assert summary["analysis_steps"] == 20  # 10 s at the default 0.5 s, although the .sumocfg says 1 s steps
    assert "report: " in proc.stdout and str(out / "report.html") in proc.stdout


def test_ctrl_c_leaves_valid_files_marked_incomplete(tmp_path):
    out = tmp_path / "run"
    proc = subprocess.Popen([sys.executable, "-m", "sumo_ai2", "run", "--no-progress", "--scenario", "free",
                             "--duration", "600", "--set", "warmup_s=30", "--out", str(out)],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=repo_root())
    deadline = time.time() + 120
    while time.time() < deadline and not list(out.glob(".hfttc.parquet*")):
        time.sleep(0.2)
    time.sleep(4.0)  # a few analysis steps
    proc.send_signal(signal.SIGINT)
    stdout, stderr = proc.communicate(timeout=120)
    assert proc.returncode == 130, stderr[-2000:]
    summary = json.loads((out / "summary.json").read_text())
    assert summary["complete"] is False and "interrupted" in summary["extra"]["stopped"]
    assert 0 < summary["simulated_s"] < 630 and summary["analysis_steps"] > 0
    etree.parse(str(out / "ssm.xml"))  # well-formed
    assert len(pd.read_parquet(out / "hfttc.parquet").columns) == 8
    pd.read_parquet(out / "conflicts.parquet")
    assert (out / "report.html").stat().st_size > 0
    assert not list(out.glob(".*.tmp"))


def test_stop_request_defers_the_first_ctrl_c_only():
    from sumo_ai2.interrupt import StopRequest

    before = signal.getsignal(signal.SIGINT)
    with StopRequest() as stop:
        os.kill(os.getpid(), signal.SIGINT)
        time.sleep(0.05)  # the handler runs in the main thread between bytecodes
        assert stop.requested
        with pytest.raises(KeyboardInterrupt):
            stop.check()
        with pytest.raises(KeyboardInterrupt):  # the second Ctrl-C interrupts at once
            os.kill(os.getpid(), signal.SIGINT)
            time.sleep(0.05)
    assert signal.getsignal(signal.SIGINT) is before
