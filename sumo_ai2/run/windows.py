"""A long recording analysed in time windows, as tasks on Dask workers, merged into one run folder.

``sumo-ai2 analyze FILE --windows N`` cuts the analysed span ``[begin, end)`` into N windows (edges on the
analysis grid). Each window is one task that reads the file from its start and gives what a whole run gives
for its window, so the merged folder does not depend on the cut:

- frames before ``begin`` fill the histories, as in a whole run (the histories, learnt lanes and recorded
  routes are then the same at every time);
- from ``begin`` to the window's start the classic monitor keeps its encounters
  (:meth:`~sumo_ai2.analysis.analyzer.Analyzer.classic_step`): an encounter (two vehicles within 50 m) can
  begin minutes before its conflict and sets the event's begin, and its crossing paths give the PET;
- from the window's start the full analysis runs. What is reported for a step (hfttc rows, exposure, critical
  pairs, counters) depends only on the frames and histories, so the window reports its own steps exactly;
- events: an event belongs to the window in which it was **opened** (its first observation), and the window
  runs on past its end until all of its events have closed. A pair whose event was opened before the window
  may, in the window, open a second event that is the rest of the same one (the window does not know the
  first was open): it ends at the same time as the original, which an earlier window holds, and is dropped
  at the merge (same pair, same end).

The merge writes the folder of a whole run: ``hfttc.parquet`` the windows' rows in time order,
``network.parquet`` their exposure (bins cut by a window edge count each vehicle once: the windows keep the
vehicle ids, :meth:`~sumo_ai2.report.network_stats.NetworkStats.merge`) and the merged events' counts, the
events in ``ssm.xml`` and the conflict tables (ordered by end, then begin), the K most critical pairs over all
windows, ``summary.json`` (``extra.windows``: edges, how far each ran past its end, copies dropped) and the
report. A task's results come back through Dask (the hfttc rows as Parquet bytes), so workers need only the
recording and its network at the same paths; a run with ``--trj`` is not cut (``sumo-ai2 export-trj`` writes
the file's ``.trj``). Ctrl-C: the windows finished from the first on are merged (``complete: false``).
"""

from __future__ import annotations

import io
import math
import shutil
import sys
import tempfile
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import pyarrow.parquet as pq

from sumo_ai2.analysis.analyzer import RunState
from sumo_ai2.analysis.scenario import Scenario
from sumo_ai2.clock import DT_S
from sumo_ai2.errors import UserError
from sumo_ai2.run.analyze import Recording, open_recording, prepare, replay
from sumo_ai2.run.outputs import RunOutputs, network_stats
from sumo_ai2.run.recording_kind import RecordingKind
from sumo_ai2.run.runner import summarise


@dataclass(frozen=True)
class Source:
    """How a worker opens the recording again (the same paths there); ``scan``: an fcd-output's scan, made once
    by the submitting process."""

    path: Path
    kind: RecordingKind
    sumocfg: Path | None = None
    network: Path | None = None
    types: tuple[Path, ...] = ()
    scan: object = None

    def open(self) -> Recording:
        return open_recording(self.path, self.kind, self.sumocfg, self.network, self.types, self.scan)


def plan_windows(begin_s: float, end_s: float, count: int, interval_s: float) -> list[tuple[float, float]]:
    """``count`` windows of nearly equal length over ``[begin_s, end_s)``, inner edges on the analysis grid
    (multiples of ``interval_s``); the first starts at ``begin_s``, the last has no end (``inf``: it holds the
    run's end). Fewer windows when the span has fewer analysis steps."""
    if count < 1:
        raise UserError(f"--windows {count}: expected a positive number of windows")
    step = (end_s - begin_s) / count
    inner = sorted({round(math.ceil((begin_s + k * step) / interval_s - 1e-9) * interval_s, 6)
                    for k in range(1, count)})
    edges = [begin_s] + [e for e in inner if begin_s < e < end_s] + [math.inf]
    return list(zip(edges[:-1], edges[1:]))


class WindowOutputs(RunOutputs):
    """What a window's task keeps: hfttc rows (a Parquet file of its own), exposure (vehicle ids kept for the
    merge) and its events; no ssm.xml, tables or report (the merge writes them)."""

    def __init__(self, out_dir: Path, scenario, cfg):
        super().__init__(out_dir, scenario, cfg)
        self.network = network_stats(cfg, scenario.duration_s, keep_open=True)

    def set_network(self, net_file: Path) -> None:
        """Nothing to read: the merge draws the lanes."""

    def open(self, state) -> None:
        self.hfttc.open()

    def write_events(self, events) -> int:
        self.events.extend(events)
        return len(events)

    def close(self, *args, **kwargs) -> None:
        self.hfttc.close()


_PREDICTORS: dict = {}


def _predictor(cfg):
    """The run's predictor, loaded once per worker process."""
    from sumo_ai2.predict.api import Predictor

    key = (cfg.predictor.checkpoint, cfg.predictor.num_threads, cfg.predictor.device)
    if key not in _PREDICTORS:
        _PREDICTORS[key] = Predictor.load(cfg.predictor.checkpoint, num_threads=cfg.predictor.num_threads, device=cfg.predictor.device)
    return _PREDICTORS[key]


def analyze_window(source: Source, scenario: Scenario, begin_s: float, end_s: float,
                   window: tuple[float, float]) -> dict:
    """The task of one window (module docstring): what the merge needs of it, as plain data."""
    wall0 = time.perf_counter()
    rec = source.open()
    state = RunState()
    folder = Path(tempfile.mkdtemp(prefix="sumo-ai2-window-"))
    try:
        outputs = WindowOutputs(folder, scenario, scenario.analysis)
        analyzer, leaders, domain = prepare(rec, scenario, outputs, _predictor(scenario.analysis), state, begin_s,
                                            end_s, window=window)
        error = replay(rec, analyzer, leaders, outputs, state, begin_s, end_s)
        if error is not None:
            raise error
        if state.interrupted is None:
            analyzer.finish()
        outputs.close()
        return {"window": window, "events": outputs.events, "network": outputs.network,
                "hfttc": (folder / "hfttc.parquet").read_bytes(), "critical": analyzer.critical.scored(),
                "state": state, "classes": analyzer.classes, "domain": domain, "extra": outputs.extra,
                "ran_to_s": state.simulated_s, "wall_s": time.perf_counter() - wall0}
    finally:
        shutil.rmtree(folder, ignore_errors=True)


def _pair_end(e) -> tuple:
    return (min(e.ego, e.foe), max(e.ego, e.foe), round(e.end_s, 6))


def own_events(per_window: list[list]) -> tuple[list, int]:
    """The events of the windows (each window's list, in window order) without the copies (module docstring:
    a later window's event of the same pair with the same end as an earlier window's); ``(events, copies)``."""
    events, seen, copies = [], set(), 0
    for part in per_window:
        own = [e for e in part if _pair_end(e) not in seen]
        copies += len(part) - len(own)
        events += own
        seen.update(map(_pair_end, own))
    return events, copies


def merge_windows(parts: list[dict], scenario: Scenario, rec: Recording, out_dir: Path, wall_s: float,
                  interrupted: str | None = None, base=None) -> tuple[RunState, RunOutputs]:
    """Write the run folder of the windows' results ``parts`` (in window order; module docstring); ``base``: a
    run to compare with."""
    cfg = scenario.analysis
    state = RunState(interrupted=interrupted)
    outputs = RunOutputs(out_dir, scenario, cfg, base=base)
    if rec.net_file is not None:
        outputs.set_network(rec.net_file)
    outputs.extra.update(parts[0]["extra"])
    outputs.network = network_stats(cfg, scenario.duration_s, keep_open=True)
    events, copies = own_events([part["events"] for part in parts])
    critical: dict = {}
    classes: set[str] = set()
    for part in parts:
        s = part["state"]
        state.simulated_s = max(state.simulated_s, s.simulated_s)
        state.analysis_steps += s.analysis_steps
        state.vehicles |= s.vehicles
        state.held_slots += s.held_slots
        state.yield_slots += s.yield_slots
        classes |= part["classes"]
        outputs.network.merge(part["network"])
        for pair, (score, snap) in part["critical"].items():
            if pair not in critical or score > critical[pair][0]:
                critical[pair] = (score, snap)
    if parts and parts[-1]["window"][1] < math.inf:  # an interrupted analysis: what the finished windows cover
        state.simulated_s = min(state.simulated_s, parts[-1]["window"][1] - DT_S)
    best = sorted(critical.values(), key=lambda v: v[0], reverse=True)[:cfg.outputs.critical_pairs]
    outputs.open(state)
    for part in parts:
        outputs.hfttc.write_table(pq.read_table(io.BytesIO(part["hfttc"])))
    events.sort(key=lambda e: (e.end_s, e.begin_s, e.ego, e.foe))
    state.conflicts = outputs.write_events(events)
    summarise(cfg, classes, outputs.extra["domain"], outputs, state)
    outputs.extra["windows"] = {
        "count": len(parts), "edges_s": [p["window"][0] for p in parts],
        "past_end_s": [round(max(0.0, p["ran_to_s"] - p["window"][1]), 3) if p["window"][1] < math.inf else 0.0
                       for p in parts],
        "wall_s": [round(p["wall_s"], 2) for p in parts], "copies_dropped": copies,
        "rule": "events belong to the window they were opened in; each window runs on until they close"}
    outputs.close(state, wall_s, [snap for _, snap in best], complete=interrupted is None)
    return state, outputs


def analyze_windows(source: Source, rec: Recording, scenario: Scenario, out_dir: Path, begin_s: float,
                    end_s: float, count: int, workers: int | None = None, scheduler: str | None = None,
                    on_done: Callable[[int, int], None] | None = None, base=None) -> tuple[RunState, RunOutputs]:
    """Analyse ``[begin_s, end_s)`` of the recording in ``count`` time windows on a local cluster of
    ``workers`` processes (default: one per window, at most the cores) or on ``scheduler``'s workers, and merge
    them into ``out_dir`` (module docstring). ``on_done(finished, total)`` after each window."""
    import os

    from distributed import as_completed

    from sumo_ai2.cluster import dask_client

    wall0 = time.perf_counter()
    windows = plan_windows(begin_s, end_s, count, scenario.analysis.runtime.interval_s)
    workers = workers or max(1, min(len(windows), os.cpu_count() or 1))
    done: dict[int, dict] = {}
    interrupted = None
    with dask_client(workers, scheduler) as client:
        futures = {client.submit(analyze_window, source, scenario, begin_s, end_s, w, pure=False): k
                   for k, w in enumerate(windows)}
        try:
            for fut in as_completed(futures):
                done[futures[fut]] = fut.result()  # a task's error (e.g. a bad file) is raised here
                if on_done is not None:
                    on_done(len(done), len(windows))
        except KeyboardInterrupt:
            client.cancel(list(futures))
            interrupted = "interrupted by the user"
            print(f"sumo-ai2 analyze: interrupted; merging the {len(done)} window(s) finished", file=sys.stderr)
        except BaseException:
            client.cancel(list(futures))
            raise
    prefix = []
    for k in range(len(windows)):  # the finished windows from the first on
        if k not in done:
            break
        prefix.append(done[k])
    if not prefix:
        raise KeyboardInterrupt
    return merge_windows(prefix, scenario, rec, out_dir, time.perf_counter() - wall0, interrupted, base)


__all__ = ["Source", "WindowOutputs", "analyze_window", "analyze_windows", "merge_windows", "own_events",
           "plan_windows"]
