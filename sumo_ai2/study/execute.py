"""Running a study's runs on Dask workers, resumably.

Each run is one Dask task; the task starts ``sumo-ai2 run`` in a fresh Python process, because libsumo holds
one simulation per process and a crashed run must not take its worker down. By default a local cluster of
``study.workers`` worker processes with one thread each is started (one run per core; the analysis itself uses
one torch thread); ``scheduler`` connects to a running Dask scheduler instead (its workers need this package
and the scenario's files at the same paths). Run folders reach the study folder either written by the workers
themselves (storage ``shared``, the default on a local cluster; checked at the start on a remote one) or sent
back through Dask as tar bytes and written here (``return``, the default with ``scheduler``: :func:`receive`).
A task whose worker dies is run again by the scheduler on another worker.

Resuming: a run whose folder already holds a complete ``summary.json`` is not run again (folders are named by
the hash of the resolved scenario, :mod:`sumo_ai2.study.plan`). The study tables are rewritten after every
finished run, so a failure loses only the runs in progress; the next call runs what is missing.

Ctrl-C: the waiting tasks are cancelled and every run in progress gets one SIGINT (by the pid its task left in
``runs/<run>.pid``; runs start in their own session, so the terminal's signal does not reach them), so it
stops after its current step with valid files marked incomplete; the study waits for that (a second Ctrl-C
stops waiting) and exits. On a remote ``scheduler`` the pids are not reachable from here: those runs stop when
their workers stop (:func:`sumo_ai2.interrupt.stop_with_parent`).
"""

from __future__ import annotations

import contextlib
import dataclasses
import os
import signal
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path

from sumo_ai2.cluster import dask_client
from sumo_ai2.jsonio import write_json
from sumo_ai2.errors import UserError
from sumo_ai2.interrupt import PARENT_PID_ENV
from sumo_ai2.study.collect import run_complete, write_tables
from sumo_ai2.study.plan import RunSpec, Study


#: Seconds a timed-out run gets to stop cleanly after its SIGINT before it is killed.
STOP_GRACE_S = 60.0


def _describe(returncode: int, stderr: str) -> str:
    """One line for a failed run: its last stderr line, or the signal that ended it."""
    if returncode < 0:
        try:
            return f"killed by {signal.Signals(-returncode).name}"
        except ValueError:
            return f"killed by signal {-returncode}"
    lines = [ln for ln in stderr.strip().splitlines() if ln.strip()]
    return lines[-1] if lines else f"exit status {returncode}"


def run_once(scenario: str, overrides: tuple[str, ...], out_dir: str, timeout_s: float | None = None,
             ship: bool = False) -> dict:
    """Task body: ``sumo-ai2 run`` of one run into ``out_dir`` -> {"returncode", "error", "wall_s"}.

    The run's stderr goes to ``<out_dir>.stderr.txt`` beside its folder. The run starts in its own session
    and stops with this worker (:func:`sumo_ai2.interrupt.stop_with_parent`). After ``timeout_s`` it gets a
    SIGINT (it closes its files, marked incomplete) and :data:`STOP_GRACE_S` later a SIGKILL.

    With ``ship`` (storage ``return``: the worker need not see the study folder) the run goes into a temporary
    folder of the worker and the result also holds ``archive`` (the run folder as tar bytes) and ``log`` (its
    stderr); the temporary folder is removed. ``out_dir`` then only names the run.
    """
    if ship:
        import shutil
        import tempfile

        local = Path(tempfile.mkdtemp(prefix="sumo-ai2-run-"))
        try:
            result = run_once(scenario, overrides, str(local / "run"), timeout_s)
            result["log"] = (local / "run.stderr.txt").read_text(errors="replace")
            result["archive"] = _pack(local / "run") if (local / "run").is_dir() else None
        finally:
            shutil.rmtree(local, ignore_errors=True)
        return result
    cmd = [sys.executable, "-m", "sumo_ai2", "run", "--no-progress", "--scenario", scenario, "--out", out_dir,
           "--overwrite"]
    for item in overrides:
        cmd += ["--set", item]
    env = {**os.environ, "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1", PARENT_PID_ENV: str(os.getpid())}
    t0 = time.perf_counter()
    log = Path(f"{out_dir}.stderr.txt")
    pid_file = Path(f"{out_dir}.pid")
    with open(log, "w") as err_file:  # a file, not a pipe: the run outlives a dying worker without EPIPE
        proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=err_file, env=env, start_new_session=True)
        pid_file.write_text(str(proc.pid))  # lets an interrupted study stop the run (see run_study)
        timed_out = False
        try:
            proc.wait(timeout=timeout_s)
        except subprocess.TimeoutExpired:
            timed_out = True
            proc.send_signal(signal.SIGINT)
            try:
                proc.wait(timeout=STOP_GRACE_S)
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait()
    pid_file.unlink(missing_ok=True)
    err = log.read_text(errors="replace")
    error = f"timed out after {timeout_s:g} s" if timed_out else (
        _describe(proc.returncode, err) if proc.returncode else "")
    return {"returncode": 124 if timed_out else proc.returncode, "error": error, "wall_s": time.perf_counter() - t0}


def _pack(folder: Path) -> bytes:
    """The files of a run folder as an uncompressed tar (its tables are compressed already)."""
    import io
    import tarfile

    buf = io.BytesIO()
    with tarfile.open(fileobj=buf, mode="w") as tar:
        for path in sorted(folder.iterdir()):
            if path.is_file():
                tar.add(path, arcname=path.name)
    return buf.getvalue()


def receive(result: dict, runs_dir: Path, run_id: str) -> None:
    """Put a shipped run (:func:`run_once` with ``ship``) into ``runs_dir/run_id``: unpacked beside it first,
    then swapped in by renames, so a study folder never holds half a run; its stderr beside it."""
    import io
    import shutil
    import tarfile

    from sumo_ai2.atomic import atomic_write_text

    if result.get("log") is not None:
        atomic_write_text(runs_dir / f"{run_id}.stderr.txt", result["log"])
    if not result.get("archive"):
        return
    incoming, old = runs_dir / f".{run_id}.incoming.tmp", runs_dir / f".{run_id}.old.tmp"
    for stale in (incoming, old):
        shutil.rmtree(stale, ignore_errors=True)
    incoming.mkdir()
    with tarfile.open(fileobj=io.BytesIO(result["archive"]), mode="r") as tar:
        tar.extractall(incoming, filter="data")
    final = runs_dir / run_id
    if final.exists():
        final.rename(old)
    incoming.rename(final)
    shutil.rmtree(old, ignore_errors=True)


def _check_shared(client, runs_dir: Path) -> None:
    """Storage ``shared``: every worker must see the study folder (a probe file written here)."""
    import uuid

    probe = runs_dir / f".probe-{uuid.uuid4().hex}"
    probe.write_text("sumo-ai2 study storage probe\n")
    try:
        seen = client.run(os.path.exists, str(probe))
    finally:
        probe.unlink(missing_ok=True)
    blind = sorted(w for w, ok in seen.items() if not ok)
    if blind:
        raise UserError(f"--storage shared: {len(blind)} worker(s) cannot see the study folder {runs_dir} "
                        f"({', '.join(blind)}); give a folder they all mount or use --storage return")


@dataclasses.dataclass
class StudyOutcome:
    """What :func:`run_study` did: runs done earlier, run now, failed (run id -> last stderr line)."""

    earlier: int = 0
    ran: int = 0
    failed: dict = dataclasses.field(default_factory=dict)


def _write_plan(study: Study, out_dir: Path) -> None:
    plan = {"name": study.name, "scenario": study.scenario, "source": str(study.source),
            "grid": study.grid, "runs": [dataclasses.asdict(r) for r in study.runs]}
    write_json(out_dir / "plan.json", plan)


def _stop_running(client, futures: dict, runs_dir: Path) -> None:
    """Cancel the runs not started, SIGINT the running ones once, and wait for them to close their files.

    A run is running when its task left a pid file; the Dask client does not tell queued from running tasks.
    """
    from distributed import wait

    running, queued = [], []
    for fut, spec in futures.items():
        if fut.done():
            continue
        try:
            os.kill(int((runs_dir / f"{spec.run_id}.pid").read_text()), signal.SIGINT)
            running.append(fut)
        except (OSError, ValueError):  # not started, already gone, or on another machine
            queued.append(fut)
    client.cancel(queued)
    if running:
        print(f"sumo-ai2 study: stopping {len(running)} run(s) in progress (Ctrl-C again to leave them)",
              file=sys.stderr, flush=True)
        wait(running, timeout=STOP_GRACE_S)


def _result(fut) -> dict:
    """A task's result, or a failure record when the task itself failed (e.g. its worker was lost)."""
    try:
        return fut.result()
    except Exception as exc:  # KilledWorker, CancelledError, ...: this run failed, the study goes on
        return {"returncode": -1, "error": f"task failed: {type(exc).__name__}: {exc}", "wall_s": float("nan"),
                "lost_scheduler": "scheduler-connection-lost" in str(exc)}


def run_study(study: Study, out_dir: Path, *, workers: int | None = None, scheduler: str | None = None,
              timeout_s: float | None = None, on_done: Callable[[RunSpec, dict], None] | None = None,
              storage: str | None = None):
    """Run every run of ``study`` that ``out_dir/runs`` does not hold finished; rewrite the study tables.

    ``storage``: ``shared`` (workers write the run folders into ``out_dir`` themselves: checked at the start on
    a remote scheduler) or ``return`` (each run folder comes back through Dask and is written here:
    :func:`receive`); default ``shared`` on a local cluster, ``return`` with ``scheduler``. A run whose worker
    dies is run again by the scheduler on another worker; with ``return`` only the run that finishes lands.

    ``on_done(spec, result)`` is called in this process after each run (progress display). Returns
    ``(outcome, points)``: a :class:`StudyOutcome` and the per-point table. Losing the scheduler stops the
    study with a :class:`~sumo_ai2.errors.UserError` (finished runs are kept; the same command resumes).
    """
    from distributed import as_completed

    storage = storage or ("shared" if scheduler is None else "return")
    if storage not in ("shared", "return"):
        raise UserError(f"--storage {storage!r}: expected shared or return")
    out_dir = Path(out_dir).resolve()  # absolute: the paths go to the workers
    runs_dir = out_dir / "runs"
    try:
        runs_dir.mkdir(parents=True, exist_ok=True)
        _write_plan(study, out_dir)
    except OSError as exc:
        raise UserError(f"{out_dir}: cannot write the study folder ({exc.strerror or exc})") from None
    todo = [r for r in study.runs if not run_complete(runs_dir / r.run_id)]
    outcome = StudyOutcome(earlier=len(study.runs) - len(todo))
    ship = storage == "return"
    if todo:
        with dask_client(workers or study.workers, scheduler) as client:
            if storage == "shared" and scheduler is not None:
                _check_shared(client, runs_dir)
            futures = {client.submit(run_once, study.scenario, r.overrides, str(runs_dir / r.run_id), timeout_s,
                                     ship, key=f"sumo-ai2-{study.name}-{r.run_id}", pure=False): r for r in todo}
            try:
                for fut in as_completed(futures):
                    spec, result = futures[fut], _result(fut)
                    if result.get("lost_scheduler") or client.status != "running":
                        raise UserError(f"lost the Dask scheduler {scheduler or '(local)'}: "
                                        f"{outcome.ran} run(s) finished and kept in {runs_dir}; run the same "
                                        "command again (against a new scheduler) to run the rest")
                    if ship:
                        receive(result, runs_dir, spec.run_id)
                    if result["returncode"] == 0:
                        outcome.ran += 1
                    else:
                        outcome.failed[spec.run_id] = result["error"] or f"exit status {result['returncode']}"
                    write_tables(study, out_dir)
                    if on_done is not None:
                        on_done(spec, result)
            except KeyboardInterrupt:
                _stop_running(client, futures, runs_dir)
                raise
            except BaseException:
                with contextlib.suppress(Exception):
                    client.cancel(list(futures))
                raise
    _, points = write_tables(study, out_dir, crashes=True)  # the crash fits take seconds: once, at the end
    return outcome, points
