"""The predictor's training domain: a signalised urban junction is outside it, the shipped highway inside."""

import json

import numpy as np
import pandas as pd

from sumo_ai2.cli import main
from sumo_ai2.predict.model_card import domain_verdict


def signalised_cross(build, folder):
    """A junction with traffic lights (three arms in, three out), 200 m arms at 50 km/h, and eight cars crossing
    it."""
    cars = "".join(f'<vehicle id="v{k}" depart="{k}" route="{["we", "sn"][k % 2]}"/>' for k in range(8))
    return build(folder, "traffic_light", cars, edges=("wc", "ce", "sc", "cn", "ec", "cw"))


def test_a_signalised_junction_is_outside_and_falls_back_to_physics(tmp_path, cross_junction):
    cfg = signalised_cross(cross_junction, tmp_path / "cross")
    out = tmp_path / "run"
    assert main(["run", "--no-progress", "--scenario", str(cfg), "--duration", "20", "--out", str(out),
                 "--set", "warmup_s=0"]) == 0
    domain = json.loads((out / "summary.json").read_text())["extra"]["domain"]
    assert domain["inside"] is False and domain["predictor"] == "physics"
    assert domain["network"]["traffic_lights"] == 1 and domain["network"]["fast_share"] == 0.0
    assert any("signalised" in r for r in domain["reasons"]) and any("fast" in r for r in domain["reasons"])
    h = pd.read_parquet(out / "hfttc.parquet")
    if len(h):  # physics-only modes: six constant-acceleration modes of equal probability
        np.testing.assert_allclose(h["probability"], 1 / 6, rtol=1e-6)
    assert "Outside the predictor" in (out / "report.html").read_text()


def test_verdict_rules():
    dom = {"traffic_lights": False, "min_fast_share": 0.7, "vehicle_classes": ["passenger", "truck"]}
    motorway = {"traffic_lights": 0, "fast_share": 0.95}
    assert domain_verdict(dom, motorway, ["passenger", "truck"])["inside"] is True
    v = domain_verdict(dom, motorway, ["passenger", "bus"])
    assert v["inside"] is False and v["reasons"] == ["vehicle classes not in training: bus"]
    assert domain_verdict(None, {"traffic_lights": 3, "fast_share": 0.0})["inside"] is True  # no card: no verdict
    assert domain_verdict(dom, {"traffic_lights": 1})["reasons"] == [
        "1 signalised junctions (trained without traffic lights)"]


def test_vehicles_held_by_a_red_light_make_no_crossing_conflicts(tmp_path, cross_junction):
    """The signal serves the west and the south arm in turn, so two crossing flows never both have green: every
    crossing conflict is an artefact of a car waiting at red predicted to run into the junction. With the
    signal rule (default) there is none; without it the same run has some. The queue's rear-end conflicts stay."""
    cfg = signalised_cross(cross_junction, tmp_path / "cross")
    kinds = {}
    for rule in ("true", "false"):
        out = tmp_path / f"run-{rule}"
        assert main(["run", "--no-progress", "--scenario", str(cfg), "--duration", "60", "--out", str(out),
                     "--set", "warmup_s=0", "--set", f"signals={rule}"]) == 0
        c = pd.read_parquet(out / "conflicts.parquet")
        kinds[rule] = c["ConflictType"].value_counts().to_dict()
        held = json.loads((out / "summary.json").read_text())["extra"]["held_at_signals"]
        assert (held > 0) is (rule == "true")
    assert kinds["true"].get("crossing", 0) == 0 < kinds["false"].get("crossing", 0)
    assert kinds["true"].get("rear-end", 0) >= 1


def test_physics_modes_follow_a_curved_lane():
    """A slot on an arc of radius 100 m (centre (0, 100)), 0.5 m left of its centreline: every mode point stays
    at 100 - 0.5 m from the centre instead of leaving the arc along the heading."""
    from types import SimpleNamespace

    from sumo_ai2.dynamics.lane_follow import LaneReference
    from sumo_ai2.predict.physics import PhysicsPredictor

    r = 100.0
    th = np.arange(201) / r  # 1 m samples along the arc
    centre = np.stack([r * np.sin(th), r - r * np.cos(th)], -1)[None]  # (1, 201, 2), starts at (0, 0) heading +x
    batch = SimpleNamespace(hist_xy=np.array([[[[0.0, 0.5]]]]), agent_speed_mps=np.array([[[15.0]]]),
                            agent_heading_rad=np.array([[[0.0]]]))
    p = PhysicsPredictor()
    straight = p.predict(batch, np.zeros((1, 2, 50, 2))).traj_xy
    lanes = LaneReference(1.0, centre, np.array([0.5]), np.array([3.2]), np.array([False]), np.array([False]),
                          np.array([True]))
    res = p.predict(batch, np.zeros((1, 2, 50, 2)), lanes=lanes)
    assert res.traj_xy.shape == (1, 2, 1, 6, 50, 2)
    d = np.hypot(res.traj_xy[..., 0], res.traj_xy[..., 1] - r)
    np.testing.assert_allclose(d, r - 0.5, atol=0.02)  # chords of 1 m sag by at most 1.25 mm
    far = np.hypot(straight[..., -1, 0], straight[..., -1, 1] - r)
    assert far.max() > r + 5  # along the heading it would leave the lane
    np.testing.assert_allclose(res.prob, 1 / 6)
