"""The analyzer of one run: every step's classic measures, every interval's HF-TTC analysis, the events.

An :class:`Analyzer` owns what the analysis needs between steps: the history buffers, the host selector, the
predictor, the road reader (:class:`~sumo_ai2.sim.roads.NetworkRoads` with a network,
:class:`~sumo_ai2.analysis.learnt_roads.LearntRoads` without), the every-step classic monitor
(:mod:`~sumo_ai2.analysis.encounters`), the event tracker and the critical-pair keeper, and writes into the
run's :class:`~sumo_ai2.run.outputs.RunOutputs`. It consumes frames (:class:`~sumo_ai2.sim.state.VehicleFrame`)
and each frame's leaders along the lanes; where they come from (a live libsumo run, :mod:`~sumo_ai2.run.runner`,
or a recorded file, :mod:`~sumo_ai2.run.analyze`) is not its business.

Per analysis step (every ``interval_s``, :meth:`Analyzer._analyse`), in named steps: the hosts (vehicles with
at least 0.5 s of history that are not parked, :meth:`~Analyzer._hosts`), the step's road context (one
:class:`~sumo_ai2.records.road_context.RoadContext`), the scenes of their nearest neighbours that can meet them
(:meth:`~Analyzer._scenes`), :func:`~sumo_ai2.analysis.step.analyse` (the HF-TTC distributions; vehicles held
at a stop line are planned and predicted to stop there), the critical pairs (:meth:`~Analyzer._keep_critical`),
the pairs in conflict and those with an open event (:meth:`~Analyzer._open_event_mask`) to the tracker, and the
outputs (:meth:`~Analyzer._write`: distributions to ``hfttc.parquet``, exposure to the network statistics).
Events of ended encounters are written.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

from sumo_ai2.errors import UserError
from sumo_ai2.memory import Scratch, release_free_memory, reuse_freed_memory
from sumo_ai2.threads import resolve_threads, set_kernel_threads, tuner_for

from sumo_ai2.analysis import observe
from sumo_ai2.analysis.config import Distributions
from sumo_ai2.analysis.encounters import ClassicMonitor
from sumo_ai2.analysis.events import EventTracker
from sumo_ai2.analysis.learnt_roads import LearntRoads
from sumo_ai2.analysis.live_scenes import nearest_on_level, scenes_from_history
from sumo_ai2.analysis.prime import prime
from sumo_ai2.analysis.selection import HostSelector
from sumo_ai2.analysis.step import analyse, follows_lanes
from sumo_ai2.clock import DT_S, FUTURE_STEPS, HISTORY_STEPS
from sumo_ai2.records.road_context import HoldReason
from sumo_ai2.sim.history import HistoryBuffer

TRIM_EVERY_S = 60.0
"""Freed heap memory is handed back to the OS this often (simulated seconds of analysis; sumo_ai2/memory.py)."""
MIN_HISTORY_STEPS = 5
"""Hosts need this many buffered samples (0.5 s) before they are analysed."""


def check_frames(predictor, name: str) -> None:
    """A learnt predictor must use the analysis' frames: 0.1 s steps, ``HISTORY_STEPS`` of history and
    ``FUTURE_STEPS`` predicted (a one-line UserError naming the checkpoint otherwise)."""
    cfg = getattr(getattr(predictor, "model", None), "cfg", None)
    if cfg is None:  # the physics-only predictor
        return
    got = (round(cfg.dt_s, 9), cfg.hist_steps, cfg.fut_steps)
    if got != (DT_S, HISTORY_STEPS, FUTURE_STEPS):
        raise UserError(f"checkpoint {name}: frames of {got[0]} s with {got[1]} history and {got[2]} predicted "
                        f"steps; the analysis uses {DT_S} s, {HISTORY_STEPS} and {FUTURE_STEPS}")


@dataclass
class RunState:
    """Counters of a run (what summary.json reports)."""

    simulated_s: float = 0.0
    analysis_steps: int = 0
    conflicts: int = 0
    vehicles: set = field(default_factory=set)
    interrupted: str | None = None
    warmup_s: float | None = None
    held_slots: int = 0  # scene slots planned to stop at a red light
    yield_slots: int = 0  # scene slots planned to stop at a line where they must yield
    persons_max: int = 0  # most persons (pedestrians, passengers) in the network at once: never analysed
    # wall time [s] of the analysed window's steps (SUMO stepping, state reads and analysis; no warm-up, no
    # report), from the start of its first step to the end of its last; the window's first simulated time [s]
    window_wall_s: float = 0.0
    window_begin_s: float | None = None
    # analysis steps run at each thread count when auto threads follow the load (threads.ThreadTuner), or None
    thread_steps: dict | None = None


class CriticalPairs:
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

    def scored(self) -> dict:
        """``{pair: (score, snapshot)}`` of the pairs kept."""
        return dict(self._best)

    def best_first(self):
        return [snap for _, snap in sorted(self._best.values(), key=lambda v: v[0], reverse=True)]


class Analyzer:
    """The analysis of one run (module docstring).

    Use: ``buffer(frame)`` after every simulation step (warm-up included), ``step(frame, leader, gap)`` after
    every step of the analysed window, ``finish()`` at the end (also after an interruption).

    ``roads``: the run's road reader, ``context(frame, hosts, host_lanes, vehicle_lanes) -> RoadContext``
    (:class:`~sumo_ai2.sim.roads.NetworkRoads`), or None: lanes learnt from the traffic on a flat road
    (:class:`~sumo_ai2.analysis.learnt_roads.LearntRoads`, a recording without a network).

    One time window of a longer analysis (``window = (lo, hi)``, :mod:`~sumo_ai2.run.windows`): the analysis
    runs from the start of the analysed span, but up to ``lo`` only the classic monitor's encounters
    (:meth:`classic_step`: they can begin long before an event and set its begin), from ``lo`` fully; what is
    reported (hfttc rows, exposure, critical pairs, counters) is what a whole run reports for the steps in
    ``[lo, hi)``, and the events are those opened then (:class:`~sumo_ai2.analysis.events.EventTracker`),
    kept running past ``hi`` until they close (:attr:`claims_open`), with only the vehicles of those events as
    hosts (a host's scene, plans and predictions do not depend on the other hosts).
    """

    def __init__(self, cfg, predictor, outputs, state: RunState, seed: int, roads=None,
                 window: tuple[float, float] | None = None) -> None:
        reuse_freed_memory()  # each step's temporaries from reused heap pages, not fresh ones (sumo_ai2/memory.py)
        set_kernel_threads(resolve_threads(cfg.predictor.num_threads))  # the kernels take the predictor's count
        self.tuner = tuner_for(cfg.predictor.num_threads)  # auto threads follow the machine's load
        check_frames(predictor, cfg.predictor.checkpoint)
        self.cfg, self.predictor, self.outputs, self.state = cfg, predictor, outputs, state
        self.roads = roads if roads is not None else LearntRoads()
        # which lanes the step needs: the hosts' (a behaviour follows its lane) and every vehicle's (a predictor
        # that follows lanes, or modes extended along lanes)
        self.needs_host_lanes = cfg.horizon.follows_lane
        self.needs_vehicle_lanes = follows_lanes(predictor) or cfg.horizon.extends_along_lanes
        self.history = HistoryBuffer(1024, HISTORY_STEPS)
        self.selector = HostSelector(cfg.selection.hosts, seed)
        self.monitor = ClassicMonitor(cfg.rule, cfg.selection.dz_max_m)
        self.tracker = EventTracker(cfg.rule, encounters=self.monitor, claim=window)
        self.window = window
        self.critical = CriticalPairs(cfg.outputs.critical_pairs)
        self._scratch = Scratch()  # the predicted modes, reused from step to step
        self.steps_per_analysis = max(1, int(round(cfg.runtime.interval_s / DT_S)))  # simulation steps
        self.interval_s = self.steps_per_analysis * DT_S
        self._ids_before: set[str] = set()  # the vehicles of the last analysis step
        self._now_s = -float("inf")  # the time of the last analysed frame [s]
        self._steps = 0  # analysis steps done (in a time window also those outside it)
        self.classes: set[str] = set()  # vehicle classes seen in the analysed window
        prime(cfg, predictor, self.roads)  # the kernels' one-off loading before the analysed window

    def buffer(self, frame) -> None:
        """Buffer every vehicle's state, and what the road reader learns from it (every step, warm-up included)."""
        self.history.update(frame)
        self.roads.update(frame)

    def _reports(self, t: float) -> bool:
        """Whether the step at ``t`` is reported (always, but in a time window only inside it)."""
        return self.window is None or self.window[0] - 1e-9 <= t < self.window[1] - 1e-9

    @property
    def claims_open(self) -> bool:
        """Whether an event of this analysis (of its window) is still open."""
        return self.tracker.claims_open()

    def _on_grid(self, t: float) -> bool:
        """Whether the frame at ``t`` [s] is an analysis step (every ``interval_s``)."""
        return int(round(t / DT_S)) % self.steps_per_analysis == 0

    def classic_step(self, frame, leader: np.ndarray, gap_m: np.ndarray) -> None:
        """A step before a time window (class docstring): the encounters as :meth:`step` keeps them, no
        observation, no output."""
        ids = set(frame.ids)
        self.monitor.step(frame, leader, gap_m)
        if not self._on_grid(frame.time_s):
            return
        self.monitor.prune(frame.time_s, self._ids_before - ids)
        self._ids_before = ids

    def step(self, frame, leader: np.ndarray, gap_m: np.ndarray) -> None:
        """One step of the analysed window: classic measures, and on the interval grid the HF-TTC analysis."""
        t = frame.time_s
        ids = set(frame.ids)
        self._now_s = t
        reports = self._reports(t)
        if reports:
            self.state.vehicles.update(ids)
            self.classes.update(frame.vclass)
            self.outputs.write_frame(frame)
        for obs in self.monitor.step(frame, leader, gap_m):
            self.tracker.observe(obs, t)
        if not self._on_grid(t):
            return
        self._tuned_analyse(frame, reports)
        gone = self._ids_before - ids
        for obs in self.monitor.ended(t, gone):  # measured PET of crossing encounters that ended
            self.tracker.observe(obs, t)
        self.state.conflicts += self.outputs.write_events(self.tracker.close_stale(t, gone))
        self.monitor.prune(t, gone)
        self._ids_before = ids
        self._steps += 1
        if self._steps % max(1, int(round(TRIM_EVERY_S / self.interval_s))) == 0:
            release_free_memory()  # fragmentation, not a leak: without it RSS ratchets up over an hour

    def _tuned_analyse(self, frame, reports: bool) -> None:
        """:meth:`_analyse`, at the thread count the tuner chooses when auto threads follow the load."""
        if self.tuner is None:
            self._analyse(frame, reports)
            return
        n = self.tuner.next_count()
        set_kernel_threads(n)
        self.predictor.num_threads = n  # torch's, set by the predictor at each call
        tic = time.perf_counter()
        slots = self._analyse(frame, reports)
        if slots:  # a step without hosts says nothing of the counts' costs
            self.tuner.record(n, time.perf_counter() - tic, slots)
        self.state.thread_steps = {str(k): v for k, v in self.tuner.steps.items()}

    def finish(self) -> None:
        """Close every open encounter and write its event."""
        for obs in self.monitor.ended(float("inf")):
            self.tracker.observe(obs, self._now_s)
        self.state.conflicts += self.outputs.write_events(self.tracker.close_all())

    def _analyse(self, frame, reports: bool = True) -> int:
        """One analysis step (module docstring); returns its work: the scenes' slots (0 without hosts)."""
        self.state.analysis_steps += reports
        states, valid = self.history.window(frame.ids, HISTORY_STEPS)
        hosts = self._hosts(frame, valid, reports)
        if hosts.size == 0:
            return 0
        roads = self.roads.context(frame, hosts, self.needs_host_lanes, self.needs_vehicle_lanes)
        scenes = self._scenes(frame, states, valid, hosts, roads.can_meet)
        res = analyse(scenes, roads, self.predictor, self.cfg, self._scratch)
        conflicts = observe.conflict_mask(res, scenes, self.cfg, self.predictor)
        if reports:
            self._keep_critical(frame, scenes, res, conflicts)
        observed = conflicts | self._open_event_mask(frame, scenes)
        for obs in observe.observations(res, scenes, frame, observed, self.monitor.leader_of,
                                        observe.calibration_in_use(self.predictor, self.cfg)):
            self.tracker.observe(obs, frame.time_s)
        if reports:
            self._write(frame, hosts, scenes, res)
        return int(scenes.batch.agent_mask.sum())

    def _hosts(self, frame, valid: np.ndarray, reports: bool) -> np.ndarray:
        """(S,) frame rows of this step's hosts: selected vehicles with ``MIN_HISTORY_STEPS`` of history that
        are not parked (a parked vehicle, lane '', is an obstacle: it stays an ambient vehicle of the others)."""
        eligible = (valid.sum(axis=1) >= MIN_HISTORY_STEPS) & (frame.lane_array != "")
        hosts = self.selector(frame.ids, frame.edge_id, eligible)
        if not reports:  # past a time window's end only its open events' pairs matter (each host's scene is its own)
            keep = self.tracker.claimed_vehicles()
            hosts = hosts[np.fromiter((frame.ids[h] in keep for h in hosts), bool, len(hosts))]
        return hosts

    def _scenes(self, frame, states: np.ndarray, valid: np.ndarray, hosts: np.ndarray, can_meet):
        """The hosts' scenes: their nearest same-level neighbours that can meet them (``can_meet`` of the road
        context, None: any), from the history window ``states`` (V, T_h, F), ``valid`` (V, T_h)."""
        sel = self.cfg.selection
        agents = nearest_on_level(frame.xyz_m, hosts, sel.radius_m, sel.dz_max_m, sel.max_ambient, can_meet)
        return scenes_from_history(states, valid, frame.length_m, frame.width_m, frame.ids, agents,
                                   int(round(frame.time_s / DT_S)))

    def _open_event_mask(self, frame, scenes) -> np.ndarray:
        """(S, N) the slots whose (host, vehicle) pair has an open event: their HF-TTC values are recorded too
        (e.g. of an event a classic measure opened)."""
        mask = np.zeros(scenes.agents.shape, bool)
        involved = self.tracker.open_vehicles()
        if not involved:
            return mask
        ids = frame.ids
        # only slots whose host and vehicle both have an open event can be an open event's pair
        both = np.fromiter((v in involved for v in ids), bool, len(ids))[np.maximum(scenes.agents, 0)]
        both &= both[:, :1]
        for s, n in zip(*np.nonzero(scenes.batch.agent_mask[:, 1:] & both[:, 1:])):
            if self.tracker.tracks(ids[scenes.agents[s, 0]], ids[scenes.agents[s, n + 1]]):
                mask[s, n + 1] = True
        return mask

    def _keep_critical(self, frame, scenes, res, conflicts: np.ndarray) -> None:
        """Offer the step's pairs in conflict to the critical-pair keeper (scored by their largest
        P(HF-TTC <= threshold), then their shortest 2-D TTC)."""
        for s, n in zip(*np.nonzero(conflicts)):
            score = (float(res.p_threshold[s, :, n].max()), -float(res.ttc_s[s, n]))
            pair = tuple(sorted((frame.ids[scenes.agents[s, 0]], frame.ids[scenes.agents[s, n]])))
            if self.critical.would_keep(pair, score):
                self.critical.push(pair, score, lambda s=s, n=n: observe.snapshot(res, scenes, frame, s, n))

    def _write(self, frame, hosts: np.ndarray, scenes, res) -> None:
        """A reported step's outputs: the distributions, the exposure of every host, the held slots' counts."""
        cfg = self.cfg
        self.outputs.write_distributions(frame.time_s, *observe.distribution_rows(
            res, scenes, frame, cfg.outputs.write_distributions == Distributions.ALL))
        ttc, p_exp = observe.exposure(res, scenes, res.r_lat_size_m, cfg)
        self.outputs.network.add_step(frame.time_s, self.interval_s, [frame.ids[h] for h in hosts],
                                      [frame.edge_id[h] for h in hosts], [frame.lane_id[h] for h in hosts], ttc,
                                      p_exp, frame.speed_mps[hosts])
        if res.hold is not None:
            self.state.held_slots += int((res.hold == HoldReason.RED).sum())
            self.state.yield_slots += int((res.hold == HoldReason.YIELD).sum())
