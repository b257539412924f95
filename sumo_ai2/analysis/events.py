"""Merging conflict observations into conflict events: one record per encounter of a vehicle pair.

Observations come from two sources: the HF-TTC analysis every ``interval_s`` (pairs whose P(conflict) exceeds
the level) and the classic measures at every simulation step (:mod:`~sumo_ai2.analysis.encounters`: lane TTC,
DRAC, 2-D TTC and measured PET past their thresholds). Both directions of a pair (a as host with b ambient, and
b as host with a ambient) feed the same event, keyed by the sorted pair. An event lasts as long as its
encounter (the pair in range, :meth:`~sumo_ai2.analysis.encounters.ClassicMonitor.span`, or observed); it is
written when the encounter ends and only if it was flagged: by the HF-TTC rule, or classically (lane TTC <
``ttc_threshold_s``, DRAC > ``drac_threshold_mps2`` or PET < ``pet_threshold_s``, SUMO's device rule). The
2-D TTC alone does not flag (see :mod:`~sumo_ai2.analysis.encounters`).

The event's **most critical step** is the one with the highest P(conflict) (ties: the lower lane TTC); its
host becomes the event's ego, and the event keeps the HF-TTC distributions of that step. Extremes (minimum lane
TTC, minimum 2-D TTC, maximum DRAC, minimum PET) keep their own times, positions (the ego's centre) and ego
speeds, as SUMO's SSM device does, and exist only where the measure passed its threshold (``NA`` otherwise).

Conflict type (stored once on the event, SSAM's three classes) from the lanes and headings at the reference
observation (the minimum lane TTC, else the minimum 2-D TTC, else the most critical step): rear-end when one
vehicle is the other's leader along its lanes, or both are in the same lane heading within 30 degrees;
crossing when the headings differ by more than 80 degrees; lane change otherwise (different lanes: a lane
change or a merge). SSAM types by the angle alone, which calls two cars side by side in adjacent lanes
"rear-end".

SSAM's per-conflict measures: MaxS (largest speed of either vehicle), DeltaS (|v_ego - v_foe| at tMinTTC),
DR (the ego's first deceleration), MaxD (its largest deceleration), MaxDeltaV (the larger vehicle speed change
of a perfectly inelastic collision at tMinTTC, with masses taken proportional to the footprint area length x
width - a documented approximation; SSAM uses fixed class masses).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from sumo_ai2.analysis.config import ConflictRule
from sumo_ai2.analysis.rule import rule_probability
from sumo_ai2.records.schema import (BehaviourDistribution, ConflictEvent, ConflictType, Criterion, EncounterType, MeasurePoint,
                                    NA_POINT)
from sumo_ai2.records.ssam import CROSSING_MIN_DEG, REAR_END_MAX_DEG, conflict_angle_deg


@dataclass(frozen=True)
class PairObservation:
    """One (host, ambient) pair in conflict at one analysis step (world frame, SI).

    Attributes:
        time_s: analysis time. host, ambient: ids.
        host_xyz_m, amb_xyz_m: (3,) centres. host_heading_rad, amb_heading_rad. host_vel_mps, amb_vel_mps:
            (2,).
        host_accel_mps2: host acceleration (negative = braking). host_size_m, amb_size_m: (2,) [length, width].
        edge, lane, lane_pos_m: where the host is.
        ambient_ahead: the ambient is ahead of the host along the host heading.
        ttc_s: lane TTC [s] (inf when neither leads the other along its lanes, or opening); drac_mps2 [m/s^2]
            (0 when undefined); pet_s: measured PET [s] (NaN when undefined); ttc_2d_s: constant-velocity 2-D
            TTC [s] (inf when undefined). An HF-TTC observation carries none of them (the every-step classic
            observations do).
        behaviours: (B,) names. hfttc_s, prob: (B, M). p_threshold: (B,) P(HF-TTC <= threshold); B = 0 for a
            classic observation.
        following: one vehicle is the other's leader along its lanes. amb_lane: the ambient's lane.
    """

    time_s: float
    host: str
    ambient: str
    host_xyz_m: np.ndarray
    amb_xyz_m: np.ndarray
    host_heading_rad: float
    amb_heading_rad: float
    host_vel_mps: np.ndarray
    amb_vel_mps: np.ndarray
    host_accel_mps2: float
    host_size_m: np.ndarray
    amb_size_m: np.ndarray
    edge: str
    lane: str
    lane_pos_m: float
    ambient_ahead: bool
    ttc_s: float
    drac_mps2: float
    pet_s: float
    behaviours: tuple[str, ...] = ()
    hfttc_s: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    prob: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    p_threshold: np.ndarray = field(default_factory=lambda: np.zeros(0))
    ttc_2d_s: float = math.inf
    following: bool = False
    amb_lane: str = ""
    recalibration: object = None  # the map of P(conflict) in use (sumo_ai2/predict/recalibration.py), or None

    @property
    def score(self) -> tuple[float, float]:
        return self.p_conflict, -float(self.ttc_s)

    @property
    def p_conflict(self) -> float:
        """The conflict rule's P(conflict) (:func:`~sumo_ai2.analysis.rule.rule_probability`); 0 for a classic
        observation."""
        return float(rule_probability(self.p_threshold, calibration=self.recalibration)) if len(self.p_threshold) else 0.0


def conflict_type(o: PairObservation) -> str:
    """SSAM's conflict class of an observation from its lanes and headings (module docstring)."""
    angle = float(conflict_angle_deg(o.host_heading_rad, o.amb_heading_rad))
    if o.following or (o.lane and o.lane == o.amb_lane and angle < REAR_END_MAX_DEG):
        return ConflictType.REAR_END.value
    if angle > CROSSING_MIN_DEG:
        return ConflictType.CROSSING.value
    return ConflictType.LANE_CHANGE.value


def encounter_code(kind: str, ambient_ahead: bool) -> int:
    """SUMO encounter type of the ego (host) from the conflict class and who leads."""
    if kind == "rear-end":
        return int(EncounterType.FOLLOWING_FOLLOWER if ambient_ahead else EncounterType.FOLLOWING_LEADER)
    if kind == "crossing":
        return int(EncounterType.CROSSING_FOLLOWER if ambient_ahead else EncounterType.CROSSING_LEADER)
    return int(EncounterType.MERGING_FOLLOWER if ambient_ahead else EncounterType.MERGING_LEADER)


def _ego_view(o: PairObservation, ego: str):
    """(ego centre (3,), ego speed, foe ahead of the ego) of an observation made from either vehicle."""
    if o.host == ego:
        return o.host_xyz_m, float(np.hypot(*o.host_vel_mps)), o.ambient_ahead
    return o.amb_xyz_m, float(np.hypot(*o.amb_vel_mps)), not o.ambient_ahead


def _point(o: PairObservation, value: float, ego: str) -> MeasurePoint:
    """A measure's extreme as SUMO writes it: the ego's position, encounter type and speed at that time."""
    xyz, speed, foe_ahead = _ego_view(o, ego)
    return MeasurePoint(o.time_s, float(xyz[0]), float(xyz[1]), float(xyz[2]),
                        encounter_code(conflict_type(o), foe_ahead), float(value), speed)


def _ego_lane(o: PairObservation, ego: str) -> str:
    return o.lane if o.host == ego else o.amb_lane


@dataclass(frozen=True)
class Thresholds:
    """Where each measure makes a conflict and becomes that encounter's reported extreme (SUMO's defaults)."""

    p_level: float = 0.5
    ttc_s: float = 3.0
    drac_mps2: float = 3.0
    pet_s: float = 2.0


@dataclass
class _Open:
    opened_s: float  # the tracker's clock when the event was opened (a window's claim: see EventTracker)
    begin_s: float
    last_s: float
    worst: PairObservation
    first: PairObservation
    last: PairObservation
    min_ttc: tuple[float, PairObservation] | None = None
    min_ttc_2d: tuple[float, PairObservation] | None = None
    max_drac: tuple[float, PairObservation] | None = None
    min_pet: tuple[float, PairObservation] | None = None
    min_hf: dict[str, float] = field(default_factory=dict)
    max_p: float = 0.0
    p_now: float = 0.0  # P(conflict) of the latest HF-TTC observation (classic ones carry none)
    max_speed: float = 0.0
    first_decel: dict[str, float] = field(default_factory=dict)
    max_decel: dict[str, float] = field(default_factory=dict)
    hf_flagged: bool = False
    classic_flagged: bool = False

    def add(self, o: PairObservation, thr: Thresholds) -> None:
        if o.time_s >= self.last_s:
            self.last_s, self.last = o.time_s, o
        if o.time_s < self.begin_s:
            self.begin_s, self.first = o.time_s, o
        # an exact tie of the two vehicles' views of one step makes the smaller id the ego, so that the order of
        # the vehicles in a frame (SUMO's live list, a file's rows) does not choose it
        w = self.worst
        if o.score > w.score or (o.score == w.score and o.time_s == w.time_s and o.host < w.host):
            self.worst = o
        if o.ttc_s < thr.ttc_s and (self.min_ttc is None or o.ttc_s < self.min_ttc[0]):
            self.min_ttc = (o.ttc_s, o)
        if o.ttc_2d_s < thr.ttc_s and (self.min_ttc_2d is None or o.ttc_2d_s < self.min_ttc_2d[0]):
            self.min_ttc_2d = (o.ttc_2d_s, o)
        if o.drac_mps2 > thr.drac_mps2 and (self.max_drac is None or o.drac_mps2 > self.max_drac[0]):
            self.max_drac = (o.drac_mps2, o)
        if o.pet_s < thr.pet_s and (self.min_pet is None or o.pet_s < self.min_pet[0]):
            self.min_pet = (o.pet_s, o)
        for b, row in zip(o.behaviours, o.hfttc_s):
            self.min_hf[b] = min(self.min_hf.get(b, math.inf), float(np.min(row, initial=math.inf)))
        self.max_p = max(self.max_p, o.p_conflict)
        if len(o.p_threshold):
            self.p_now = o.p_conflict
        self.max_speed = max(self.max_speed, float(np.hypot(*o.host_vel_mps)), float(np.hypot(*o.amb_vel_mps)))
        if o.host_accel_mps2 < 0:
            self.first_decel.setdefault(o.host, -o.host_accel_mps2)
            self.max_decel[o.host] = max(self.max_decel.get(o.host, 0.0), -o.host_accel_mps2)
        self.hf_flagged |= o.p_conflict > thr.p_level
        self.classic_flagged |= bool(o.ttc_s < thr.ttc_s or o.drac_mps2 > thr.drac_mps2 or o.pet_s < thr.pet_s)

    def event(self, span: tuple[float, float] | None = None) -> ConflictEvent:
        w = self.worst
        ego, foe = w.host, w.ambient
        ref = next((m[1] for m in (self.min_ttc, self.min_ttc_2d) if m is not None), w)
        dv = np.asarray(ref.host_vel_mps) - np.asarray(ref.amb_vel_mps)
        if ref.host != ego:
            dv = -dv
        m_h, m_a = float(np.prod(ref.host_size_m)), float(np.prod(ref.amb_size_m))
        dv_abs = float(np.hypot(*dv))
        max_dv = max(m_a / (m_h + m_a), m_h / (m_h + m_a)) * dv_abs if m_h + m_a > 0 else math.nan
        dists = tuple(BehaviourDistribution(b, w.time_s, w.hfttc_s[k], w.prob[k])
                      for k, b in enumerate(w.behaviours))
        place = ref if _ego_lane(ref, ego) else w
        begin, end = self.begin_s, self.last_s
        if span is not None:
            begin, end = min(begin, span[0]), max(end, span[1])

        def point(m):
            return _point(m[1], m[0], ego) if m else NA_POINT

        return ConflictEvent(
            begin_s=begin, end_s=end, ego=ego, foe=foe,
            min_ttc=point(self.min_ttc), max_drac=point(self.max_drac), pet=point(self.min_pet),
            min_ttc_2d=point(self.min_ttc_2d),
            max_speed_mps=self.max_speed, delta_speed_mps=dv_abs,
            initial_decel_mps2=self.first_decel.get(ego, 0.0), max_decel_mps2=self.max_decel.get(ego, 0.0),
            max_delta_v_mps=max_dv,
            conflict_angle_deg=float(conflict_angle_deg(ref.host_heading_rad, ref.amb_heading_rad)),
            conflict_type=conflict_type(ref),
            first_xy_m=tuple(map(float, _ego_view(self.first, ego)[0][:2])),
            last_xy_m=tuple(map(float, _ego_view(self.last, ego)[0][:2])),
            edge=place.edge if place.host == ego else _ego_lane(place, ego).rpartition("_")[0],
            lane=_ego_lane(place, ego), lane_pos_m=place.lane_pos_m if place.host == ego else math.nan,
            z_m=float(_ego_view(place, ego)[0][2]),
            min_hfttc_s=dict(self.min_hf), max_p_conflict=self.max_p, distributions=dists,
            criterion=Criterion.of(self.hf_flagged, self.classic_flagged).value,
        )


class EventTracker:
    """Open conflict events keyed by vehicle pair (module docstring).

    An event ends when its pair has not been observed, nor been in range of the ``encounters`` monitor (a
    :class:`~sumo_ai2.analysis.encounters.ClassicMonitor`, or None: observations only), for more than
    ``merge_gap_s``, or when one of its vehicles left. Events flagged by neither definition are dropped.

    Time windows (a sharded analysis, :mod:`~sumo_ai2.run.windows`): with ``claim = (lo, hi)`` only the events
    *opened* at a clock ``now_s`` (the time of the frame that observed them, :meth:`observe`) in ``[lo, hi)`` are
    returned; :meth:`claims_open` says whether such an event is still open (the window then runs on).

    ``rule``: the :class:`~sumo_ai2.analysis.config.ConflictRule` (``merge_gap_s``, ``p_conflict_level`` and the
    TTC, DRAC and PET thresholds; None: its defaults).
    """

    def __init__(self, rule: ConflictRule | None = None, encounters=None, claim: tuple[float, float] | None = None):
        rule = rule if rule is not None else ConflictRule()
        self.merge_gap_s = float(rule.merge_gap_s)
        self.thresholds = Thresholds(float(rule.p_conflict_level), float(rule.ttc_threshold_s),
                                     float(rule.drac_threshold_mps2), float(rule.pet_threshold_s))
        self.encounters = encounters
        self.claim = claim
        self._open: dict[tuple[str, str], _Open] = {}

    def __len__(self) -> int:
        return len(self._open)

    def observe(self, o: PairObservation, now_s: float | None = None) -> None:
        """Add an observation to its pair's event, opened now if it has none; ``now_s``: the time of the frame
        that observed it [s] (a window's claim; None: the observation's own time)."""
        key = (o.host, o.ambient) if o.host < o.ambient else (o.ambient, o.host)
        ev = self._open.get(key)
        if ev is None:
            opened = o.time_s if now_s is None else now_s
            ev = self._open[key] = _Open(opened, o.time_s, o.time_s, o, o, o)
        ev.add(o, self.thresholds)

    def tracks(self, a: str, b: str) -> bool:
        """Whether the pair has an open event (its HF-TTC values are then recorded at every analysis step)."""
        return ((a, b) if a < b else (b, a)) in self._open

    def open_vehicles(self) -> set[str]:
        """The vehicles of the open events."""
        return {v for key in self._open for v in key}

    def live(self) -> tuple[dict[str, float], list[ConflictEvent]]:
        """What the live view draws now: (vehicle -> the largest P(conflict) of its open pairs' latest HF-TTC
        observations; the flagged open events as they would be written now)."""
        risk: dict[str, float] = {}
        for ev in self._open.values():
            for vid in (ev.last.host, ev.last.ambient):
                risk[vid] = max(risk.get(vid, 0.0), ev.p_now)
        return risk, [ev.event() for ev in self._open.values() if ev.hf_flagged or ev.classic_flagged]

    def _span(self, key) -> tuple[float, float] | None:
        return None if self.encounters is None else self.encounters.span(*key)

    def _claims(self, ev: _Open) -> bool:
        return self.claim is None or self.claim[0] <= ev.opened_s < self.claim[1]

    def claims_open(self) -> bool:
        """Whether an event this tracker claims (class docstring) is still open."""
        return any(self._claims(ev) for ev in self._open.values())

    def claimed_vehicles(self) -> set[str]:
        """The vehicles of the open events this tracker claims."""
        return {v for key, ev in self._open.items() if self._claims(ev) for v in key}

    def _done(self, keys) -> list[ConflictEvent]:
        out = []
        for k in sorted(keys):
            ev = self._open.pop(k)
            if (ev.hf_flagged or ev.classic_flagged) and self._claims(ev):
                out.append(ev.event(self._span(k)))
        return out

    def close_stale(self, now_s: float, gone: set[str] | frozenset = frozenset()) -> list[ConflictEvent]:
        """Events whose encounter ended by ``now_s`` (class docstring), or of vehicles that left."""
        done = []
        for k, ev in self._open.items():
            span = self._span(k)
            last = ev.last_s if span is None else max(ev.last_s, span[1])
            if now_s - last > self.merge_gap_s + 1e-9 or k[0] in gone or k[1] in gone:
                done.append(k)
        return self._done(done)

    def close_all(self) -> list[ConflictEvent]:
        return self._done(list(self._open))
