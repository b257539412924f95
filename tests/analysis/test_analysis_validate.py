"""``sumo-ai2 validate``: realized near-misses by closed form, lane TTC, the CLI on NGSIM and bad input."""

import json

import numpy as np
import pytest

from sumo_ai2.analysis.validation import lane_ttc, realized_ttc
from sumo_ai2.cli import main
from sumo_ai2.data.scene_batch import SceneBatch
from sumo_ai2.predict.dataset import SHIPPED_NGSIM


def two_car_batch(gap_m=20.0, v_host=10.0, v_lead=0.0, lateral_m=0.0):
    """Host at the origin along +x at v_host; a car (length 4.5, width 1.8) gap_m ahead at v_lead."""
    t_h, t_f = np.arange(-29, 1) * 0.1, np.arange(1, 51) * 0.1
    hist = np.zeros((1, 2, 30, 2), np.float32)
    hist[0, 0, :, 0] = v_host * t_h
    hist[0, 1, :, 0] = gap_m + v_lead * t_h
    hist[0, 1, :, 1] = lateral_m
    fut = np.zeros((1, 2, 50, 2), np.float32)
    fut[0, 0, :, 0] = v_host * t_f
    fut[0, 1, :, 0] = gap_m + v_lead * t_f
    fut[0, 1, :, 1] = lateral_m
    speed = np.zeros((1, 2, 30), np.float32)
    speed[0, 0], speed[0, 1] = v_host, v_lead
    return SceneBatch(hist, np.ones((1, 2, 30), bool), fut, np.ones((1, 2, 50), bool), np.ones((1, 2), bool), speed,
                      np.zeros((1, 2, 30), np.float32), np.full((1, 2, 2), [4.5, 1.8], np.float32), np.zeros((1, 2)),
                      np.zeros(1), np.array([["h", "a"]], dtype=object), np.array([100]))


def test_realized_near_miss_time_is_the_closed_form():
    """Centres 20 m apart closing at 10 m/s, envelope 4.5 + 5 m: (20 - 9.5) / 10 = 1.05 s."""
    ttc = realized_ttc(two_car_batch(), margin_long_m=5.0, margin_lat_m=0.0)
    assert ttc[0, 1] == pytest.approx(1.05, abs=1e-6)
    beside = realized_ttc(two_car_batch(lateral_m=3.6), margin_long_m=5.0, margin_lat_m=0.0)
    assert np.isinf(beside[0, 1])  # the next lane: never inside the boxes' lateral overlap


def test_lane_ttc_only_for_the_same_lane():
    batch = two_car_batch()
    same = lane_ttc(batch, np.array([["1", "1"]], dtype=object))
    assert same[0, 1] == pytest.approx((20.0 - 4.5) / 10.0)
    assert np.isinf(lane_ttc(batch, np.array([["1", "2"]], dtype=object))[0, 1])


def test_validate_on_ngsim_writes_every_score(tmp_path):
    out, plot = tmp_path / "v.json", tmp_path / "v.png"
    assert main(["validate", "--data", f"ngsim:{SHIPPED_NGSIM}", "--frames", "3300:3900", "--stride", "10",
                 "--out", str(out), "--plot", str(plot)]) == 0
    doc = json.loads(out.read_text())
    assert doc["pairs"] > 1000 and 0 < doc["positives"] < doc["pairs"]
    for name in ("rule", "classic_ttc_2d", "lane_ttc", "self_prediction", "traditional", "last_step_held_yaw"):
        assert set(doc["scores"][name]) == {"auc", "brier", "ece", "ece_p_ge_0.1", "precision_at_recall_0.8",
                                            "precision_at_recall_0.5"}
    assert doc["scores"]["classic_ttc_2d"]["brier"] is None and doc["scores"]["rule"]["ece"] is not None
    assert sum(doc["reliability"]["rule"]["count"]) == doc["pairs"]
    assert plot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    # the shipped card's map applied (not fitted here): strictly increasing, so the ranking is the raw rule's
    assert doc["scores"]["rule_recalibrated"]["auc"] == pytest.approx(doc["scores"]["rule"]["auc"], abs=1e-4)
    assert "rule_recalibrated_crossfit" not in doc["scores"] and "calibration" not in doc


def test_fit_calibration_writes_the_card_and_a_bad_block_is_one_line(tmp_path, capsys):
    """--fit-calibration: the card gets a calibration block fitted on the entry, the entry its cross-fitted
    scores; a damaged block beside a checkpoint is one line naming the card and the field, exit 2."""
    import shutil

    from sumo_ai2.predict.checkpoint import resolve
    from sumo_ai2.predict.recalibration import parse

    ckpt = tmp_path / "mine.pt"
    shutil.copy(resolve("ngsim"), ckpt)
    card = tmp_path / "mine.validation.json"
    args = ["validate", "--data", f"ngsim:{SHIPPED_NGSIM}", "--frames", "3300:3900", "--stride", "10",
            "--checkpoint", str(ckpt), "--out", str(tmp_path / "v.json")]
    assert main([*args, "--fit-calibration", "--card", str(card), "--card-label", "mine"]) == 0
    written = json.loads(card.read_text())
    g = parse(written["calibration"], str(card))
    assert written["calibration"]["fitted_on"] == ["mine"] and g(1.0) < 0.9
    entry = written["validations"][0]
    assert entry["scores"]["rule_recalibrated_crossfit"]["ece_p_ge_0.1"] < entry["scores"]["rule"]["ece_p_ge_0.1"]
    written["calibration"]["y"] = written["calibration"]["y"][::-1]  # decreasing
    card.write_text(json.dumps(written))
    capsys.readouterr()
    assert main(args) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and str(card) in err and "'calibration.y' must not decrease" in err


@pytest.mark.parametrize("args, message", [
    (["--data", "csv:x.csv"], "unknown"),
    (["--data", f"ngsim:{SHIPPED_NGSIM}", "--frames", "3300:3350"], "no window"),
    (["--data", f"ngsim:{SHIPPED_NGSIM}", "--horizon", "6"], "--horizon"),
])
def test_bad_input_is_one_line_and_exit_2(tmp_path, capsys, args, message):
    assert main(["validate", *args, "--out", str(tmp_path / "v.json")]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and message in err
    assert not (tmp_path / "v.json").exists()
