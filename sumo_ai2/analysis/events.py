"""Merging conflict steps into conflict events: one record per vehicle pair, no ego/foe duplicates.

A pair observed in conflict at consecutive analysis steps (gaps up to ``merge_gap_s``) is one event. Both
directions (a as host with b ambient, and b as host with a ambient) feed the same event, keyed by the sorted
pair. The event's **most critical step** is the one with the highest P(HF-TTC <= threshold) over the behaviour
hypotheses (ties: the lower constant-velocity TTC); its host becomes the event's ego, and the event keeps the
HF-TTC distributions of that step. Extremes (minimum TTC, maximum DRAC, minimum PET) keep their own times,
positions (the ego's centre) and ego speeds, as SUMO's SSM device does.

SSAM's per-conflict measures: MaxS (largest speed of either vehicle), DeltaS (|v_ego - v_foe| at tMinTTC),
DR (the ego's first deceleration), MaxD (its largest deceleration), MaxDeltaV (the larger vehicle speed change
of a perfectly inelastic collision at tMinTTC, with masses taken proportional to the footprint area length x
width - a documented approximation; SSAM uses fixed class masses).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from sumo_ai2.analysis.rule import rule_probability
from sumo_ai2.report.schema import (BehaviourDistribution, ConflictEvent, EncounterType, MeasurePoint, NA_POINT)
from sumo_ai2.report.ssam import conflict_angle_deg, ssam_conflict_type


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
        ttc_s, drac_mps2, pet_s: constant-velocity measures (inf / 0 / NaN when undefined).
        behaviours: (B,) names. hfttc_s, prob: (B, M). p_threshold: (B,) P(HF-TTC <= threshold).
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
    behaviours: tuple[str, ...]
    hfttc_s: np.ndarray
    prob: np.ndarray
    p_threshold: np.ndarray

    @property
    def score(self) -> tuple[float, float]:
        return self.p_conflict, -float(self.ttc_s)

    @property
    def p_conflict(self) -> float:
        """The conflict rule's P(conflict) (:func:`~sumo_ai2.analysis.rule.rule_probability`)."""
        return float(rule_probability(self.p_threshold))


def encounter_code(angle_deg: float, ambient_ahead: bool) -> int:
    """SUMO encounter type of the ego (host) from the SSAM angle class and who leads."""
    kind = ssam_conflict_type(angle_deg)[()]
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
    angle = float(conflict_angle_deg(o.host_heading_rad, o.amb_heading_rad))
    xyz, speed, foe_ahead = _ego_view(o, ego)
    return MeasurePoint(o.time_s, float(xyz[0]), float(xyz[1]), float(xyz[2]),
                        encounter_code(angle, foe_ahead), float(value), speed)


@dataclass
class _Open:
    begin_s: float
    last_s: float
    worst: PairObservation
    first: PairObservation
    last: PairObservation
    min_ttc: tuple[float, PairObservation] | None = None
    max_drac: tuple[float, PairObservation] | None = None
    min_pet: tuple[float, PairObservation] | None = None
    min_hf: dict[str, float] = field(default_factory=dict)
    max_p: float = 0.0
    max_speed: float = 0.0
    first_decel: dict[str, float] = field(default_factory=dict)
    max_decel: dict[str, float] = field(default_factory=dict)
    hf_flagged: bool = False
    classic_flagged: bool = False

    def add(self, o: PairObservation) -> None:
        self.last_s = o.time_s
        self.last = o
        if o.score > self.worst.score:
            self.worst = o
        if math.isfinite(o.ttc_s) and (self.min_ttc is None or o.ttc_s < self.min_ttc[0]):
            self.min_ttc = (o.ttc_s, o)
        if o.drac_mps2 > 0 and (self.max_drac is None or o.drac_mps2 > self.max_drac[0]):
            self.max_drac = (o.drac_mps2, o)
        if math.isfinite(o.pet_s) and (self.min_pet is None or o.pet_s < self.min_pet[0]):
            self.min_pet = (o.pet_s, o)
        for b, row in zip(o.behaviours, o.hfttc_s):
            self.min_hf[b] = min(self.min_hf.get(b, math.inf), float(np.min(row, initial=math.inf)))
        self.max_p = max(self.max_p, o.p_conflict)
        self.max_speed = max(self.max_speed, float(np.hypot(*o.host_vel_mps)), float(np.hypot(*o.amb_vel_mps)))
        if o.host_accel_mps2 < 0:
            self.first_decel.setdefault(o.host, -o.host_accel_mps2)
            self.max_decel[o.host] = max(self.max_decel.get(o.host, 0.0), -o.host_accel_mps2)

    def event(self) -> ConflictEvent:
        w = self.worst
        ego, foe = w.host, w.ambient
        ref = self.min_ttc[1] if self.min_ttc else w
        dv = np.asarray(ref.host_vel_mps) - np.asarray(ref.amb_vel_mps)
        if ref.host != ego:
            dv = -dv
        m_h, m_a = float(np.prod(ref.host_size_m)), float(np.prod(ref.amb_size_m))
        dv_abs = float(np.hypot(*dv))
        max_dv = max(m_a / (m_h + m_a), m_h / (m_h + m_a)) * dv_abs if m_h + m_a > 0 else math.nan
        dists = tuple(BehaviourDistribution(b, w.time_s, w.hfttc_s[k], w.prob[k])
                      for k, b in enumerate(w.behaviours))
        return ConflictEvent(
            begin_s=self.begin_s, end_s=self.last_s, ego=ego, foe=foe,
            min_ttc=_point(self.min_ttc[1], self.min_ttc[0], ego) if self.min_ttc else NA_POINT,
            max_drac=_point(self.max_drac[1], self.max_drac[0], ego) if self.max_drac else NA_POINT,
            pet=_point(self.min_pet[1], self.min_pet[0], ego) if self.min_pet else NA_POINT,
            max_speed_mps=self.max_speed, delta_speed_mps=dv_abs,
            initial_decel_mps2=self.first_decel.get(ego, 0.0), max_decel_mps2=self.max_decel.get(ego, 0.0),
            max_delta_v_mps=max_dv,
            conflict_angle_deg=float(conflict_angle_deg(ref.host_heading_rad, ref.amb_heading_rad)),
            first_xy_m=tuple(map(float, _ego_view(self.first, ego)[0][:2])),
            last_xy_m=tuple(map(float, _ego_view(self.last, ego)[0][:2])),
            edge=w.edge, lane=w.lane, lane_pos_m=w.lane_pos_m, z_m=float(w.host_xyz_m[2]),
            min_hfttc_s=dict(self.min_hf), max_p_conflict=self.max_p, distributions=dists,
            criterion="both" if self.hf_flagged and self.classic_flagged else
            "classic_ttc" if self.classic_flagged else "hfttc",
        )


class EventTracker:
    """Open conflict events keyed by vehicle pair; closes those not seen for more than ``merge_gap_s``.

    An observation counts for the HF-TTC definition when its P(conflict) (:mod:`~sumo_ai2.analysis.rule`)
    exceeds ``p_level``, for the classic one when its constant-velocity TTC is at most ``ttc_threshold_s``; each
    event records which (``ConflictEvent.criterion``).
    """

    def __init__(self, merge_gap_s: float, p_level: float = 0.5, ttc_threshold_s: float = 3.0):
        self.merge_gap_s = float(merge_gap_s)
        self.p_level, self.ttc_threshold_s = float(p_level), float(ttc_threshold_s)
        self._open: dict[tuple[str, str], _Open] = {}

    def __len__(self) -> int:
        return len(self._open)

    def observe(self, o: PairObservation) -> None:
        key = (o.host, o.ambient) if o.host < o.ambient else (o.ambient, o.host)
        ev = self._open.get(key)
        if ev is None:
            ev = self._open[key] = _Open(o.time_s, o.time_s, o, o, o)
        ev.add(o)
        ev.hf_flagged |= o.p_conflict > self.p_level
        ev.classic_flagged |= bool(o.ttc_s <= self.ttc_threshold_s)

    def close_stale(self, now_s: float, gone: set[str] | frozenset = frozenset()) -> list[ConflictEvent]:
        """Events last seen more than ``merge_gap_s`` before ``now_s``, or of vehicles that left."""
        done = [k for k, ev in self._open.items()
                if now_s - ev.last_s > self.merge_gap_s + 1e-9 or k[0] in gone or k[1] in gone]
        return [self._open.pop(k).event() for k in sorted(done)]

    def close_all(self) -> list[ConflictEvent]:
        return [self._open.pop(k).event() for k in sorted(self._open)]
