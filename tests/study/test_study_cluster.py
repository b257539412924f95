"""sumo-ai2 study on a real Dask cluster: a `dask scheduler` and two `dask worker` processes on loopback, each
worker in its own working folder and, where the machine allows it, in its own mount namespace in which the
study folder is an empty tmpfs (the workers cannot see the submitting side's files)."""

from __future__ import annotations

import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest

from sumo_ai2.paths import repo_root

DASK = str(Path(sys.executable).with_name("dask"))

STUDY = """
[study]
name = "cluster"
scenario = "free"
seeds = [1]

[set]
"scenario.duration_s" = DURATION
"analysis.warmup_s" = 30
"analysis.hosts.share" = 0.3

[grid]
"scenario.scale" = [1.0, 0.6, 0.8]
"""


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _can_hide(folder: Path) -> bool:
    """Whether a process can be given a mount namespace here (root and unshare permitted)."""
    probe = subprocess.run(["unshare", "--mount", "--propagation", "private", "sh", "-c",
                            f"mount -t tmpfs none '{folder}'"], capture_output=True)
    return probe.returncode == 0


class Cluster:
    """A scheduler on a fixed loopback port and workers that cannot see ``hidden`` (when the machine allows)."""

    def __init__(self, root: Path, hidden: Path):
        self.root, self.hidden, self.port = root, hidden, _free_port()
        self.address = f"tcp://127.0.0.1:{self.port}"
        self.isolated = _can_hide(hidden)
        self.scheduler = None
        self.workers: dict[str, subprocess.Popen] = {}

    def start(self, n_workers: int = 2) -> "Cluster":
        log = open(self.root / "scheduler.log", "a")
        self.scheduler = subprocess.Popen([DASK, "scheduler", "--host", "127.0.0.1", "--port", str(self.port),
                                           "--no-dashboard"], stdout=log, stderr=log)
        for k in range(n_workers):
            name = f"w{k}-{time.monotonic_ns()}"
            home = self.root / name
            home.mkdir()
            worker = [DASK, "worker", self.address, "--nthreads", "1", "--no-nanny", "--no-dashboard", "--name",
                      name, "--local-directory", str(home)]
            cmd = (["unshare", "--mount", "--propagation", "private", "sh", "-c",
                    f"mount -t tmpfs none '{self.hidden}' && exec \"$@\"", "sh", *worker]
                   if self.isolated else worker)
            out = open(home / "worker.log", "w")
            self.workers[name] = subprocess.Popen(cmd, cwd=home, stdout=out, stderr=out,
                                                  env={**os.environ, "TMPDIR": str(home)})
        from distributed import Client

        with Client(self.address, timeout="60s") as client:
            client.wait_for_workers(n_workers, timeout=120)
        return self

    def running_run(self, timeout_s: float = 240.0) -> str:
        """The name of a worker with a run in progress (its pid file in the worker's temporary folder)."""
        deadline = time.time() + timeout_s
        while time.time() < deadline:
            for name in self.workers:
                if list((self.root / name).glob("sumo-ai2-run-*/run.pid")):
                    return name
            time.sleep(0.2)
        raise AssertionError("no run started")

    def stop(self) -> None:
        for proc in [*self.workers.values(), self.scheduler]:
            if proc is not None and proc.poll() is None:
                proc.kill()
                proc.wait()
        self.workers = {}


@pytest.fixture
def setting(tmp_path):
    study_dir = tmp_path / "study"
    study_dir.mkdir()
    cluster = Cluster(tmp_path, study_dir)
    yield tmp_path, study_dir, cluster
    cluster.stop()


def _study_file(folder: Path, duration: float) -> Path:
    path = folder / "study_cluster.toml"
    path.write_text(STUDY.replace("DURATION", str(duration)))
    return path


def _study(study: Path, out: Path, address: str, *extra, wait=True):
    cmd = [sys.executable, "-m", "sumo_ai2", "study", str(study), "--out", str(out), "--scheduler", address,
           "--no-progress", *extra]
    if wait:
        return subprocess.run(cmd, capture_output=True, text=True, cwd=repo_root(), timeout=600)
    return subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=repo_root())


def _one_error_line(stderr: str, needle: str) -> bool:
    """The study failed with one error line (after its one start line), no traceback."""
    errors = [ln for ln in stderr.strip().splitlines() if not ln.startswith("study cluster: ")]
    return len(errors) == 1 and errors[0].startswith("sumo-ai2 study: error: ") and needle in errors[0]


def _landed(out: Path) -> list[dict]:
    return [json.loads(p.read_text()) for p in (out / "runs").glob("run-*/summary.json")]


def test_runs_reach_the_study_folder_that_no_worker_can_see(setting):
    tmp, study_dir, cluster = setting
    cluster.start()
    study = _study_file(tmp, 2)
    out = study_dir / "out"
    if cluster.isolated:  # the workers really cannot see it: writing there directly is refused at the start
        proc = _study(study, out, cluster.address, "--storage", "shared")
        assert proc.returncode == 2 and _one_error_line(proc.stderr, "cannot see the study folder"), proc.stderr
        assert not _landed(out)
    proc = _study(study, out, cluster.address)  # default with --scheduler: results come back through Dask
    assert proc.returncode == 0, proc.stderr[-3000:]
    runs = pd.read_parquet(out / "study_runs.parquet")
    assert sorted(runs["scenario.scale"]) == [0.6, 0.8, 1.0] and runs["run_id"].is_unique
    for _, row in runs.iterrows():
        summary = json.loads((out / "runs" / row["run_id"] / "summary.json").read_text())
        assert summary["complete"] and summary["extra"]["scale"] == row["scenario.scale"]
        assert row["conflicts"] == summary["conflicts"]
        assert (out / "runs" / f"{row['run_id']}.stderr.txt").is_file()
    assert not list((out / "runs").glob(".*.tmp"))
    for name in cluster.workers:  # each worker's temporary run folders are gone again
        assert not list((tmp / name).glob("sumo-ai2-run-*"))


def test_a_worker_killed_mid_run_is_rerun_once_elsewhere(setting):
    tmp, study_dir, cluster = setting
    cluster.start()
    out = study_dir / "out"
    proc = _study(_study_file(tmp, 20), out, cluster.address, wait=False)
    victim = cluster.running_run()
    time.sleep(2.0)
    cluster.workers[victim].send_signal(signal.SIGKILL)
    stdout, stderr = proc.communicate(timeout=600)
    assert proc.returncode == 0, stderr[-3000:]
    assert "3 run now, 0 earlier, 0 failed" in stdout + stderr
    runs = pd.read_parquet(out / "study_runs.parquet")
    assert len(runs) == 3 and runs["run_id"].is_unique  # none lost, none twice
    assert all(s["complete"] for s in _landed(out)) and len(_landed(out)) == 3


def test_losing_the_scheduler_stops_in_one_line_and_the_same_command_resumes(setting):
    tmp, study_dir, cluster = setting
    cluster.start(n_workers=1)
    out = study_dir / "out"
    study = _study_file(tmp, 8)
    proc = _study(study, out, cluster.address, wait=False)
    deadline = time.time() + 400
    while not _landed(out) and time.time() < deadline:
        time.sleep(0.2)
    assert _landed(out), "no run finished"
    cluster.stop()  # the scheduler (and its workers) go away
    _, stderr = proc.communicate(timeout=300)
    assert proc.returncode == 2, stderr[-3000:]
    assert _one_error_line(stderr, "lost the Dask scheduler"), stderr[-3000:]
    kept = len([s for s in _landed(out) if s["complete"]])
    assert kept >= 1
    cluster.start(n_workers=1)  # a new scheduler at the same address: the same command goes on
    again = _study(study, out, cluster.address)
    assert again.returncode == 0, again.stderr[-3000:]
    assert f"{3 - kept} run now, {kept} earlier, 0 failed" in again.stdout + again.stderr
    assert len(pd.read_parquet(out / "study_runs.parquet")) == 3
    shutil.rmtree(out, ignore_errors=True)
