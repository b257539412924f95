"""``sumo-ai2 analyze --gui``: a recorded fcd-output shown in a real sumo-gui (Xvfb), the answers unchanged."""

from __future__ import annotations

import gzip
import json

import pandas as pd
import pytest
from lxml import etree

from sumo_ai2.cli import main

SPAN_S = 4.0


@pytest.fixture(scope="module")
def shown_and_plain(incident_run, incident_settings, tmp_path_factory, display):
    settings, warmup_s = incident_settings
    folder = tmp_path_factory.mktemp("analyze_gui")
    common = ["analyze", str(incident_run / "fcd.xml.gz"), "--scenario", "incident", "--begin", str(warmup_s),
              "--end", str(warmup_s + SPAN_S), "--no-progress", *settings]
    shot = folder / "view.png"
    assert main([*common, "--gui", "--gui-screenshot", str(shot), "--out", str(folder / "gui")]) == 0
    assert main([*common, "--out", str(folder / "plain")]) == 0
    return folder / "gui", folder / "plain", shot


def test_the_answers_equal_the_analysis_without_the_gui(shown_and_plain):
    gui, plain, _ = shown_and_plain
    for name in ("conflicts.parquet", "hfttc.parquet", "network.parquet"):
        pd.testing.assert_frame_equal(pd.read_parquet(gui / name), pd.read_parquet(plain / name))


def test_vehicles_stand_where_the_file_recorded_them(shown_and_plain, incident_run):
    _, _, shot = shown_and_plain
    shown = json.loads(shot.with_suffix(".view.json").read_text())
    assert shot.stat().st_size > 0 and shown["vehicles"]
    last = None
    with gzip.open(incident_run / "fcd.xml.gz") as fh:  # the file's own positions (front bumper, SUMO's x, y)
        for _, step in etree.iterparse(fh, tag="timestep"):
            if float(step.get("time")) <= shown["time_s"] + 1e-6:
                last = {v.get("id"): (float(v.get("x")), float(v.get("y"))) for v in step.iter("vehicle")}
            step.clear()
    for vid, d in shown["vehicles"].items():
        assert (d["x_m"], d["y_m"]) == pytest.approx(last[vid], abs=0.05), vid


def test_gui_without_a_network_is_one_line(tmp_path, capsys, display):
    from sumo_ai2.paths import repo_root

    ngsim = repo_root() / "tests" / "fixtures" / "ngsim_i80_3vehicles.csv"
    assert main(["analyze", str(ngsim), "--gui", "--out", str(tmp_path / "o"), "--no-progress"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--gui" in err[0] and "network" in err[0]
