"""``sumo-ai2 host-plans`` on the shipped NGSIM slice: the table's shape, an independent constant-velocity
score, road-aware plans that stay in their lanes, and bad input."""

import json

import numpy as np
import pytest

from sumo_ai2.cli import main
from sumo_ai2.data.scenes import SceneConfig, build_scenes
from sumo_ai2.dynamics import Behaviour
from sumo_ai2.predict.dataset import SHIPPED_NGSIM, frame_slice, load_table


@pytest.fixture(scope="module")
def plans(tmp_path_factory):
    out = tmp_path_factory.mktemp("plans") / "plans.json"
    assert main(["host-plans", "--data", f"ngsim:{SHIPPED_NGSIM}", "--frames", "3300:3500", "--stride", "20",
                 "--out", str(out)]) == 0
    return json.loads(out.read_text())


def test_every_behaviour_and_constant_velocity_are_scored(plans):
    assert set(plans["behaviours"]) == {b.value for b in Behaviour} | {"constant_velocity"}
    assert plans["default"] == ["self_prediction", "traditional"]
    for m in plans["behaviours"].values():
        assert set(m["rmse_m"]) == {"10", "20", "30", "40", "50"}
        assert 0 < m["ade_m"] < m["fde_m"]  # errors grow over the horizon


def test_constant_velocity_matches_an_independent_computation(plans):
    """CV from the table itself: x0 + v t (cos psi, sin psi) against the rows 1-5 s later."""
    table = frame_slice(load_table("ngsim", SHIPPED_NGSIM), (3300, 3500))
    batch = build_scenes(table, SceneConfig(stride_frames=20, max_agents=1))
    rows = table.set_index(["track_id", "frame"])
    err50 = []
    for tid, t0 in zip(batch.track_ids[:, 0], batch.t0_frame):
        a, b = rows.loc[(tid, t0)], rows.loc[(tid, t0 + 50)]
        pred = np.array([a.x_m, a.y_m]) + 5.0 * a.speed_mps * np.array([np.cos(a.heading_rad), np.sin(a.heading_rad)])
        err50.append(np.hypot(*(pred - [b.x_m, b.y_m])))
    assert plans["windows"] == len(err50)
    assert plans["behaviours"]["constant_velocity"]["rmse_m"]["50"] == pytest.approx(
        np.sqrt(np.mean(np.square(err50))), rel=1e-6)
    assert plans["behaviours"]["traditional"]["rmse_m"]["50"] == pytest.approx(
        plans["behaviours"]["constant_velocity"]["rmse_m"]["50"], rel=1e-9)


def test_road_aware_plans_stay_in_lane_where_held_yaw_ones_leave_it(plans):
    b = plans["behaviours"]
    assert plans["lane_reference_share"] > 0.95
    for name in ("last_step", "average", "self_prediction"):
        assert b[name]["lateral_off_share_lane_keeping"] <= 0.05
    assert b["last_step_held_yaw"]["lateral_off_share"] > 0.2
    assert b["last_step"]["rmse_m"]["50"] < b["last_step_held_yaw"]["rmse_m"]["50"]


@pytest.mark.parametrize("args, message", [
    (["--data", "csv:x.csv"], "unknown"),
    (["--data", f"ngsim:{SHIPPED_NGSIM}", "--frames", "3300:3350"], "no window"),
    (["--data", f"ngsim:{SHIPPED_NGSIM}", "--stride", "0"], "--stride"),
])
def test_bad_input_is_one_line_and_exit_2(tmp_path, capsys, args, message):
    assert main(["host-plans", *args, "--out", str(tmp_path / "p.json")]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and message in err
    assert not (tmp_path / "p.json").exists()
