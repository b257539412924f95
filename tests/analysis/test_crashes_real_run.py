"""sumo-ai2 crashes on the shared real incident run (no new simulation): the issue's JSON shape, its encounter
count and exposure from the run's own tables, and a verdict or a number in every area (issue 36)."""

import json

import numpy as np
import pandas as pd
import pytest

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
    assert set(doc) == {"measure", "method", "runs", "vehicle_hours", "network", "edges"} and doc["runs"] == 1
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
