"""Running a study's runs on Dask workers, resumably.

Each run is one Dask task; the task starts ``sumo-ai2 run`` in a fresh Python process, because libsumo holds
one simulation per process and a crashed run must not take its worker down. By default a local cluster of
``study.workers`` worker processes with one thread each is started (one run per core; the analysis itself uses
one torch thread); ``scheduler`` connects to a running Dask scheduler instead (its workers need this package
and the scenario's files at the same paths).

Resuming: a run whose folder already holds a complete ``summary.json`` is not run again (folders are named by
the hash of the run's scenario and overrides, :mod:`sumo_ai2.study.plan`). The study tables are rewritten
after every finished run, so Ctrl-C (which cancels the remaining tasks) or a failure loses only the runs in
progress; the next call runs what is missing.
"""

from __future__ import annotations

import contextlib
import dataclasses
import json
import logging
import os
import signal
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path

from sumo_ai2.atomic import atomic_write_text
from sumo_ai2.study.collect import run_complete, write_tables
from sumo_ai2.study.plan import RunSpec, Study


def _stop_with_parent() -> None:
    """In the child before exec: get SIGINT when the worker that started it dies (Linux prctl; elsewhere no-op).

    So a study interrupted with Ctrl-C, or a worker that is shut down, stops its runs cleanly (their folders
    say ``complete: false`` and run again next time) instead of leaving them running unattended.
    """
    try:
        import ctypes

        ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGINT)  # PR_SET_PDEATHSIG = 1
    except (OSError, AttributeError):
        pass


def run_once(scenario: str, overrides: tuple[str, ...], out_dir: str, timeout_s: float | None = None) -> dict:
    """Task body: ``sumo-ai2 run`` of one run into ``out_dir`` -> {"returncode", "error", "wall_s"}."""
    cmd = [sys.executable, "-m", "sumo_ai2", "run", "--no-progress", "--scenario", scenario, "--out", out_dir,
           "--overwrite"]
    for item in overrides:
        cmd += ["--set", item]
    env = {**os.environ, "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}
    t0 = time.perf_counter()
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=timeout_s,
                              preexec_fn=_stop_with_parent if sys.platform.startswith("linux") else None)
    except subprocess.TimeoutExpired:
        return {"returncode": 124, "error": f"timed out after {timeout_s:g} s", "wall_s": time.perf_counter() - t0}
    lines = [ln for ln in proc.stderr.strip().splitlines() if ln.strip()]
    return {"returncode": proc.returncode, "error": lines[-1] if proc.returncode and lines else "",
            "wall_s": time.perf_counter() - t0}


@dataclasses.dataclass
class StudyOutcome:
    """What :func:`run_study` did: runs done earlier, run now, failed (run id -> last stderr line)."""

    earlier: int = 0
    ran: int = 0
    failed: dict = dataclasses.field(default_factory=dict)


def _write_plan(study: Study, out_dir: Path) -> None:
    plan = {"name": study.name, "scenario": study.scenario, "source": str(study.source),
            "grid": study.grid, "runs": [dataclasses.asdict(r) for r in study.runs]}
    atomic_write_text(out_dir / "plan.json", json.dumps(plan, indent=2) + "\n")


@contextlib.contextmanager
def _client(workers: int, scheduler: str | None):
    from distributed import Client, LocalCluster

    if scheduler is not None:
        with Client(scheduler) as client:
            yield client
        return
    with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None,
                      silence_logs=logging.ERROR) as cluster, Client(cluster) as client:
        yield client


def run_study(study: Study, out_dir: Path, *, workers: int | None = None, scheduler: str | None = None,
              timeout_s: float | None = None, on_done: Callable[[RunSpec, dict], None] | None = None) -> StudyOutcome:
    """Run every run of ``study`` that ``out_dir/runs`` does not hold finished; rewrite the study tables.

    ``on_done(spec, result)`` is called in this process after each run (progress display).
    """
    from distributed import as_completed

    runs_dir = out_dir / "runs"
    runs_dir.mkdir(parents=True, exist_ok=True)
    _write_plan(study, out_dir)
    todo = [r for r in study.runs if not run_complete(runs_dir / r.run_id)]
    outcome = StudyOutcome(earlier=len(study.runs) - len(todo))
    if todo:
        with _client(workers or study.workers, scheduler) as client:
            futures = {client.submit(run_once, study.scenario, r.overrides, str(runs_dir / r.run_id), timeout_s,
                                     key=f"sumo-ai2-{study.name}-{r.run_id}", pure=False): r for r in todo}
            try:
                for fut in as_completed(futures):
                    spec, result = futures[fut], fut.result()
                    if result["returncode"] == 0:
                        outcome.ran += 1
                    else:
                        outcome.failed[spec.run_id] = result["error"] or f"exit status {result['returncode']}"
                    write_tables(study, out_dir)
                    if on_done is not None:
                        on_done(spec, result)
            except BaseException:
                client.cancel(list(futures))
                raise
    write_tables(study, out_dir)
    return outcome
