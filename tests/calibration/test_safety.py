"""The safety calibration end to end on the fixture pairs (real SUMO, real Dask workers)."""

from __future__ import annotations

import json
import os
import signal
from pathlib import Path

import numpy as np
import pytest

from sumo_ai2.calibration.population import FAMILIES, draw_drivers
from sumo_ai2.cli import main

ROOT = Path(__file__).resolve().parents[2]
NET = ROOT / "networks" / "calibration" / "calibration.net.xml"
FIXTURE = ROOT / "tests" / "fixtures" / "ngsim_pairs_small.csv"
ARGS = ["--target", "safety", "--data", str(FIXTURE), "--families", "krauss,eidm", "--trials", "4", "--seeds", "1",
        "--validation-seeds", "2", "--vtypes", "3", "--split-frame", "700", "--workers", "1", "--network-check-s", "5"]


@pytest.fixture(scope="module")
def two_runs(tmp_path_factory):
    outs = []
    for name in ("a", "b"):
        out = tmp_path_factory.mktemp(f"safety_{name}")
        assert main(["calibrate", *ARGS, "--out", str(out)]) == 0
        outs.append((out, json.loads((out / "safety.json").read_text())))
    return outs


def test_a_seeded_calibration_is_reproducible(two_runs):
    (out_a, a), (out_b, b) = two_runs
    assert a["family"] == b["family"] and a["hyperparameters"] == b["hyperparameters"]
    assert a["evaluation"] == b["evaluation"]
    assert (out_a / "car_population.add.xml").read_bytes() == (out_b / "car_population.add.xml").read_bytes()


def test_record_holds_every_family_the_split_and_the_targets(two_runs):
    _, rec = two_runs[0]
    assert rec["format"] == "sumo_ai2/safety-calibration/1"
    assert set(rec["families"]) == {"krauss", "eidm"} and rec["family"] in rec["families"]
    assert rec["pairs"]["calibration"] == 2 and rec["pairs"]["validation"] == 1
    chosen = min(rec["families"], key=lambda f: rec["families"][f]["objective_validation"])
    assert rec["family"] == chosen
    for fam in rec["families"].values():
        assert fam["trials"] == 4
    val = rec["evaluation"]["validation"]
    assert set(val) >= {"pairs", "vehicle_hours", "seeds", "real", "simulated", "ks"}
    assert val["seeds"] == 2 and val["pairs"] == 1
    chains = rec["evaluation"]["platoons"]  # the fixture's chain 92 -> 101 -> 113 -> 120: two of 2 followers
    assert (chains["all"]["platoons"], chains["validation"]["platoons"], chains["all"]["followers"]) == (2, 1, 2)
    assert set(rec["targets"]) == {"episodes_ratio", "tet_ratio", "ks_time_gap", "ks_min_ttc",
                                   "rmspe_vs_trajectory", "collisions"}


def test_evaluating_the_record_reproduces_its_own_numbers(two_runs, tmp_path):
    out, rec = two_runs[0]
    for split in ("validation", "all"):
        target = tmp_path / f"{split}.json"
        assert main(["calibrate", "--evaluate", str(out / "safety.json"), "--data", f"ngsim:{FIXTURE}",
                     "--split", split, "--validation-seeds", "2", "--out", str(target)]) == 0
        doc = json.loads(target.read_text())
        for key in ("pairs", "vehicle_hours", "seeds", "real", "simulated", "ks", "cdf"):
            assert doc[key] == rec["evaluation"][split][key], (split, key)
        assert doc["platoons"] == rec["evaluation"]["platoons"][split], split


def test_the_trajectory_record_evaluates_as_one_deterministic_driver(tmp_path):
    target = tmp_path / "traj.json"
    record = ROOT / "routes" / "calibration" / "calibrated.json"
    assert main(["calibrate", "--evaluate", str(record), "--data", str(FIXTURE), "--out", str(target)]) == 0
    doc = json.loads(target.read_text())
    assert doc["seeds"] == 1 and doc["pairs"] == 3 and doc["simulated"]["collisions"] == 0
    assert 0 < doc["simulated"]["rmspe_spacing"] < 1


def test_the_shipped_population_loads_in_sumo_with_its_drawn_parameters(two_runs):
    from sumo_ai2.sim._libsumo import libsumo, sumo_binary
    from lxml import etree

    out, rec = two_runs[0]
    drawn = etree.parse(str(out / "car_population.add.xml")).getroot().find("vTypeDistribution")
    assert drawn.get("id") == "car" and len(drawn) == 3
    ls = libsumo()
    ls.start([str(sumo_binary("sumo")), "-n", str(NET), "-a", str(out / "car_population.add.xml"), "--no-step-log",
              "--no-warnings", "--step-length", "0.1"])
    try:
        for vtype in drawn:
            assert ls.vehicletype.getTau(vtype.get("id")) == pytest.approx(float(vtype.get("tau")), abs=1e-9)
            assert ls.vehicletype.getActionStepLength(vtype.get("id")) == pytest.approx(
                float(vtype.get("actionStepLength")), abs=1e-9)
    finally:
        ls.close()


def test_population_draws_follow_their_distributions():
    fam = FAMILIES["krauss"]
    hyper = {"tau_median_s": 1.4, "tau_log_sd": 0.3, "min_gap_m": 1.0, "action_step_min_s": 0.3,
             "action_step_span_s": 0.6, "accel_mps2": 2.0, "decel_mps2": 4.0, "sigma": 0.2}
    drivers = draw_drivers(fam, hyper, 4000, np.random.default_rng(5))
    tau = np.array([float(dict(d.attributes)["tau"]) for d in drivers])
    steps = np.array([float(dict(d.attributes)["actionStepLength"]) for d in drivers])
    assert np.median(tau) == pytest.approx(1.4, rel=0.03)
    assert np.std(np.log(tau)) == pytest.approx(0.3, rel=0.05)
    # uniform on [0.3, 0.9] in 0.1 s steps, cut at the longest reaction interval (0.6 s): 0.6 takes the rest
    assert set(np.round(steps, 1)) == {0.3, 0.4, 0.5, 0.6}
    assert np.mean(np.round(steps, 1) == 0.6) == pytest.approx(0.5 + 0.5 / 6, abs=0.03)
    with pytest.raises(ValueError, match="missing"):
        draw_drivers(fam, {"tau_median_s": 1.0}, 1, np.random.default_rng(0))


def _search(tmp_path, client, trials, seeds, progress=None):
    from sumo_ai2.calibration.safety import reference
    from sumo_ai2.calibration.search import search_family
    from sumo_ai2.data.pairs import read_pairs

    pairs = read_pairs(FIXTURE)[:2]
    return search_family(client, "krauss", pairs, str(NET), reference(pairs, 0.3), trials=trials, seeds=seeds,
                         seed=0, journal=tmp_path / "j.journal", progress=progress)


def test_trials_survive_a_killed_worker(tmp_path):
    from optuna.trial import TrialState

    from sumo_ai2.cluster import dask_client

    with dask_client(2, None) as client:
        pids = set(client.run(os.getpid).values())
        victim = sorted(pids)[0]
        killed = []

        def kill_after_the_first_trial(_):  # both workers are busy with a trial by then
            if not killed:
                os.kill(victim, signal.SIGKILL)
                killed.append(victim)

        study = _search(tmp_path, client, trials=8, seeds=6, progress=kill_after_the_first_trial)
        after = set(client.run(os.getpid).values())
    assert victim not in after  # it was killed (and the nanny started another)
    states = [t.state for t in study.get_trials(deepcopy=False)]
    assert states.count(TrialState.COMPLETE) == 8 and TrialState.FAIL not in states


def test_a_stopped_calibration_resumes_and_asks_its_unfinished_candidate_again(tmp_path):
    from optuna.trial import TrialState

    from sumo_ai2.calibration.search import open_study
    from sumo_ai2.cluster import dask_client

    stopped = open_study(tmp_path / "j.journal", "krauss", 0, 2)
    left = stopped.ask()
    params = {n: left.suggest_float(n, lo, hi) for n, (lo, hi) in FAMILIES["krauss"].bounds.items()}
    (tmp_path / "j.journal.lock").touch()  # as a killed calibration leaves it
    with dask_client(1, None) as client:
        study = _search(tmp_path, client, trials=2, seeds=1)
    trials = study.get_trials(deepcopy=False)
    assert trials[0].state == TrialState.FAIL
    done = [t for t in trials if t.state == TrialState.COMPLETE]
    assert len(done) == 2 and done[0].params == params


def test_bad_records_and_data_are_one_line_exit_2(tmp_path, capsys):
    other = tmp_path / "other.json"
    other.write_text(json.dumps({"format": "something/else"}))
    assert main(["calibrate", "--evaluate", str(other), "--data", str(FIXTURE), "--out", str(tmp_path / "e.json")]) == 2
    assert "other.json" in capsys.readouterr().err
    assert main(["calibrate", "--evaluate", str(other), "--data", f"vissim:{FIXTURE}",
                 "--out", str(tmp_path / "e.json")]) == 2
    assert "'vissim' is not one of them" in capsys.readouterr().err
    assert main(["calibrate", "--evaluate", str(other), "--data", f"highd:{FIXTURE}",
                 "--out", str(tmp_path / "e.json")]) == 2  # an NGSIM file named as HighD
    assert "tracksMeta" in capsys.readouterr().err
    garbage = tmp_path / "garbage.csv"
    garbage.write_text("not,a\nngsim,file\n")
    assert main(["calibrate", *ARGS, "--data", str(garbage), "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "garbage.csv" in err[0]
    assert main(["calibrate", *ARGS, "--families", "krauss,vissim", "--out", str(tmp_path / "o")]) == 2
    assert "vissim" in capsys.readouterr().err
    assert not (tmp_path / "e.json").exists()


@pytest.mark.parametrize("option, value", [("--guard-ratio", "0.9"), ("--platoon-followers", "-1")])
def test_out_of_range_options_are_one_line_naming_the_option(option, value, tmp_path, capsys):
    assert main(["calibrate", *ARGS, option, value, "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and option in err[0] and value in err[0]
    assert not (tmp_path / "o").exists()
