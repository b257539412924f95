"""The host-plan response probe: closed-form plans, the follower selection, and a model that ignores its plan."""

import numpy as np
import pytest
import torch

from sumo_ai2.predict.api import Predictor
from sumo_ai2.predict.dataset import SHIPPED_NGSIM, frame_slice, load_table, scene_set
from sumo_ai2.predict.model import HGT, HGTConfig
from research.plan_response import followers, keep_and_brake_plans, plan_response

TINY = HGTConfig(d_model=16, d_ffn=32, n_heads=2, n_layers=1, n_modes=2, d_head_hidden=16)


@pytest.fixture(scope="module")
def scenes():
    return scene_set(frame_slice(load_table("ngsim", SHIPPED_NGSIM), (3500, 3600)), {"stride_frames": 10})


def test_keep_and_brake_plans_closed_form():
    plans = keep_and_brake_plans(np.array([20.0, 6.0, 0.0]), 50, 3.0)
    assert plans.shape == (3, 2, 50, 2) and not plans[..., 1].any()
    assert plans[0, 0, -1, 0] == pytest.approx(100.0)  # 20 m/s for 5 s
    assert plans[0, 1, -1, 0] == pytest.approx(20 * 5 - 0.5 * 3 * 25)  # still braking at 5 s (stops at 6.7 s)
    assert plans[1, 1, -1, 0] == pytest.approx(36.0 / 6.0)  # stopped after 2 s: v0^2 / (2 a) = 6 m
    assert plans[1, 1, 19, 0] == pytest.approx(6 * 2.0 - 1.5 * 4.0)  # t = 2.0 s, the stopping instant
    assert not plans[2].any()


def test_followers_are_scored_agents_behind_the_host_in_its_lane(scenes):
    mask = followers(scenes)
    cur = np.asarray(scenes.batch.hist_xy, dtype=float)[:, :, -1]
    scored = scenes.scored.numpy()
    want = [(s, n) for s in range(cur.shape[0]) for n in range(cur.shape[1])
            if scored[s, n] and -40.0 <= cur[s, n, 0] < 0.0 and abs(cur[s, n, 1]) < 1.6]
    assert sorted(zip(*np.nonzero(mask))) == want and len(want) > 20


def test_response_is_zero_only_for_a_model_that_ignores_the_plan(scenes):
    torch.manual_seed(0)
    model = HGT(TINY).eval()
    doc = plan_response(Predictor(model, {"model": {}}), scenes)
    v0 = np.nan_to_num(np.asarray(scenes.batch.agent_speed_mps, dtype=float)[:, 0, -1])
    brake = keep_and_brake_plans(v0, 50, 3.0)
    assert doc["host_change_m"] == pytest.approx(float((brake[:, 1, -1, 0] - brake[:, 0, -1, 0]).mean()))
    assert doc["followers"] == int(followers(scenes).sum())
    assert doc["followers"] + doc["others"] == int(scenes.scored.sum())
    assert doc["follower_change_m"] != 0.0  # random weights: the plan reaches the decoder
    with torch.no_grad():  # a constant plan embedding: predictions cannot depend on the plan
        model.plan.mlp[-1].weight.zero_()
    blind = plan_response(Predictor(model, {"model": {}}), scenes)
    assert blind["follower_change_m"] == 0.0 and blind["other_change_m"] == 0.0


def test_known_plan_conditions_bicycle_checkpoints_on_the_true_host_future(scenes):
    from sumo_ai2.predict.evaluate import model_forecasts

    torch.manual_seed(1)
    model = HGT(TINY).eval()
    sel = scenes.scored.numpy()
    bicycle = Predictor(model, {"model": {}, "host_plan": "bicycle"})
    traj, prob = model_forecasts(bicycle, scenes, known_plan=True)
    want, want_p, _ = bicycle.predict_tensors(scenes.x, scenes.host_fut_xy.numpy()[:, None])
    # model_forecasts decodes the scored rows only (finished by the compiled kernel, predict/finish.py), the
    # reference every row through torch: float32 rounding apart
    np.testing.assert_allclose(traj, want[:, 0][sel], rtol=0, atol=1e-4)
    np.testing.assert_allclose(prob, want_p[:, 0][sel], rtol=0, atol=1e-6)
    assert not np.allclose(traj, model_forecasts(bicycle, scenes)[0])  # the Average plan is another plan
    for name in ("kinematic", "kinematic_only"):  # both keep their constant-velocity plan
        kinematic = Predictor(model, {"model": {}, "host_plan": name})
        np.testing.assert_array_equal(model_forecasts(kinematic, scenes, known_plan=True)[0],
                                      model_forecasts(kinematic, scenes)[0])
