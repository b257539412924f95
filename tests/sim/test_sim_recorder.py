"""TrajectoryRecorder and ``sumo-ai2 record``: a valid, sorted trajectory table equal to the pulled frames."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pandas as pd
import pyarrow.parquet as pq
import pytest

from sumo_ai2.cli import main
from sumo_ai2.data.simulated import load_simulated
from sumo_ai2.errors import UserError
from sumo_ai2.sim.recorder import TrajectoryRecorder, frame_index
from sumo_ai2.sim.session import SumoSession
from sumo_ai2.sim.state import FramePuller


def _expected_table(frames):
    """The trajectory table built independently with pandas from the frames on the 10 Hz grid."""
    parts = []
    for f in frames:
        frame = round(f.time_s * 10)
        if abs(f.time_s * 10 - frame) > 1e-6 or not len(f):
            continue
        parts.append(pd.DataFrame({
            "track_id": list(f.ids), "frame": np.int64(frame), "t_s": frame / 10,
            "x_m": f.xyz_m[:, 0], "y_m": f.xyz_m[:, 1], "z_m": f.xyz_m[:, 2], "heading_rad": f.heading_rad,
            "speed_mps": f.speed_mps, "accel_mps2": f.accel_mps2, "length_m": f.length_m,
            "width_m": f.width_m, "lane": list(f.lane_id), "vclass": list(f.vclass),
        }))
    table = pd.concat(parts, ignore_index=True)
    return table.sort_values(["track_id", "frame"]).reset_index(drop=True)


def test_recorded_table_equals_frames_and_loads(scenario, tmp_path):
    out = tmp_path / "traj.parquet"
    frames = []
    with SumoSession(net=scenario["net"], routes=[scenario["routes"]], step_length_s=0.05) as s:
        puller = FramePuller()
        # tiny row groups and sort chunks: the bounded-memory paths (many row groups, many parts) run
        with TrajectoryRecorder(out, "test", row_group_rows=300, sort_chunk_rows=700) as rec:
            for k in range(600):
                s.step()
                frames.append(puller())
                assert rec.append(frames[-1]) == (k % 2 == 0)  # 0.05 s steps: every other one is 10 Hz
    expected = _expected_table(frames)
    got = pd.read_parquet(out)
    assert len(got) == rec.rows == len(expected) > 2000
    pd.testing.assert_frame_equal(got.astype({"track_id": object, "lane": object, "vclass": object}),
                                  expected.astype({"track_id": object, "lane": object, "vclass": object}))
    meta = pq.read_metadata(out).metadata
    assert meta[b"sumo_ai2_format"] == b"trajectories/1" and meta[b"source"] == b"test"
    assert pq.ParquetFile(out).num_row_groups > 1
    assert len(load_simulated(out)) == len(expected)  # the data package's validator accepts it
    assert sorted(p.name for p in tmp_path.iterdir()) == ["traj.parquet"]  # no temporary files left


def test_interrupted_run_publishes_recorded_frames_and_kill_keeps_old_file(scenario, tmp_path):
    out = tmp_path / "traj.parquet"
    out.write_bytes(b"old good file")
    with SumoSession(net=scenario["net"], routes=[scenario["routes"]]) as s:
        puller = FramePuller()
        rec = TrajectoryRecorder(out, "test")
        for _ in range(30):
            s.step()
            rec.append(puller())
        assert out.read_bytes() == b"old good file"  # a kill here would leave the old file
        with pytest.raises(KeyboardInterrupt):
            with rec:
                raise KeyboardInterrupt
    table = load_simulated(out)
    assert table["frame"].max() == 29 and table["frame"].min() == 0


def test_failed_run_keeps_old_file(scenario, tmp_path):
    out = tmp_path / "traj.parquet"
    out.write_bytes(b"old good file")
    with pytest.raises(UserError, match="boom"):
        with SumoSession(net=scenario["net"], routes=[scenario["routes"]]) as s, \
                TrajectoryRecorder(out, "test") as rec:
            puller = FramePuller()
            for _ in range(30):
                s.step()
                rec.append(puller())
            raise UserError("boom")
    assert out.read_bytes() == b"old good file"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["traj.parquet"]


def test_frame_grid_and_empty_table(tmp_path):
    assert frame_index(0.3) == 3 and frame_index(0.30000000000000004) == 3 and frame_index(0.35) is None
    with TrajectoryRecorder(tmp_path / "empty.parquet", "none"):
        pass
    assert len(pd.read_parquet(tmp_path / "empty.parquet")) == 0
    with pytest.raises(UserError, match="does not exist"):
        TrajectoryRecorder(tmp_path / "no" / "t.parquet", "x")


def test_cli_record(scenario, tmp_path, capsys):
    out = tmp_path / "rec.parquet"
    done = subprocess.run(  # a fresh process: libsumo's import warning must not reach stdout
        [sys.executable, "-m", "sumo_ai2", "record", "--sumocfg", str(scenario["sumocfg"]),
         "--duration", "20", "--seed", "3", "--out", str(out)], capture_output=True, text=True, timeout=120,
    )
    assert done.returncode == 0 and done.stdout == "", done.stderr
    assert "rows to" in done.stderr
    table = load_simulated(out)
    assert table["frame"].max() == 199 and table["track_id"].nunique() > 10
    assert b"seed=3" in pq.read_metadata(out).metadata[b"source"]
    assert main(["record", "--sumocfg", str(scenario["sumocfg"]), "--duration", "0", "--out", str(out)]) == 2
    assert "--duration" in capsys.readouterr().err


def test_record_if_missing_records_once(scenario, tmp_path):
    from sumo_ai2.sim.record import record_if_missing

    out = tmp_path / "train.parquet"
    record_if_missing(out, scenario["sumocfg"], 20.0, 3, progress=False)
    assert load_simulated(out)["frame"].max() == 199
    assert not (tmp_path / "train.parquet.partial").exists()
    stamp = out.stat().st_mtime_ns
    record_if_missing(out, scenario["sumocfg"], 20.0, 3, progress=False)  # present: not recorded again
    assert out.stat().st_mtime_ns == stamp
