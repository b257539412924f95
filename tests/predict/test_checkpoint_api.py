"""Checkpoints: save/load round trip, corrupt files, the shipped checkpoints on real NGSIM scenes."""

import numpy as np
import pytest
import torch

from sumo_ai2.errors import UserError
from sumo_ai2.predict import checkpoint
from sumo_ai2.predict.api import Predictor
from sumo_ai2.predict.dataset import SHIPPED_NGSIM, frame_slice, load_table, scene_set
from sumo_ai2.predict.evaluate import evaluate
from sumo_ai2.predict.features import host_plans
from sumo_ai2.predict.model import HGT, HGTConfig

TINY = HGTConfig(d_model=16, d_ffn=32, n_heads=2, n_layers=1, n_modes=2, d_head_hidden=16)


@pytest.fixture(scope="module")
def ngsim_scenes():
    """Held-out NGSIM dev scenes (frames 3500-3700, stride 10)."""
    table = frame_slice(load_table("ngsim", SHIPPED_NGSIM), (3500, 3700))
    return scene_set(table, {"stride_frames": 10})


def test_round_trip(tmp_path):
    model = HGT(TINY)
    path = tmp_path / "m.pt"
    checkpoint.save(path, model, {"model": checkpoint.model_config_to_dict(TINY), "host_plan": "kinematic"})
    loaded, config, blob = checkpoint.load(path)
    assert loaded.cfg == TINY and config["host_plan"] == "kinematic"
    for k, v in model.state_dict().items():
        assert torch.equal(v, loaded.state_dict()[k])
    assert not list(tmp_path.glob(".*tmp"))  # no temporary file left behind


def test_corrupt_checkpoints_raise_user_error(tmp_path):
    model = HGT(TINY)
    good = tmp_path / "good.pt"
    checkpoint.save(good, model, {"model": checkpoint.model_config_to_dict(TINY)})
    truncated = tmp_path / "truncated.pt"
    truncated.write_bytes(good.read_bytes()[:1000])
    garbage = tmp_path / "garbage.pt"
    garbage.write_bytes(b"\x00not a checkpoint" * 50)
    foreign = tmp_path / "foreign.pt"
    torch.save({"weights": torch.zeros(3)}, foreign)
    wrong = tmp_path / "wrong.pt"
    blob = torch.load(good, weights_only=True)
    blob["config_json"] = blob["config_json"].replace('"d_model": 16', '"d_model": 32')
    torch.save(blob, wrong)
    for path in (truncated, garbage, foreign, wrong, tmp_path / "missing.pt"):
        with pytest.raises(UserError, match=path.name):
            Predictor.load(path)
    with pytest.raises(UserError, match="shipped names"):
        Predictor.load("no-such-checkpoint")


@pytest.mark.parametrize("name", ["ngsim", "highway"])
def test_shipped_checkpoint_loads_and_predicts(name, ngsim_scenes):
    p = Predictor.load(name)
    batch = ngsim_scenes.batch
    plans = host_plans(batch, ["average", "traditional"])  # (S, 2, 50, 2)
    res = p.predict(batch, plans)
    s, n = batch.agent_mask.shape
    assert res.traj_xy.shape == (s, 2, n, p.n_modes, 50, 2) and res.incidence.shape == (s, n, n)
    np.testing.assert_allclose(res.prob.sum(-1), 1.0, atol=1e-5)
    # the decoder alone depends on the plan: one plan at a time gives the same numbers as both at once
    single = p.predict(batch, plans[:, 1:])
    np.testing.assert_allclose(single.traj_xy[:, 0], res.traj_xy[:, 1], atol=1e-4)
    assert Predictor.load(name).config["model"]["n_modes"] == p.n_modes


def test_shipped_ngsim_beats_constant_velocity_on_held_out_frames(ngsim_scenes):
    name = "ngsim"
    p = Predictor.load(name)
    doc = evaluate(ngsim_scenes, {name: p})
    ours = doc["models"][name]["most_probable"]["rmse_m"]["50"]
    cv = doc["models"]["constant_velocity"]["most_probable"]["rmse_m"]["50"]
    assert doc["windows"] > 200 and ours < cv


def test_self_predictor_feeds_the_self_prediction_plan(ngsim_scenes):
    from sumo_ai2.dynamics import Behaviour, plan_host

    p = Predictor.load("ngsim")
    hist = ngsim_scenes.batch.host_hist_state[:5].astype(float)  # (5, 30, 4)
    path = p.self_predictor()(hist)
    assert path.shape == (5, 50, 2) and np.isfinite(path).all()
    plan = plan_host(hist, 0.1, 50, Behaviour.SELF_PREDICTION, self_predictor=p.self_predictor())
    assert plan.shape == (5, 51, 4)
    # the host moves forward (+x in its own frame) by roughly its speed times 5 s
    speed = hist[:, -1, 3]
    assert np.all(np.abs(path[:, -1, 0] - 5.0 * speed) < 0.5 * 5.0 * speed + 5.0)


def test_self_predictor_reads_a_young_host_padding_as_unobserved(ngsim_scenes):
    """A host seen for 0.5 s (25 zero-padded samples): with its valid mask the self-prediction is the model's
    prediction of that scene with the padding masked (an independent call of predict_tensors); without the
    mask the zero samples read as observed positions at the scene origin and the path differs."""
    import torch

    from sumo_ai2.predict.features import SceneTensors

    p = Predictor.load("ngsim")
    hist = ngsim_scenes.batch.host_hist_state[:3].astype(float).copy()  # (3, 30, 4)
    valid = np.zeros((3, 30), bool)
    valid[:, -5:] = True
    hist[~valid] = 0.0
    masked = p.self_predictor(host_valid=valid)(hist)
    vel = hist[:, -1, 3:4] * np.stack([np.cos(hist[:, -1, 2]), np.sin(hist[:, -1, 2])], -1)
    x = SceneTensors(torch.as_tensor(hist[:, None, :, :2], dtype=torch.float32), torch.as_tensor(valid[:, None]),
                     torch.ones(3, 1, dtype=torch.bool), torch.as_tensor(vel[:, None], dtype=torch.float32))
    traj, prob, _ = p.predict_tensors(x, np.zeros((3, 1, 50, 2)), plan_valid=np.zeros(3, dtype=bool))
    want = traj[np.arange(3), 0, 0, prob[:, 0, 0].argmax(-1)]
    np.testing.assert_allclose(masked, want, atol=1e-5)
    unmasked = p.self_predictor()(hist)
    assert np.abs(unmasked - masked).max() > 0.01


def test_device_choice():
    import torch

    from sumo_ai2.errors import UserError
    from sumo_ai2.predict.api import resolve_device

    assert resolve_device("auto").type == ("cuda" if torch.cuda.is_available() else "cpu")
    assert resolve_device("cpu").type == "cpu"
    with pytest.raises(UserError, match="device 'tpu'"):
        resolve_device("tpu")
    if not torch.cuda.is_available():
        with pytest.raises(UserError, match="no CUDA GPU"):
            resolve_device("cuda")


def test_compiled_finish_and_shared_history_equal_the_model_path(ngsim_scenes):
    """The analysis path of the shipped checkpoint (agents decoded by rows, priors, central mode and
    probabilities written by the compiled finish, predict/finish.py) equals the model's own decode of whole
    scenes; and the hosts' self-prediction from the scenes' shared history embeddings (Predictor.prepare)
    equals encoding the hosts alone."""
    p = Predictor.load("ngsim")
    batch = ngsim_scenes.batch
    x, n_hist = p.prepare(batch)
    assert n_hist is not None  # agent-frame checkpoint, vehicle keys: the embeddings are shared
    s = min(len(batch.agent_mask), 60)
    sub = x.take(slice(0, s))
    plans = np.cumsum(np.random.default_rng(0).normal(0.0, 1.0, (s, 2, 50, 2)), axis=-2)
    rows = np.asarray(batch.ambient_mask[:s])
    fast, fast_p, _ = p.predict_tensors(sub, plans, rows=rows, n_hist=n_hist[:s])
    with torch.inference_mode():
        enc = p.model.encode(sub.hist_xy, sub.hist_valid, sub.agent_mask, sub.cur_vel, **sub.model_inputs())
        traj, logits = p.model.decode(enc, torch.as_tensor(plans, dtype=torch.float32), torch.ones(s, dtype=bool))
    sel = rows[:, None].repeat(2, 1)  # (S, B, N)
    assert sel.sum() > 100
    np.testing.assert_allclose(fast[sel], traj.numpy()[sel], atol=2e-4)
    np.testing.assert_allclose(fast_p[sel], torch.softmax(logits, -1).numpy()[sel], atol=1e-5)
    hist = batch.host_hist_state.astype(float)
    alone = p.self_predictor(batch.host_lead_feat, batch.hist_valid[:, 0])(hist)
    shared = p.self_predictor(batch.host_lead_feat, batch.hist_valid[:, 0], prepared=(x, n_hist))(hist)
    np.testing.assert_allclose(shared, alone, atol=2e-4)


def test_thread_choice(monkeypatch):
    """num_threads: a positive count as given; 0 (auto): OMP_NUM_THREADS when set (a study's workers: 1), else
    the process's cores, at most 2."""
    import os

    from sumo_ai2.threads import resolve_threads

    assert resolve_threads(3) == 3
    monkeypatch.setenv("OMP_NUM_THREADS", "1")
    assert resolve_threads(0) == 1
    monkeypatch.delenv("OMP_NUM_THREADS")
    assert resolve_threads(0) == min(2, len(os.sched_getaffinity(0)))
    monkeypatch.setattr(os, "sched_getaffinity", lambda pid: {0})
    assert resolve_threads(0) == 1
