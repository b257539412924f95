"""sumo-ai2 crashes on the shared real incident run (no new simulation): the issue's JSON shape, its encounter
count and exposure from the run's own tables, and a verdict or a number in every area (issue 36)."""

import gzip
import json

import numpy as np
import pandas as pd
import pytest

from lxml import etree

from sumo_ai2.cli import main

NULLABLE = ("threshold", "p_crash_per_encounter", "crashes_per_million_veh_h", "ci95")


def _pairs(a, b):
    a, b = a.astype(str).to_numpy(), b.astype(str).to_numpy()
    return set(zip(np.minimum(a, b), np.maximum(a, b)))


@pytest.mark.parametrize("flags", [["--measure", "hfttc"], ["--measure", "hfttc", "--modes", "most-probable"],
                                   ["--measure", "ttc", "--method", "block"]])
def test_crashes_on_a_real_run(incident_run, tmp_path, flags):
    out = tmp_path / "crashes.json"
    assert main(["crashes", str(incident_run), *flags, "--by", "edge", "--bootstrap", "40", "--out", str(out)]) == 0
    doc = json.loads(out.read_text())
    assert set(doc) == {"measure", "method", "runs", "vehicle_hours", "network", "edges", "vehicle_km",
                        "reference"} and doc["runs"] == 1
    net = pd.read_parquet(incident_run / "network.parquet")
    assert doc["vehicle_hours"] == pytest.approx(net["vehicle_seconds"].sum() / 3600)
    hf = pd.read_parquet(incident_run / "hfttc.parquet", columns=["host", "ambient"])
    conf = pd.read_parquet(incident_run / "conflicts.parquet")
    assert doc["network"]["encounters"] == len(_pairs(hf["host"], hf["ambient"]) | _pairs(conf["ego"], conf["foe"]))
    assert sum(e["encounters"] for e in doc["edges"].values()) == len(_pairs(conf["ego"], conf["foe"]))
    for est in [doc["network"], *doc["edges"].values()]:
        assert est["verdict"] in ("estimated", "too few extremes", "shape out of range")
        if est["verdict"] == "estimated":
            assert est["p_crash_per_encounter"] >= 0 and est["crashes_per_million_veh_h"] >= 0
        else:
            assert all(est[k] is None for k in NULLABLE)


def test_distance_travelled_matches_sumos_fcd_output(incident_run, incident_settings):
    """network.parquet's distance (hosts' speed x 0.5 s per analysis step) against SUMO's own fcd-output: the
    speeds of the vehicles on the host edge (``eb_in``) at the analysis times. Hosts skip a vehicle's first
    0.5 s and parked vehicles, so the totals agree to a few percent, not exactly."""
    net = pd.read_parquet(incident_run / "network.parquet")
    warmup_s = incident_settings[1]
    times = np.arange(warmup_s, warmup_s + 25.0, 0.5)
    metres = 0.0
    with gzip.open(incident_run / "fcd.xml.gz") as f:
        for _, step in etree.iterparse(f, tag="timestep"):
            t = float(step.get("time"))
            if np.isclose(times, t).any():
                metres += sum(float(v.get("speed")) * 0.5 for v in step.iter("vehicle")
                              if v.get("lane", "").rsplit("_", 1)[0] == "eb_in")
            step.clear()
    assert net["vehicle_metres"].sum() == pytest.approx(metres, rel=0.03)
