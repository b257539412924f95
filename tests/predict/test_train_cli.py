"""Training config parsing and a tiny end-to-end ``sumo-ai2 train`` / ``evaluate`` / ``tables`` run on NGSIM."""

import json
from pathlib import Path

import pytest
import torch

from research.__main__ import main as research
from sumo_ai2.cli import main
from sumo_ai2.errors import UserError
from sumo_ai2.predict import checkpoint
from sumo_ai2.predict.model import Interaction
from sumo_ai2.predict.train_config import load_config

TINY_TRAIN = (Path(__file__).resolve().parents[1] / "fixtures" / "tiny_train.toml").read_text()
TOML = """
[data]
kind = "ngsim"
path = "shipped:ngsim-dev"
train_frames = [1000, 1300]
val_frames = [3000, 3150]
[scenes]
stride_frames = 10
""" + TINY_TRAIN


def _write(tmp_path, text=TOML):
    path = tmp_path / "cfg.toml"
    path.write_text(text)
    return path


def test_config_and_overrides(tmp_path):
    cfg = load_config(_write(tmp_path), ["model.interaction=graph", "train.epochs=3", "train.lr=0.01",
                                         "train.host_plan=kinematic"])
    assert cfg.model.interaction is Interaction.GRAPH and cfg.epochs == 3 and cfg.lr == 0.01
    assert cfg.model.n_modes == 2 and cfg.train_frames == (1000, 1300) and cfg.scenes == {"stride_frames": 10}
    assert cfg.host_plan.value == "kinematic"
    cfg = load_config(_write(tmp_path), ["model.pair_history=false", "train.flip_lateral=0.25",
                                         "data.record_sumocfg=\"s.sumocfg\"", "train.average=uniform"])
    assert cfg.model.pair_history is False and cfg.flip_lateral == 0.25 and cfg.average.value == "uniform"
    assert cfg.record_sumocfg == str(tmp_path / "s.sumocfg")  # relative to the TOML file's folder


@pytest.mark.parametrize("override, match", [
    (["train.epochz=3"], "train.epochz"),
    (["model.width=3"], "width"),
    (["train.epochs=many"], "epochs"),
    (["model.interaction=star"], "interaction"),
    (["epochs=3"], "section.key=value"),
    (["model.d_model=wide"], "d_model"),
    (["model.n_modes=2.5"], "whole number"),
    (["model.relative_attention=3"], "true/false"),
    (["model.n_heads=3"], "multiple of n_heads"),
    (["train.neighbour_dropout=1.5"], "neighbour_dropout"),
    (["train.epochs=0"], "epochs"),
    (["train.flip_lateral=2"], "flip_lateral"),
    (["train.ce=yes"], "train.ce"),
    (["model.encoder=lstm"], "encoder"),
    (["model.decoder_basis=60"], "decoder_basis"),
    (["train.average=median"], "average"),
    (["train.select=first"], "select"),
])
def test_bad_config_values_raise_user_error(tmp_path, override, match):
    with pytest.raises(UserError, match=match):
        load_config(_write(tmp_path), override)


def test_missing_and_malformed_config(tmp_path):
    with pytest.raises(UserError, match="file not found"):
        load_config(tmp_path / "nope.toml")
    with pytest.raises(UserError, match="not a valid TOML"):
        load_config(_write(tmp_path, "[data\nkind="))


def test_train_resume_evaluate_tables(tmp_path, capsys):
    cfg = _write(tmp_path)
    assert main(["train", str(cfg), "--no-progress"]) == 0
    last = tmp_path / "run" / "last.pt"
    _m, config, blob = checkpoint.load(last)
    assert blob["epoch"] == 1 and len(config["history"]) == 1 and "optimizer" in blob
    # resuming with more epochs continues from epoch 1
    assert main(["train", str(cfg), "--no-progress", "--set", "train.epochs=2",
                 "--export", str(tmp_path / "tiny.pt")]) == 0
    _m, config, blob = checkpoint.load(last)
    assert blob["epoch"] == 2 and [h["epoch"] for h in config["history"]] == [1, 2]
    out = tmp_path / "metrics.json"
    assert main(["evaluate", "--data", "ngsim:shipped:ngsim-dev", "--frames", "3300:3500",
                 "--checkpoint", str(tmp_path / "tiny.pt"), "--out", str(out)]) == 0
    doc = json.loads(out.read_text())
    assert set(doc["models"]) == {"tiny", "constant_velocity", "constant_acceleration_modes"}
    cv = doc["models"]["constant_velocity"]
    assert cv["best_of_m"] == cv["most_probable"]  # one mode: both selections agree
    assert set(cv["best_of_m"]["rmse_m"]) == {"10", "20", "30", "40", "50"} and doc["windows"] > 0
    capsys.readouterr()
    assert main(["tables", "--data", "ngsim:shipped:ngsim-dev", "--frames", "3300:3500",
                 "--checkpoint", str(tmp_path / "tiny.pt"), "--deterministic", str(tmp_path / "tiny.pt")]) == 0
    text = capsys.readouterr().out
    assert "| Self-Prediction |" in text and "HGT-Deterministic" in text and "Known plan" not in text
    assert research(["response", "--data", "ngsim:shipped:ngsim-dev", "--frames", "3300:3500",
                     "--checkpoint", str(tmp_path / "tiny.pt")]) == 0
    text = capsys.readouterr().out
    assert "Host-plan response" in text and "Branch response" not in text  # NGSIM is no branch table
    assert main(["tables", "--data", "ngsim:shipped:ngsim-dev", "--frames", "3300:3500", "--known-plan",
                 "--checkpoint", str(tmp_path / "tiny.pt")]) == 0
    text = capsys.readouterr().out
    assert "| Known plan |" in text and "known host plan" in text
    # several checkpoints per column: the column is the mean of what each checkpoint scores alone
    epoch1 = tmp_path / "epoch1.pt"
    model, config, _blob = checkpoint.load(tmp_path / "tiny.pt")
    with torch.no_grad():
        for param in model.parameters():  # another "seed": the same architecture with other weights
            param.add_(0.05 * torch.randn_like(param))
    checkpoint.save(epoch1, model, config)
    alone = {}
    for name in (epoch1, tmp_path / "tiny.pt"):
        js = tmp_path / f"{name.stem}.json"
        assert main(["tables", "--data", "ngsim:shipped:ngsim-dev", "--frames", "3300:3500",
                     "--checkpoint", str(name), "--out", str(js)]) == 0
        alone[name.stem] = json.loads(js.read_text())["ablations"]["HGT"]
    js = tmp_path / "both.json"
    capsys.readouterr()
    assert main(["tables", "--data", "ngsim:shipped:ngsim-dev", "--frames", "3300:3500", "--checkpoint", str(epoch1),
                 "--checkpoint", str(tmp_path / "tiny.pt"), "--deterministic", str(tmp_path / "tiny.pt"),
                 "--deterministic", str(epoch1), "--out", str(js)]) == 0
    text = capsys.readouterr().out
    assert "Seed spread" in text and "Gap to the full HGT" not in text  # seed verdicts are research (research/)
    both = json.loads(js.read_text())
    # one deterministic seed against two HGT seeds: no interval (null in the JSON)
    js1 = tmp_path / "one.json"
    assert main(["tables", "--data", "ngsim:shipped:ngsim-dev", "--frames", "3300:3500", "--checkpoint", str(epoch1),
                 "--checkpoint", str(tmp_path / "tiny.pt"), "--deterministic", str(epoch1), "--out", str(js1)]) == 0
    capsys.readouterr()
    gaps = tmp_path / "gaps.json"
    assert research(["gaps", str(js), str(js1), "--out", str(gaps)]) == 0
    text = capsys.readouterr().out
    assert "Gap to the full HGT" in text and "| n/a |" in text
    # a second 'tables' run scores the same checkpoints identically, so 'gaps --pool' merges the two files
    # (a checkpoint in both counts once; any difference above 1e-9 m would be refused)
    assert both["scored_on"]["data"] == "ngsim:shipped:ngsim-dev" and both["scored_on"]["frames"] == "3300:3500"
    assert research(["gaps", str(js), str(js1), "--pool"]) == 0
    assert "| HGT-Deterministic | 2 |" in capsys.readouterr().out
    judged = json.loads(gaps.read_text())["files"]
    one = judged[str(js1)]["HGT-Deterministic"]["best_of_m"]
    assert one["p"] is None and one["low_m"] is None and one["gap_m"] is not None
    # the same two checkpoints in both columns: no gap, p = 1
    gap = judged[str(js)]["HGT-Deterministic"]["most_probable"]
    assert gap["gap_m"] == pytest.approx(0.0, abs=1e-12) and gap["p"] == pytest.approx(1.0)
    assert gap["low_m"] == pytest.approx(-gap["high_m"]) and gap["high_m"] > 0
    for choose in ("best_of_m", "most_probable"):
        for h in ("10", "50"):
            want = (alone["epoch1"][choose]["rmse_m"][h] + alone["tiny"][choose]["rmse_m"][h]) / 2
            assert both["ablations"]["HGT"][choose]["rmse_m"][h] == pytest.approx(want, rel=1e-9)
    assert set(both["checkpoints"]["HGT"]) == {str(epoch1), str(tmp_path / "tiny.pt")}
    assert alone["epoch1"]["most_probable"]["rmse_m"]["50"] != alone["tiny"]["most_probable"]["rmse_m"]["50"]


def test_training_plans_per_host_plan(tmp_path):
    """bicycle: (true future, Average RK4 plan); kinematic (the paper's HGT-Kinematic): (true future, constant
    velocity and heading); kinematic_only: constant velocity in both places. The constant-velocity plan is the
    host's current velocity times t, computed here independently from the scene tensors."""
    from sumo_ai2.predict.dataset import frame_slice, load_table, scene_set
    from sumo_ai2.predict.train import training_plans

    sset = scene_set(frame_slice(load_table("ngsim", "shipped:ngsim-dev"), (3500, 3600)), {"stride_frames": 10})
    t = 0.1 * torch.arange(1, 51, dtype=torch.float64)
    cv = sset.x.cur_vel[:, 0].double()[:, None, :] * t[None, :, None]  # host at the origin of its scene
    plans = {}
    for name in ("bicycle", "kinematic", "kinematic_only"):
        cfg = load_config(_write(tmp_path), [f"train.host_plan={name}"])
        plans[name] = training_plans(cfg, sset)
    ok = torch.isfinite(cv).all(-1).all(-1)
    assert ok.sum() > 10
    for _true, second in (plans["kinematic"], plans["kinematic_only"]):
        torch.testing.assert_close(second[ok].double(), cv[ok], rtol=0, atol=1e-3)
    torch.testing.assert_close(plans["kinematic_only"][0], plans["kinematic_only"][1])
    for name in ("bicycle", "kinematic"):
        torch.testing.assert_close(plans[name][0], sset.host_fut_xy)
    assert not torch.allclose(plans["bicycle"][1][ok], plans["kinematic"][1][ok], atol=1e-2)


@pytest.mark.parametrize("select", ["best", "last"])
def test_select_keeps_the_best_or_the_final_epoch(tmp_path, select):
    cfg = _write(tmp_path)
    assert main(["train", str(cfg), "--no-progress", "--set", "train.epochs=3", "--set", "train.lr=0.02",
                 "--set", f"train.select={select}"]) == 0
    best_model, config, best = checkpoint.load(tmp_path / "run" / "best.pt")
    last_model, _config, last = checkpoint.load(tmp_path / "run" / "last.pt")
    vals = [h["val"]["rmse_last_most_probable_m"] for h in config["history"]]
    want = len(vals) if select == "last" else 1 + vals.index(min(vals))
    assert last["epoch"] == 3 and best["epoch"] == want
    same = all(torch.equal(a, b) for a, b in zip(best_model.state_dict().values(), last_model.state_dict().values()))
    assert same == (want == 3)


def test_fine_tuning_starts_from_the_checkpoints_weights(tmp_path):
    """``train.init_from``: the checkpoint's architecture replaces the [model] table and its weights start the
    training. With a learning rate of 1e-12 one epoch of Adam moves no weight by more than about 1e-12, so the
    fine-tuned model equals its base; from random weights (no init_from) it does not."""
    cfg = _write(tmp_path)
    assert main(["train", str(cfg), "--no-progress", "--export", str(tmp_path / "base.pt")]) == 0
    base, base_config, _ = checkpoint.load(tmp_path / "base.pt")
    (tmp_path / "ft").mkdir()
    wide = _write(tmp_path / "ft", TOML.replace("d_model = 16", "d_model = 24"))  # ignored: the base's architecture
    for init, same in (("../base.pt", True), ("", False)):
        assert main(["train", str(wide), "--no-progress", "--no-resume", "--set", "train.lr=1e-12",
                     "--set", f"train.init_from='{init}'", "--export", str(tmp_path / "tuned.pt")]) == 0
        tuned, tuned_config, _ = checkpoint.load(tmp_path / "tuned.pt")
        assert (tuned_config["model"] == base_config["model"]) is same
        if same:
            for a, b in zip(base.state_dict().values(), tuned.state_dict().values()):
                torch.testing.assert_close(a, b, rtol=0, atol=1e-9)
            assert tuned_config["init_from"] == str(tmp_path / "base.pt")
