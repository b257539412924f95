"""A user's urban scenario (routes/urban.sumocfg: a signalised grid with bus stops, off-road parking and
motorcycles, run as a bare .sumocfg): it completes with the defaults chosen for it, and its conflict records
cannot contradict themselves."""

import json

import numpy as np
import pandas as pd
import pytest

from sumo_ai2.cli import main
from sumo_ai2.paths import repo_root


@pytest.fixture(scope="module")
def urban(tmp_path_factory):
    out = tmp_path_factory.mktemp("urban") / "run"
    assert main(["run", "--no-progress", "--scenario", str(repo_root() / "routes" / "urban.sumocfg"), "--duration",
                 "40", "--out", str(out)]) == 0
    return out


def test_the_defaults_for_a_users_configuration_are_chosen_and_said(urban):
    summary = json.loads((urban / "summary.json").read_text())
    assert summary["complete"] and summary["seed"] == 7  # the configuration's own seed
    assert 60.0 <= summary["extra"]["warmup"]["chosen_s"] < 900.0  # chosen from the run, not 0
    domain = summary["extra"]["domain"]
    assert domain["inside"] is False and domain["predictor"] == "physics"
    assert {"bus", "motorcycle", "passenger"} <= set(domain["vehicle_classes"])
    assert any("signalised" in r for r in domain["reasons"])
    drivers = summary["extra"]["drivers"]  # the grid's own types were never calibrated: said plainly
    assert drivers["verdict"] == "not calibrated" and drivers["calibrated_vehicles"] == 0 < drivers["vehicles"]
    assert "conflict counts are relative" in (urban / "report.html").read_text()


def test_conflict_records_cannot_contradict_themselves(urban):
    """Issue 22 item 5, over every conflict record of the run: an HF-TTC of 0 under a behaviour comes with a
    positive P(conflict); lane TTC, DRAC, PET and 2-D TTC are finite and non-negative where reported; a lane
    TTC of 0 (bumpers touching along the lane) comes with no DRAC (undefined at zero gap, never inf)."""
    c = pd.read_parquet(urban / "conflicts.parquet")
    assert len(c) >= 5
    hf = [k for k in c.columns if k.startswith("min_hfttc_s_")]
    for k in hf:
        zero = c[k].to_numpy(float) == 0.0
        assert (c["max_p_conflict"].to_numpy(float)[zero] > 0).all(), k
        v = c[k].to_numpy(float)
        assert (v[~np.isnan(v)] >= 0).all(), k
    p = c["max_p_conflict"].dropna()
    assert ((p >= 0) & (p <= 1)).all()
    for k in ("TTC", "MaxDRAC", "PET", "TTC2D"):
        v = c[k].to_numpy(float)
        v = v[~np.isnan(v)]
        assert np.isfinite(v).all() and (v >= 0).all(), k
    touching = c["TTC"].to_numpy(float) == 0.0
    assert np.isnan(c["MaxDRAC"].to_numpy(float)[touching]).all()
    assert set(c["criterion"]) <= {"hfttc", "classic", "both"}
