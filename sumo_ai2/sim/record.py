"""Run a SUMO scenario and record its 10 Hz trajectories: the loop behind ``sumo-ai2 record`` and the
``[data] record`` option of ``sumo-ai2 train`` (which records the training table when it is missing)."""

from __future__ import annotations

import os
import sys
from pathlib import Path

from tqdm import tqdm

from sumo_ai2.clock import DT_S
from sumo_ai2.sim.recorder import TrajectoryRecorder
from sumo_ai2.sim.session import SumoSession
from sumo_ai2.sim.state import FramePuller


def record_scenario(sumocfg: Path, duration_s: float, seed: int, out: Path, step_length_s: float = DT_S,
                    progress: bool = True) -> int:
    """Simulate ``duration_s`` seconds of ``sumocfg`` (stopping early when no vehicle remains) into ``out``.

    Returns the number of rows written. Ctrl-C publishes the frames recorded so far (see
    :class:`TrajectoryRecorder`).
    """
    session = SumoSession(sumocfg=sumocfg, seed=seed, step_length_s=step_length_s)
    source = f"sumo:{Path(sumocfg).resolve()} seed={seed}"
    steps = int(round(duration_s / step_length_s))
    puller = FramePuller()
    with session, TrajectoryRecorder(out, source) as recorder:
        with tqdm(total=steps, unit="step", file=sys.stderr, desc="record", disable=not progress) as bar:
            for _ in range(steps):
                session.step()
                recorder.append(puller())
                bar.update()
                if session.min_expected_vehicles == 0:
                    break
    return recorder.rows


def record_if_missing(out: Path, sumocfg: Path, duration_s: float, seed: int, progress: bool = True,
                      recorder=record_scenario) -> None:
    """Record ``out`` unless it exists; an interrupted recording leaves no file at ``out`` (it is recorded to
    a sibling ``.partial`` file and moved into place only when complete). ``recorder(sumocfg, duration_s,
    seed, out, progress=...)`` writes the file (e.g. :func:`sumo_ai2.sim.branches.record_branches`)."""
    out = Path(out)
    if out.exists():
        return
    partial = out.with_name(out.name + ".partial")
    out.parent.mkdir(parents=True, exist_ok=True)  # a training config may name a folder that is still to be made
    print(f"recording {out} from {sumocfg} ({duration_s:g} s, seed {seed})", file=sys.stderr)
    try:
        recorder(Path(sumocfg), duration_s, seed, partial, progress=progress)
    except KeyboardInterrupt:
        partial.unlink(missing_ok=True)
        raise
    os.replace(partial, out)


def record_training_tables(data_path: Path, sumocfg: Path, duration_s: float, seed: int,
                           branches_path: Path | None = None, branches_seed: int = 0, progress: bool = True) -> None:
    """The recordings a training config names (``[data] record_sumocfg``), made when they are missing: the
    trajectory table ``data_path`` and, with ``branches_path``, the counterfactual-branch table
    (:func:`sumo_ai2.sim.branches.record_branches`) of the same scenario."""
    record_if_missing(Path(data_path), Path(sumocfg), duration_s, seed, progress=progress)
    if branches_path:
        from sumo_ai2.sim.branches import record_branches

        record_if_missing(Path(branches_path), Path(sumocfg), duration_s, branches_seed, progress=progress,
                          recorder=record_branches)

