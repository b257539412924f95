"""Car-following pairs of a HighD recording, from a HighD-format recording written with closed-form motion."""

from __future__ import annotations

import json

import numpy as np
import pandas as pd
import pytest

from sumo_ai2.cli import main
from sumo_ai2.errors import UserError
from sumo_ai2.data.highd_pairs import ADVISORY_SPEED_MPS, read_highd_pairs, track_speed_mps
from sumo_ai2.paths import repo_root

RATE = 25.0


def _rows(vid, frames, front, speed, length, direction, preceding):
    """HighD rows: upper-left x from the front position along travel (module docstring of highd_pairs)."""
    t = np.asarray(frames) / RATE
    f = front(t)
    x = f - length if direction == 2 else -f
    vx = speed if direction == 2 else -speed
    return pd.DataFrame({"frame": frames, "id": vid, "x": x, "y": 10.0, "width": length, "height": 1.8,
                         "xVelocity": vx, "yVelocity": 0.0, "xAcceleration": 0.0, "yAcceleration": 0.0,
                         "precedingId": preceding, "laneId": 2 if direction == 1 else 5})


def _write(tmp_path, speed_limit=-1.0):
    frames = np.arange(0, 1001)  # 40 s at 25 Hz
    tracks = pd.concat([
        _rows(1, frames, lambda t: 100 + 30 * t, 30.0, 4.5, 2, 0),
        _rows(2, frames, lambda t: 70 + 30 * t, 30.0, 4.2, 2, 1),       # follows 1, spacing 30 m: one pair
        _rows(3, frames, lambda t: 40 + 30 * t, 30.0, 12.0, 2, 2),      # a truck following 2: not a pair
        _rows(4, frames, lambda t: -400 + 25 * t, 25.0, 5.0, 1, 0),
        _rows(5, frames[:500], lambda t: -425 + 25 * t, 25.0, 4.0, 1, 4),  # 20 s only
        _rows(6, frames, lambda t: 10 + 31 * t, 31.0, 4.0, 2, np.where(frames < 400, 2, 0)),  # 16 s behind 2
    ]).sort_values(["id", "frame"])
    path = tmp_path / "07_tracks.csv"
    tracks.to_csv(path, index=False)
    pd.DataFrame({"id": [1, 2, 3, 4, 5, 6], "width": [4.5, 4.2, 12.0, 5.0, 4.0, 4.0], "height": 1.8,
                  "class": ["Car", "Car", "Truck", "Car", "Car", "Car"], "drivingDirection": [2, 2, 2, 1, 1, 2]}
                 ).to_csv(tmp_path / "07_tracksMeta.csv", index=False)
    pd.DataFrame({"id": [7], "frameRate": [RATE], "speedLimit": [speed_limit]}).to_csv(
        tmp_path / "07_recordingMeta.csv", index=False)
    return path


def test_pairs_follow_the_closed_form_motion_on_the_10_hz_grid(tmp_path):
    pairs = read_highd_pairs(_write(tmp_path))
    assert [(p.leader_id, p.follower_id) for p in pairs] == [(1, 2)]
    (p,) = pairs
    t = np.arange(401) * 0.1
    assert (p.first_frame, p.n_frames) == (0, 401)
    np.testing.assert_allclose(p.leader_front_m, 100 + 30 * t, atol=1e-9)
    np.testing.assert_allclose(p.spacing_m, 30.0, atol=1e-9)
    np.testing.assert_allclose(p.follower_speed_mps, 30.0)
    assert (p.leader_length_m, p.follower_length_m) == (4.5, 4.2)
    shorter = read_highd_pairs(_write(tmp_path), min_duration_s=15.0)
    assert [(q.leader_id, q.follower_id) for q in shorter] == [(1, 2), (4, 5), (2, 6)]
    towards_minus_x = shorter[1]  # drivingDirection 1: front = -x, spacing still 25 m front to front
    np.testing.assert_allclose(towards_minus_x.spacing_m, 25.0, atol=1e-9)
    assert towards_minus_x.n_frames == 200  # frames 0..499 at 25 Hz: t 0 .. 19.96 s -> k 0 .. 199
    assert shorter[2].n_frames == 160  # behind 2 for frames 0..399: t 0 .. 15.96 s


def test_track_speed_is_the_limit_or_the_advisory_raised_to_the_fastest_driven(tmp_path):
    pairs = read_highd_pairs(_write(tmp_path))
    assert track_speed_mps(tmp_path / "07_tracks.csv", pairs) == pytest.approx(ADVISORY_SPEED_MPS)
    slow_limit = _write(tmp_path, speed_limit=27.0)
    assert track_speed_mps(slow_limit, pairs) == pytest.approx(30.0)  # raised to the 30 m/s driven


def test_any_calibration_evaluates_on_highd_pairs(tmp_path):
    tracks = _write(tmp_path)
    out = tmp_path / "evaluation.json"
    record = repo_root() / "routes" / "calibration" / "safety.json"
    assert main(["calibrate", "--evaluate", str(record), "--data", f"highd:{tracks}", "--validation-seeds", "2",
                 "--out", str(out)]) == 0
    doc = json.loads(out.read_text())
    assert (doc["pairs"], doc["seeds"]) == (1, 2)
    assert doc["vehicle_hours"] == pytest.approx(401 * 0.1 / 3600)
    assert doc["real"]["time_gap_s"]["q50"] == pytest.approx((30.0 - 4.5) / 30.0)  # constant gap / speed
    assert doc["real"]["ttc3_episodes_per_veh_h"] == 0.0
    assert doc["platoons"]["platoons"] == 0


def test_bad_highd_input_is_one_line(tmp_path, capsys):
    tracks = _write(tmp_path)
    pd.read_csv(tracks).drop(columns="precedingId").to_csv(tracks, index=False)
    record = repo_root() / "routes" / "calibration" / "safety.json"
    assert main(["calibrate", "--evaluate", str(record), "--data", f"highd:{tracks}", "--out",
                 str(tmp_path / "e.json")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "precedingId" in err[0] and "07_tracks.csv" in err[0]
    assert main(["calibrate", "--evaluate", str(record), "--data", f"highd:{_write(tmp_path)}", "--split",
                 "validation", "--out", str(tmp_path / "e.json")]) == 2
    assert "--split all" in capsys.readouterr().err
    assert not (tmp_path / "e.json").exists()


def test_a_speed_limit_that_is_not_a_number_is_one_line(tmp_path):
    pairs = read_highd_pairs(_write(tmp_path))
    meta = tmp_path / "07_recordingMeta.csv"
    pd.read_csv(meta).assign(speedLimit="fast").to_csv(meta, index=False)
    with pytest.raises(UserError, match="07_recordingMeta.csv.*speedLimit|speedLimit.*07_recordingMeta.csv"):
        track_speed_mps(tmp_path / "07_tracks.csv", pairs)
