"""``sumo-ai2 run --gui`` end to end in a real sumo-gui (under Xvfb): the picture, the same answers, a clean stop."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from PIL import Image

from sumo_ai2.cli import main
from sumo_ai2.sim.gui import RISK_COLOURS

INCIDENT = ["run", "--scenario", "incident", "--set", "warmup_s=244", "--no-progress"]  # the car stops at 240 s


@pytest.fixture(scope="module")
def gui_run(tmp_path_factory, display):
    out = tmp_path_factory.mktemp("gui")
    shot = out / "view.png"
    assert main([*INCIDENT, "--duration", "5", "--gui", "--gui-screenshot", str(shot), "--out", str(out / "run")]) == 0
    return out / "run", shot


def test_the_stopped_cars_followers_carry_the_conflict_colours(gui_run):
    run, shot = gui_run
    shown = json.loads(shot.with_suffix(".view.json").read_text())
    conflicts = pd.read_parquet(run / "conflicts.parquet")
    behind_incident = set(conflicts.loc[conflicts["foe"] == "incident", "ego"]) | set(
        conflicts.loc[conflicts["ego"] == "incident", "foe"])
    risky = {v: d for v, d in shown["vehicles"].items() if d["class"] >= 3}  # P(conflict) >= 0.5, in conflict
    assert risky and set(risky) & behind_incident  # followers of the stopped car are among them
    image = np.asarray(Image.open(shot).convert("RGB"), dtype=np.int16)
    h, w, _ = image.shape
    (x0, y0), (x1, y1) = shown["boundary"]
    for vid, d in risky.items():  # SUMO's position is the front bumper: the body is within 5 m behind it
        px, py = (d["x_m"] - x0) / (x1 - x0) * (w - 1), (y1 - d["y_m"]) / (y1 - y0) * (h - 1)
        r = int(np.ceil(5.0 / (x1 - x0) * w))
        patch = image[max(0, int(py) - r):int(py) + r + 1, max(0, int(px) - r):int(px) + r + 1].reshape(-1, 3)
        colour = np.array(RISK_COLOURS[d["class"]][:3])
        assert (np.abs(patch - colour).max(axis=1) <= 30).any(), vid


def test_outputs_equal_the_run_without_the_gui(gui_run, tmp_path):
    run, _ = gui_run
    assert main([*INCIDENT, "--duration", "5", "--out", str(tmp_path / "plain")]) == 0
    for name in ("conflicts.parquet", "hfttc.parquet", "network.parquet"):
        pd.testing.assert_frame_equal(pd.read_parquet(run / name), pd.read_parquet(tmp_path / "plain" / name))
    assert json.loads((run / "summary.json").read_text())["complete"] is True


def _children_named(pid: int, name: str) -> list[int]:
    found = subprocess.run(["pgrep", "-P", str(pid), "-f", name], capture_output=True, text=True).stdout.split()
    return [int(p) for p in found]


def test_closing_the_window_mid_run_leaves_valid_files(tmp_path, display):
    out, shots = tmp_path / "closed", tmp_path / "shots"
    proc = subprocess.Popen([sys.executable, "-m", "sumo_ai2.cli", *INCIDENT, "--duration", "60", "--gui",
                             "--gui-screenshot", str(shots / "end.png"), "--gui-screenshot-every", "1",
                             "--out", str(out)], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            env={**os.environ, "DISPLAY": display})
    deadline = time.monotonic() + 300
    while time.monotonic() < deadline and proc.poll() is None:  # until the analysed window's first screenshot
        if len(list(shots.glob("end_*s.png"))) >= 2:
            break
        time.sleep(0.2)
    assert sorted(p.name for p in shots.glob("end_*s.png"))[:2] == ["end_244.0s.png", "end_245.0s.png"]
    gui = _children_named(proc.pid, "sumo-gui")
    assert proc.poll() is None and gui, proc.stderr.read() if proc.poll() is not None else "no sumo-gui child"
    os.kill(gui[0], signal.SIGTERM)  # what closing the window does to the connection: sumo-gui is gone
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 130, err
    summary = json.loads((out / "summary.json").read_text())
    assert summary["complete"] is False
    pd.read_parquet(out / "conflicts.parquet")
    pd.read_parquet(out / "hfttc.parquet")
    from lxml import etree

    assert etree.parse(str(out / "ssm.xml")).getroot().tag == "SSMLog"
    assert "Traceback" not in err
