"""The streaming analysis of one scenario: step SUMO, buffer histories, analyse, write as it goes.

Every SUMO step (0.1 s, forced so histories are 10 Hz) the states of all vehicles go into the bounded history
buffers and the classic measures of every close pair are evaluated (:mod:`~sumo_ai2.analysis.encounters`).
Every ``interval_s`` the hosts are analysed (:mod:`~sumo_ai2.analysis.step`), pairs in conflict feed the event
tracker, events of ended encounters are written to ``ssm.xml`` at once, distributions go to ``hfttc.parquet`` in
row groups, exposure to the network accumulator. ``summary.json`` is written at the start with
``complete: false`` and rewritten at the end; an interrupted or failed run still closes every file (valid
XML and Parquet) and keeps ``complete: false``.
"""

from __future__ import annotations

import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from sumo_ai2.analysis import observe
from sumo_ai2.analysis.encounters import ClassicMonitor
from sumo_ai2.analysis.events import EventTracker
from sumo_ai2.analysis.live_scenes import build_live_scenes, frame_leaders, nearest_on_level
from sumo_ai2.analysis.outputs import RunOutputs
from sumo_ai2.analysis.scenario import Scenario
from sumo_ai2.analysis.selection import HostSelector
from sumo_ai2.analysis.step import DT_S, analyse
from sumo_ai2.analysis.sumo_ssm import compare_following, ssm_device_args
from sumo_ai2.dynamics import Behaviour
from sumo_ai2.dynamics.grade import GradeProfile
from sumo_ai2.interrupt import StopRequest
from sumo_ai2.sim.grade import GradeMap, grade_ahead_of, routes_ahead
from sumo_ai2.sim.lane_paths import LanePaths
from sumo_ai2.sim.leaders import LeaderReader
from sumo_ai2.sim.history import HistoryBuffer, HistoryField
from sumo_ai2.sim.session import SumoSession
from sumo_ai2.sim.state import FramePuller
from sumo_ai2.sim.sumocfg import read_sumocfg

WARMUP_MIN_S, WARMUP_MAX_S, WARMUP_GROWTH = 60.0, 900.0, 0.02

HISTORY_STEPS = 30
MIN_HISTORY_STEPS = 5
"""Hosts need this many buffered samples (0.5 s) before they are analysed."""


def warmup_done(counts: dict[int, int], t: float, vehicles: int) -> bool:
    """The automatic warm-up's rule (a bare ``.sumocfg`` without ``warmup_s``): every 10 s of simulated time the
    vehicle count is noted; the warm-up ends at the first such time t >= 60 s at which the network holds
    vehicles and at most 2 % more than 60 s before (the count stopped growing), and at 900 s at the latest."""
    if abs(t / 10.0 - round(t / 10.0)) > 1e-6:
        return t >= WARMUP_MAX_S
    counts[int(round(t))] = vehicles
    before = counts.get(int(round(t)) - 60)
    if t >= WARMUP_MAX_S:
        return True
    return t >= WARMUP_MIN_S and before is not None and vehicles > 0 and vehicles <= (1 + WARMUP_GROWTH) * before


@dataclass
class RunState:
    """Counters of a run (what summary.json reports)."""

    simulated_s: float = 0.0
    analysis_steps: int = 0
    conflicts: int = 0
    vehicles: set = field(default_factory=set)
    interrupted: str | None = None
    warmup_s: float | None = None


class _Critical:
    """The K most critical vehicle pairs of the run, each with the snapshot of its most critical step."""

    def __init__(self, k: int):
        self.k = k
        self._best: dict[tuple[str, str], tuple] = {}  # unordered pair -> (score, snapshot)

    def would_keep(self, pair: tuple[str, str], score) -> bool:
        if self.k <= 0:
            return False
        if pair in self._best:
            return score > self._best[pair][0]
        return len(self._best) < self.k or score > min(v[0] for v in self._best.values())

    def push(self, pair: tuple[str, str], score, make) -> None:
        self._best[pair] = (score, make())
        if len(self._best) > self.k:
            del self._best[min(self._best, key=lambda p: self._best[p][0])]

    def best_first(self):
        return [snap for _, snap in sorted(self._best.values(), key=lambda v: v[0], reverse=True)]


def _analysis_step(frame, history, selector, predictor, grade_map, lane_paths, cfg, tracker, outputs, critical,
                   state, interval_s: float):
    state.analysis_steps += 1
    states, valid = history.window(frame.ids, HISTORY_STEPS)
    # A parked vehicle (lane '') is an obstacle, not a host: it stays an ambient vehicle of the others.
    eligible = (valid.sum(axis=1) >= MIN_HISTORY_STEPS) & (np.asarray(frame.lane_id, dtype=object) != "")
    hosts = selector(frame.ids, frame.edge_id, eligible)
    if hosts.size == 0:
        return
    agents = nearest_on_level(frame.xyz_m, hosts, cfg.radius_m, cfg.dz_max_m, cfg.max_ambient)
    size = np.column_stack([frame.length_m, frame.width_m])
    lead = frame_leaders(states, valid, frame.length_m, HistoryField.X_M, HistoryField.Y_M, HistoryField.Z_M,
                         HistoryField.HEADING_RAD, HistoryField.SPEED_MPS)
    scenes = build_live_scenes(states, valid, size, frame.ids, agents, HistoryField.X_M, HistoryField.Y_M,
                               HistoryField.HEADING_RAD, HistoryField.SPEED_MPS,
                               int(round(frame.time_s / DT_S)), lead_feat=lead)
    host_ids = [frame.ids[h] for h in hosts]
    ahead = routes_ahead(host_ids)
    grade = GradeProfile(1.0, grade_ahead_of(grade_map, frame, hosts, horizon_m=400.0, step_m=1.0, ahead=ahead))
    lane = lane_paths.reference([frame.lane_id[h] for h in hosts], frame.xyz_m[hosts, :2], ahead, length_m=400.0,
                                ds_m=1.0) if any(Behaviour(b).follows_lane for b in cfg.behaviours) else None
    res = analyse(scenes, scenes.history[:, 0, :, HistoryField.SLOPE_RAD], predictor, cfg, grade=grade,
                  lane=lane)
    mask = observe.conflict_mask(res, scenes, cfg)
    flagged = mask.copy()  # the HF-TTC values of pairs with an open event (e.g. a classic one) are recorded too
    ids = frame.ids
    for s, n in zip(*np.nonzero(scenes.batch.agent_mask[:, 1:])):
        if tracker.tracks(ids[scenes.agents[s, 0]], ids[scenes.agents[s, n + 1]]):
            mask[s, n + 1] = True
    for s, n in zip(*np.nonzero(flagged)):
        score = (float(res.p_threshold[s, :, n].max()), -float(res.ttc_s[s, n]))
        pair = tuple(sorted((frame.ids[scenes.agents[s, 0]], frame.ids[scenes.agents[s, n]])))
        if critical.would_keep(pair, score):
            critical.push(pair, score, lambda s=s, n=n: observe.snapshot(res, scenes, frame, s, n))
    for obs in observe.observations(res, scenes, frame, mask, tracker.encounters.leader_of):
        tracker.observe(obs)
    outputs.write_distributions(frame.time_s, *observe.distribution_rows(
        res, scenes, frame, cfg.write_distributions == "all"))
    r_lat = 0.5 * (scenes.batch.size_m[:, :1, 1] + scenes.batch.size_m[..., 1]) + cfg.margin_lat_m
    ttc, p_exp = observe.exposure(res, scenes, r_lat, cfg)
    outputs.network.add_step(frame.time_s, interval_s, host_ids, [frame.edge_id[h] for h in hosts],
                             [frame.lane_id[h] for h in hosts], ttc, p_exp)


def _loop(session, scenario, cfg, grade_map, predictor, selector, tracker, outputs, critical, state, progress,
          stop: StopRequest):
    history = HistoryBuffer(1024, HISTORY_STEPS)
    lane_paths = LanePaths(grade_map)
    puller = FramePuller()
    leaders = LeaderReader(cfg.ssm_range_m)
    monitor = tracker.encounters
    every = max(1, int(round(cfg.interval_s / DT_S)))
    duration_steps = int(round(scenario.duration_s / DT_S))
    warmup_s = None if scenario.auto_warmup else cfg.warmup_s
    n_steps = None if warmup_s is None else int(round(warmup_s / DT_S)) + duration_steps
    counts: dict[int, int] = {}  # vehicles every 10 s of the warm-up (auto warm-up)
    previous: set[str] = set()
    k = 0
    while n_steps is None or k < n_steps:
        k += 1
        stop.check()  # a Ctrl-C stops here, between steps, never inside SUMO, torch or a file write
        t = session.step()
        frame = puller()
        history.update(frame)
        state.simulated_s = t
        if progress is not None:
            progress(t)
        if warmup_s is None:
            if warmup_done(counts, t, len(frame.ids)):
                warmup_s, n_steps = t, k - 1 + duration_steps
                state.warmup_s = t
                print(f"warm-up: {t:.0f} s chosen ({len(frame.ids)} vehicles; the count stopped growing"
                      f"{' or the bound was reached' if t >= WARMUP_MAX_S else ''})", file=sys.stderr)
            else:
                continue
        if t < warmup_s - 1e-9:
            continue
        ids = set(frame.ids)
        state.vehicles.update(ids)
        for obs in monitor.step(frame, *leaders(frame.ids)):  # classic measures at every step
            tracker.observe(obs)
        if int(round(t / DT_S)) % every == 0:  # on the interval grid of simulated time
            _analysis_step(frame, history, selector, predictor, grade_map, lane_paths, cfg, tracker, outputs,
                           critical, state, every * DT_S)
            gone = previous - ids
            for obs in monitor.ended(t, gone):  # measured PET of crossing encounters that ended
                tracker.observe(obs)
            state.conflicts += outputs.write_events(tracker.close_stale(t, gone))
            monitor.prune(t, gone)
            previous = ids
        if session.min_expected_vehicles <= 0 and not frame.ids and t > 1.0:
            break


def _adapted(scenario: Scenario, settings) -> dict:
    """What the run took from, and changed in, the user's configuration (summary.json ``extra``)."""
    doc = {"seed": scenario.seed, "seed_source": scenario.seed_source,
           "outputs_redirected": [o for o, _ in settings.outputs if o != "output-prefix"]}
    if settings.step_length_s is not None and abs(settings.step_length_s - DT_S) > 1e-9:
        doc["step_length_s_configured"] = settings.step_length_s
        print(f"{scenario.sumocfg}: step-length {settings.step_length_s} s replaced by {DT_S} s (the analysis "
              "needs 10 Hz histories)", file=sys.stderr)
    if settings.random_seed:
        doc["random_seed_replaced"] = True
    return doc


def run_scenario(scenario: Scenario, out_dir: Path, predictor, progress=None,
                 sumo_ssm_file: Path | None = None) -> tuple[RunState, RunOutputs]:
    """Run and analyse ``scenario`` into ``out_dir``; returns the counters and the (closed) outputs.

    With ``sumo_ssm_file``, SUMO's own SSM device runs on every vehicle in the same simulation, writing there,
    and summary.json gets the agreement of our traditional TTC with SUMO's on following conflicts.

    ``progress`` is called with the simulated time after every SUMO step (e.g. a tqdm update).
    Ctrl-C stops the run cleanly after the current step (:class:`~sumo_ai2.interrupt.StopRequest`; a second
    Ctrl-C aborts at once): files are closed and summary.json says ``complete: false``.
    """
    cfg = scenario.analysis
    state = RunState()
    wall0 = time.perf_counter()
    extra = ssm_device_args(sumo_ssm_file, cfg) if sumo_ssm_file is not None else ()
    if scenario.scale != 1.0:
        extra = (*extra, "--scale", repr(scenario.scale))
    settings = read_sumocfg(scenario.sumocfg)
    extra = (*settings.redirected_outputs(Path(out_dir)), *extra)  # SUMO's own outputs land in the run folder
    session = SumoSession(sumocfg=scenario.sumocfg, seed=scenario.seed, step_length_s=DT_S, extra_args=extra)
    outputs = RunOutputs(out_dir, scenario, cfg)
    monitor = ClassicMonitor(cfg.ssm_range_m, cfg.dz_max_m, cfg.ttc_threshold_s, cfg.drac_threshold_mps2,
                             cfg.pet_threshold_s, cfg.merge_gap_s)
    tracker = EventTracker(cfg.merge_gap_s, cfg.p_conflict_level, cfg.ttc_threshold_s, cfg.drac_threshold_mps2,
                           cfg.pet_threshold_s, encounters=monitor)
    critical = _Critical(cfg.critical_pairs)
    selector = HostSelector(cfg.hosts, scenario.seed)
    error: BaseException | None = None
    with StopRequest() as stop, session:  # a SUMO input error raises here, before any output file exists
        grade_map = GradeMap(session.net_file)
        outputs.set_network(session.net_file)
        outputs.extra["sumo_configuration"] = _adapted(scenario, settings)
        outputs.open(state)
        try:
            _loop(session, scenario, cfg, grade_map, predictor, selector, tracker, outputs, critical, state,
                  progress, stop)
        except KeyboardInterrupt:
            state.interrupted = "interrupted by the user"
        except BaseException as exc:  # still close every file below, then re-raise
            state.interrupted = f"failed: {type(exc).__name__}: {exc}"
            error = exc
    for obs in monitor.ended(float("inf")):
        tracker.observe(obs)
    state.conflicts += outputs.write_events(tracker.close_all())
    if sumo_ssm_file is not None and error is None:
        try:
            outputs.extra["sumo_ssm_comparison"] = compare_following(sumo_ssm_file, outputs.events)
        except Exception as exc:  # a damaged SUMO file must not cost the run its own outputs
            outputs.extra["sumo_ssm_comparison"] = {"error": f"{type(exc).__name__}: {exc}"}
    outputs.close(state, time.perf_counter() - wall0, critical.best_first(),
                  complete=state.interrupted is None)
    if error is not None:
        raise error
    return state, outputs
