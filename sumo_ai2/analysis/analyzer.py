"""The analyzer of one run: every step's classic measures, every interval's HF-TTC analysis, the events.

An :class:`Analyzer` owns what the analysis needs between steps: the history buffers, the host selector, the
predictor, the road network's grade map, lane paths and candidate relations, the every-step classic monitor
(:mod:`~sumo_ai2.analysis.encounters`), the event tracker and the critical-pair keeper, and writes into the
run's :class:`~sumo_ai2.run.outputs.RunOutputs`. It consumes frames (:class:`~sumo_ai2.sim.state.VehicleFrame`)
and each frame's leaders along the lanes; where they come from (a live libsumo run, :mod:`~sumo_ai2.run.runner`,
or a recorded file, :mod:`~sumo_ai2.run.analyze`) is not its business.

Per analysis step (every ``interval_s``): hosts (vehicles with at least 0.5 s of history that are not parked)
get scenes of their nearest candidate neighbours; vehicles held by a red light or a right of way they must
yield (``signals``, e.g. :class:`~sumo_ai2.sim.signals.SignalReader`) are planned and predicted to stop at the
line; :func:`~sumo_ai2.analysis.step.analyse` gives the HF-TTC distributions, pairs in conflict (and pairs with
an open event) feed the tracker, distributions go to ``hfttc.parquet``, exposure to the network statistics;
events of ended encounters are written.
"""

from __future__ import annotations

import dataclasses
import time
from dataclasses import dataclass, field

import numpy as np

from sumo_ai2.arrays import wrap_angle
from sumo_ai2.errors import UserError
from sumo_ai2.memory import Scratch, release_free_memory, reuse_freed_memory
from sumo_ai2.threads import resolve_threads, set_kernel_threads, tuner_for

from sumo_ai2.analysis import observe
from sumo_ai2.analysis.config import AmbientExtension, Candidates, Distributions
from sumo_ai2.analysis.encounters import ClassicMonitor
from sumo_ai2.analysis.events import EventTracker
from sumo_ai2.analysis.live_scenes import build_live_scenes, frame_leaders, nearest_on_level
from sumo_ai2.analysis.prime import prime
from sumo_ai2.analysis.selection import HostSelector
from sumo_ai2.analysis.step import analyse
from sumo_ai2.clock import DT_S, FUTURE_STEPS, HISTORY_STEPS
from sumo_ai2.analysis.straight_lanes import TrafficLanes
from sumo_ai2.dynamics import Behaviour
from sumo_ai2.dynamics.class_limits import class_limits
from sumo_ai2.dynamics.grade import GradeProfile
from sumo_ai2.dynamics.lane_extend import FramedLanes
from sumo_ai2.sim.candidates import EdgeRelations
from sumo_ai2.sim.grade import grade_ahead_of, routes_ahead
from sumo_ai2.sim.history import HistoryBuffer, HistoryField
from sumo_ai2.sim.junction_links import JunctionLinks
from sumo_ai2.sim.lane_paths import LanePaths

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

    One time window of a longer analysis (``window = (lo, hi)``, :mod:`~sumo_ai2.run.windows`): the analysis
    runs from the start of the analysed span, but up to ``lo`` only the classic monitor's encounters
    (:meth:`classic_step`: they can begin long before an event and set its begin), from ``lo`` fully; what is
    reported (hfttc rows, exposure, critical pairs, counters) is what a whole run reports for the steps in
    ``[lo, hi)``, and the events are those opened then (:class:`~sumo_ai2.analysis.events.EventTracker`),
    kept running past ``hi`` until they close (:attr:`claims_open`), with only the vehicles of those events as
    hosts (a host's scene, plans and predictions do not depend on the other hosts).
    """

    def __init__(self, cfg, predictor, outputs, state: RunState, seed: int, grade_map, signals=None,
                 routes=None, accel_limits=None, window: tuple[float, float] | None = None) -> None:
        reuse_freed_memory()  # each step's temporaries from reused heap pages, not fresh ones (sumo_ai2/memory.py)
        set_kernel_threads(resolve_threads(cfg.predictor.num_threads))  # the kernels take the predictor's count
        self.tuner = tuner_for(cfg.predictor.num_threads)  # auto threads follow the machine's load
        check_frames(predictor, cfg.predictor.checkpoint)
        self.cfg, self.predictor, self.outputs, self.state = cfg, predictor, outputs, state
        self.grade_map = grade_map  # None: no network (a recording without one): flat road, no lane paths
        self.lane_paths = LanePaths(grade_map) if grade_map is not None else None
        self.traffic_lanes = TrafficLanes() if grade_map is None else None  # lanes learnt from the recording
        network = cfg.selection.candidates == Candidates.NETWORK and grade_map is not None
        self.relations = EdgeRelations(grade_map.net) if network else None
        junctions = JunctionLinks(grade_map.net) if cfg.selection.junction_foes and grade_map is not None else None
        self.junctions = junctions if junctions is not None and junctions.active else None
        self.follows_lane = any(Behaviour(b).follows_lane for b in cfg.horizon.behaviours)
        horizon = cfg.horizon
        self.extends_along_lanes = horizon.ambient_extension == AmbientExtension.LANE and horizon.extension_s > 0
        self.history = HistoryBuffer(1024, HISTORY_STEPS)
        self.selector = HostSelector(cfg.selection.hosts, seed)
        self.monitor = ClassicMonitor(cfg.rule.ssm_range_m, cfg.selection.dz_max_m, cfg.rule.ttc_threshold_s,
                                      cfg.rule.drac_threshold_mps2, cfg.rule.pet_threshold_s, cfg.rule.merge_gap_s)
        self.tracker = EventTracker(cfg.rule.merge_gap_s, cfg.rule.p_conflict_level, cfg.rule.ttc_threshold_s,
                                    cfg.rule.drac_threshold_mps2, cfg.rule.pet_threshold_s, encounters=self.monitor,
                                    claim=window)
        self.window = window
        self.critical = CriticalPairs(cfg.outputs.critical_pairs)
        self._scratch = Scratch()  # the predicted modes, reused from step to step
        self.every = max(1, int(round(cfg.runtime.interval_s / DT_S)))
        self.interval_s = self.every * DT_S
        self._previous: set[str] = set()
        self._steps = 0  # analysis steps done (in a time window also those outside it)
        self.classes: set[str] = set()  # vehicle classes seen in the analysed window
        # (frame, yields) -> (held (N,), distance to the stop line (N,)): vehicles held by a red light or by a
        # right of way they must yield (yields: only where the network has junction foes), or None
        self.signals = signals if cfg.horizon.signals else None
        # (ids, current edges) -> each vehicle's route edges after its current one: libsumo's routes in a live
        # run, a recording's own later edges offline (sim/fcd.py RecordedRoutes)
        self.routes = routes or (lambda ids, edges: routes_ahead(ids))
        self._ahead: tuple[float, list] | None = None  # (frame time, every vehicle's route ahead)
        # (frame, host index) -> (accel_max, decel_max) [m/s^2] per host: the vTypes' in a live run
        # (sim/vtype_limits.py), SUMO's class defaults otherwise (dynamics/class_limits.py)
        self.accel_limits = accel_limits or (lambda frame, hosts: class_limits([frame.vclass[h] for h in hosts]))
        prime(self, HISTORY_STEPS)  # the kernels' one-off loading before the analysed window (analysis/prime.py)

    def buffer(self, frame) -> None:
        """Buffer every vehicle's state (every step, warm-up included)."""
        self.history.update(frame)
        if self.traffic_lanes is not None:
            self.traffic_lanes.update(frame)

    def _reports(self, t: float) -> bool:
        """Whether the step at ``t`` is reported (always, but in a time window only inside it)."""
        return self.window is None or self.window[0] - 1e-9 <= t < self.window[1] - 1e-9

    @property
    def claims_open(self) -> bool:
        """Whether an event of this analysis (of its window) is still open."""
        return self.tracker.claims_open()

    def classic_step(self, frame, leader: np.ndarray, gap_m: np.ndarray) -> None:
        """A step before a time window (class docstring): the encounters as :meth:`step` keeps them, no
        observation, no output."""
        ids = set(frame.ids)
        self.monitor.step(frame, leader, gap_m)
        if int(round(frame.time_s / DT_S)) % self.every:
            return
        gone = self._previous - ids
        self.monitor.prune(frame.time_s, gone)
        self._previous = ids

    def step(self, frame, leader: np.ndarray, gap_m: np.ndarray) -> None:
        """One step of the analysed window: classic measures, and on the interval grid the HF-TTC analysis."""
        t = frame.time_s
        ids = set(frame.ids)
        self.tracker.now_s = t
        reports = self._reports(t)
        if reports:
            self.state.vehicles.update(ids)
            self.classes.update(frame.vclass)
            self.outputs.write_frame(frame)
        for obs in self.monitor.step(frame, leader, gap_m):
            self.tracker.observe(obs)
        if int(round(t / DT_S)) % self.every:
            return
        self._tuned_analyse(frame, reports)
        gone = self._previous - ids
        for obs in self.monitor.ended(t, gone):  # measured PET of crossing encounters that ended
            self.tracker.observe(obs)
        self.state.conflicts += self.outputs.write_events(self.tracker.close_stale(t, gone))
        self.monitor.prune(t, gone)
        self._previous = ids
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
        work = self._analyse(frame, reports)
        if work:  # a step without hosts says nothing of the counts' costs
            self.tuner.record(n, time.perf_counter() - tic, work)
        self.state.thread_steps = {str(k): v for k, v in self.tuner.steps.items()}

    def finish(self) -> None:
        """Close every open encounter and write its event."""
        for obs in self.monitor.ended(float("inf")):
            self.tracker.observe(obs)
        self.state.conflicts += self.outputs.write_events(self.tracker.close_all())

    @staticmethod
    def _slot_lanes(ref_all, agents: np.ndarray, batch, length_m: float = 200.0):
        """The lane ahead (``length_m``) of every scene slot's vehicle, in its scene's frame (S x N rows), from
        every vehicle's reference ``ref_all``."""
        n = agents.shape[1]
        slots = ref_all.take(np.maximum(agents, 0).reshape(-1))
        keep = int(round(length_m / slots.ds_m)) + 1
        slots = dataclasses.replace(slots, centre_xy=slots.centre_xy[:, :keep],
                                    valid=slots.valid & (agents.reshape(-1) >= 0))
        return slots.rotated(np.repeat(batch.origin_xy, n, axis=0), np.repeat(batch.origin_heading_rad, n))

    def _routes_all(self, frame) -> list:
        """Every vehicle's route ahead at this frame, looked up once (the junction filter and the physics-only
        lanes both use it)."""
        if self._ahead is None or self._ahead[0] != frame.time_s:
            self._ahead = (frame.time_s, self.routes(list(frame.ids), frame.edge_id))
        return self._ahead[1]

    def _pair_filter(self, frame):
        """``can_meet(h, o)`` over index arrays: related edges (:mod:`~sumo_ai2.sim.candidates`) and, at a shared
        junction, conflicting links (:mod:`~sumo_ai2.sim.junction_links`); None when neither applies."""
        rel, junctions = self.relations, self.junctions
        if rel is None and junctions is None:
            return None
        edges = np.asarray(frame.edge_id, dtype=object)
        index = None if rel is None else rel.index_of(frame.edge_id)  # each vehicle's edge looked up once
        links = None if junctions is None else junctions.links(frame.lane_id, self._routes_all(frame))

        def can_meet(h, o):
            ok = rel.allowed_index(index[h], index[o]) if rel is not None else np.ones(len(h), dtype=bool)
            if links is not None:
                for k in np.nonzero(ok & (edges[h] != edges[o]))[0]:
                    ok[k] = junctions.can_meet(links[h[k]], links[o[k]])
            return ok

        return can_meet

    @staticmethod
    def _oncoming(frame, agents: np.ndarray) -> np.ndarray:
        """(S, N) scene slots driving the other way (headings more than 150 degrees apart) in another lane than
        their host (:func:`~sumo_ai2.analysis.step._oncoming_cap`)."""
        slot = np.maximum(agents, 0)
        host = slot[:, :1]
        heading = np.asarray(frame.heading_rad)
        apart = np.abs(wrap_angle(heading[slot] - heading[host]))
        lanes = np.asarray(frame.lane_id, dtype=object)
        out = (agents >= 0) & (apart > np.radians(150.0)) & (lanes[slot] != lanes[host])
        out[:, 0] = False
        return out

    def _roads(self, frame, hosts: np.ndarray, agents: np.ndarray, batch):
        """The hosts' lanes ahead (None unless a behaviour follows its lane), grade ahead, and every vehicle's lane
        (world frame; None unless something needs it); for the physics-only predictor also each slot's lane.
        Without a network: lanes learnt from the traffic and a flat road."""
        needs_all = getattr(self.predictor, "follows_lanes", False) or self.extends_along_lanes
        ref_all = ahead = None
        if self.grade_map is None:  # lanes learnt from the traffic (analysis/straight_lanes.py)
            if needs_all:
                ref_all = self.traffic_lanes.reference(frame, np.arange(len(frame.ids)))
                lane = ref_all.take(hosts) if self.follows_lane else None
            else:
                lane = self.traffic_lanes.reference(frame, hosts) if self.follows_lane else None
        elif needs_all:  # every vehicle's lane ahead, once: the hosts' plans and the slots' modes share it
            ahead_all = self._routes_all(frame)
            ref_all = self.lane_paths.reference(list(frame.lane_id), frame.xyz_m[:, :2], ahead_all,
                                                length_m=400.0, ds_m=1.0)
            ahead = [ahead_all[h] for h in hosts]
            lane = ref_all.take(hosts) if self.follows_lane else None
        else:
            ahead = self.routes([frame.ids[h] for h in hosts], [frame.edge_id[h] for h in hosts])
            lane = self.lane_paths.reference([frame.lane_id[h] for h in hosts], frame.xyz_m[hosts, :2], ahead,
                                             length_m=400.0, ds_m=1.0) if self.follows_lane else None
        if getattr(self.predictor, "follows_lanes", False):  # physics-only modes along each slot's lane
            self.predictor.slot_lanes = self._slot_lanes(ref_all, agents, batch)
        if self.grade_map is None:  # a flat road
            return lane, GradeProfile(1.0, np.zeros((len(hosts), 401))), ref_all
        return lane, GradeProfile(1.0, grade_ahead_of(self.grade_map, frame, hosts, horizon_m=400.0, step_m=1.0,
                                                      ahead=ahead)), ref_all

    def _extension_lanes(self, ref_all, agents: np.ndarray, batch) -> FramedLanes | None:
        """The slots' lanes for extending ambient modes along them (``ambient_extension = "lane"``), or None."""
        if not self.extends_along_lanes or ref_all is None:
            return None
        return FramedLanes(ref_all, agents, np.asarray(batch.origin_xy, float),
                           np.asarray(batch.origin_heading_rad, float))

    def _analyse(self, frame, reports: bool = True) -> int:
        """One analysis step; returns its work (the scenes' ambient slots, 0 without hosts)."""
        cfg = self.cfg
        self.state.analysis_steps += reports
        states, valid = self.history.window(frame.ids, HISTORY_STEPS)
        # A parked vehicle (lane '') is an obstacle, not a host: it stays an ambient vehicle of the others.
        eligible = (valid.sum(axis=1) >= MIN_HISTORY_STEPS) & (np.asarray(frame.lane_id, dtype=object) != "")
        hosts = self.selector(frame.ids, frame.edge_id, eligible)
        if not reports:  # past a time window's end only its open events' pairs matter (each host's scene is its own)
            keep = self.tracker.claimed_vehicles()
            hosts = hosts[np.fromiter((frame.ids[h] in keep for h in hosts), bool, len(hosts))]
        if hosts.size == 0:
            return 0
        sel = cfg.selection
        agents = nearest_on_level(frame.xyz_m, hosts, sel.radius_m, sel.dz_max_m, sel.max_ambient,
                                  self._pair_filter(frame))
        size = np.column_stack([frame.length_m, frame.width_m])
        lead = frame_leaders(states, valid, frame.length_m, HistoryField.X_M, HistoryField.Y_M, HistoryField.Z_M,
                             HistoryField.HEADING_RAD, HistoryField.SPEED_MPS)
        scenes = build_live_scenes(states, valid, size, frame.ids, agents, HistoryField.X_M, HistoryField.Y_M,
                                   HistoryField.HEADING_RAD, HistoryField.SPEED_MPS,
                                   int(round(frame.time_s / DT_S)), lead_feat=lead)
        host_ids = [frame.ids[h] for h in hosts]
        lane, grade, ref_all = self._roads(frame, hosts, agents, scenes.batch)
        held = stop = None
        if self.signals is not None:  # vehicles held by a red light or a yield stop at the line (sim/signals.py)
            held_v, stop_v = self.signals(frame, yields=self.junctions is not None)
            slot = np.maximum(agents, 0)
            held, stop = np.where(agents >= 0, held_v[slot], False), stop_v[slot]
            by = getattr(self.signals, "held_by", None)  # set by each call (sim/signals.py)
            yielding = held & (by[slot] == "yield") if by is not None else np.zeros_like(held)
            if reports:
                self.state.held_slots += int(held.sum() - yielding.sum())
                self.state.yield_slots += int(yielding.sum())
        res = analyse(scenes, scenes.history[:, 0, :, HistoryField.SLOPE_RAD], self.predictor, cfg, grade=grade,
                      lane=lane, held=held, stop_m=stop, oncoming=self._oncoming(frame, agents),
                      accel_bounds=self.accel_limits(frame, hosts),
                      ambient_lanes=self._extension_lanes(ref_all, agents, scenes.batch), scratch=self._scratch)
        mask = observe.conflict_mask(res, scenes, cfg, self.predictor)
        flagged = mask.copy()  # the HF-TTC values of pairs with an open event (e.g. a classic one) are recorded too
        ids = frame.ids
        involved = self.tracker.open_vehicles()
        if involved:  # only slots whose host and vehicle both have an open event can be an open event's pair
            both = np.fromiter((v in involved for v in ids), bool, len(ids))[np.maximum(scenes.agents, 0)]
            both &= both[:, :1]
            for s, n in zip(*np.nonzero(scenes.batch.agent_mask[:, 1:] & both[:, 1:])):
                if self.tracker.tracks(ids[scenes.agents[s, 0]], ids[scenes.agents[s, n + 1]]):
                    mask[s, n + 1] = True
        for s, n in zip(*np.nonzero(flagged)) if reports else ():
            score = (float(res.p_threshold[s, :, n].max()), -float(res.ttc_s[s, n]))
            pair = tuple(sorted((frame.ids[scenes.agents[s, 0]], frame.ids[scenes.agents[s, n]])))
            if self.critical.would_keep(pair, score):
                self.critical.push(pair, score, lambda s=s, n=n: observe.snapshot(res, scenes, frame, s, n))
        for obs in observe.observations(res, scenes, frame, mask, self.monitor.leader_of,
                                        observe.calibration_in_use(self.predictor, cfg)):
            self.tracker.observe(obs)
        work = int(scenes.batch.agent_mask.sum())
        if not reports:
            return work
        self.outputs.write_distributions(frame.time_s, *observe.distribution_rows(
            res, scenes, frame, cfg.outputs.write_distributions == Distributions.ALL))
        r_lat = 0.5 * (scenes.batch.size_m[:, :1, 1] + scenes.batch.size_m[..., 1]) + cfg.rule.margin_lat_m
        ttc, p_exp = observe.exposure(res, scenes, r_lat, cfg)
        self.outputs.network.add_step(frame.time_s, self.interval_s, host_ids, [frame.edge_id[h] for h in hosts],
                                 [frame.lane_id[h] for h in hosts], ttc, p_exp)
        return work
