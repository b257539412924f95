"""Atomic writes, the run folder and summary.json."""

from __future__ import annotations

import json
import os

import pytest

from sumo_ai2.errors import UserError
from sumo_ai2.atomic import atomic_path, atomic_write_text
from sumo_ai2.report.run_dir import create_run_dir, run_dir
from sumo_ai2.records.schema import RunSummary
from sumo_ai2.report.summary import collect_versions, read_summary, write_summary


def test_failed_write_keeps_the_good_file(tmp_path):
    path = tmp_path / "out.txt"
    atomic_write_text(path, "good\n")
    with pytest.raises(RuntimeError):
        with atomic_path(path) as tmp:
            tmp.write_text("half")
            raise RuntimeError("crash")
    assert path.read_text() == "good\n"
    assert os.listdir(tmp_path) == ["out.txt"]
    assert oct(path.stat().st_mode & 0o777) == oct(0o644)


def test_timestamped_folders_are_distinct(tmp_path):
    a, created_a = create_run_dir(runs_root=tmp_path / "runs", prefix="demo")
    b, _ = create_run_dir(runs_root=tmp_path / "runs", prefix="demo")
    assert created_a and a != b and a.parent == b.parent == tmp_path / "runs"
    assert a.name.startswith("demo-") and len(a.name) == len("demo-YYYYmmdd-HHMMSS")


def test_non_empty_folder_is_refused_unless_asked(tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    (out / "summary.json").write_text("{}")
    with pytest.raises(UserError, match="not empty"):
        create_run_dir(out)
    assert create_run_dir(out, overwrite=True) == (out, False)
    (tmp_path / "file").write_text("x")
    with pytest.raises(UserError, match="not a folder"):
        create_run_dir(tmp_path / "file")


def test_failure_before_output_removes_the_folder(tmp_path):
    with pytest.raises(RuntimeError):
        with run_dir(runs_root=tmp_path) as d:
            with atomic_path(d / "summary.json") as tmp:
                tmp.write_text("{")  # a temp file only
                raise RuntimeError("before any output")
    assert list(tmp_path.iterdir()) == []
    with pytest.raises(RuntimeError):
        with run_dir(tmp_path / "kept") as d:
            atomic_write_text(d / "summary.json", "{}")
            raise RuntimeError("after output")
    assert (tmp_path / "kept" / "summary.json").exists()


def test_summary_written_at_start_and_end(tmp_path):
    path = tmp_path / "summary.json"
    start = RunSummary(scenario="highway", seed=7, versions=collect_versions(), extra={"horizon_s": 5.0})
    write_summary(path, start)
    data = json.loads(path.read_text())
    assert data["complete"] is False and data["seed"] == 7 and data["versions"]["numpy"]
    end = RunSummary(**{**start.__dict__, "complete": True, "analysis_steps": 100, "conflicts": 3,
                        "simulated_s": 60.0, "wall_s": float("nan")})
    write_summary(path, end)
    back = read_summary(path)
    assert back.complete is True and back.analysis_steps == 100 and back.wall_s is None
    path.write_text("{not json")
    with pytest.raises(UserError, match="summary.json"):
        read_summary(path)


def test_overwrite_replaces_a_good_run_only_when_the_new_one_finishes(tmp_path):
    out = tmp_path / "run"
    out.mkdir()
    (out / "summary.json").write_text("good")
    with pytest.raises(RuntimeError):
        with run_dir(out, overwrite=True) as d:
            assert d != out
            (d / "summary.json").write_text("partial")
            raise RuntimeError("the rerun fails")
    assert (out / "summary.json").read_text() == "good"  # the earlier run is untouched
    (failed,) = tmp_path.glob("run.failed-*")
    assert (failed / "summary.json").read_text() == "partial"
    with run_dir(out, overwrite=True) as d:
        (d / "summary.json").write_text("new")
    assert (out / "summary.json").read_text() == "new"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["run", failed.name]  # no hidden leftovers


def test_many_small_steps_are_merged_in_memory_and_read_back_in_order(tmp_path):
    """An hour of light traffic: thousands of one-pair steps are held as a few merged batches (each small
    batch costs Arrow objects far beyond its rows), and the file holds every row in the order written."""
    import numpy as np
    import pyarrow.parquet as pq

    from sumo_ai2.report.hfttc_parquet import MERGE_BATCHES, HfttcParquetWriter

    steps = 3 * MERGE_BATCHES + 5
    with HfttcParquetWriter(tmp_path / "hfttc.parquet") as out:
        for k in range(steps):
            out.write(0.5 * k, [f"h{k}"], [f"a{k}"], ["traditional"], np.full((1, 1, 2), 0.5),
                      np.array([[[1.0 + k, np.inf]]]))
            assert len(out._buffer) <= MERGE_BATCHES
        # merged at every MERGE_BATCHES-th batch into one: one batch plus the steps since the last merge
        assert len(out._buffer) == 1 + (steps - MERGE_BATCHES) % (MERGE_BATCHES - 1)
    table = pq.read_table(tmp_path / "hfttc.parquet")
    assert table.num_rows == 2 * steps
    assert table.column("time_s").to_pylist() == [0.5 * k for k in range(steps) for _ in range(2)]
    assert table.column("host").to_pylist()[::2] == [f"h{k}" for k in range(steps)]
    assert table.column("hfttc_s").to_pylist()[::2] == [1.0 + k for k in range(steps)]
