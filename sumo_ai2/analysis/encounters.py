"""Classic measures at every simulation step (0.1 s), and the encounters they belong to, as SUMO's SSM device.

HF-TTC is evaluated every ``interval_s``; the classic measures are evaluated at **every** SUMO step, so a
minimum between two analysis steps is not lost (SUMO's device and SSAM also work at the simulation step).

Encounter (SUMO's): two vehicles on the same level (|dz| <= ``dz_max_m``) whose centres are within
``range_m`` (50 m, the device's default range), or of which one is the other's leader along its lanes within
that gap. It begins at the first step the pair is in range and ends at the last; a pair out of range (and not
observed by the HF-TTC analysis) for more than ``gap_s`` has ended, as has a pair one of whose vehicles left.

Measures at each step, each reported only where it passes its threshold (as the device does: a TTC above
3 s is not that encounter's "minimum TTC"):
- **lane TTC** (SUMO's TTC): follower to its leader along the lanes (:class:`~sumo_ai2.sim.leaders.LeaderReader`,
  SUMO's own leader search): TTC = gap / (v_F - v_L) while closing (:func:`~sumo_ai2.safety.ttc_1d`; gap <= 0
  gives 0), conflict while TTC < ``ttc_threshold_s``;
- **DRAC** of the same follower: (v_F - v_L)^2 / (2 gap) (:func:`~sumo_ai2.safety.drac`), conflict while
  > ``drac_threshold_mps2``; undefined (never ``inf``) at gap <= 0;
- **2-D TTC**: constant-velocity oriented boxes (:func:`~sumo_ai2.safety.ttc_rectangles`) of every pair in
  range. Reported (``minTTC2D``) when < ``ttc_threshold_s`` but it does **not** make a conflict by itself:
  extrapolating a lane-keeping sway along the heading crosses into the next lane (measured on the incident
  scenario: 51 of 53 such adjacent-lane pairs never entered each other's lane);
- **PET** (measured, as SUMO's and SSAM's PET): for pairs whose headings differ by 30 to 150 degrees at some
  step (crossing paths; oncoming traffic runs on parallel paths), the recorded centre paths of the encounter
  are kept and, when it ends, PET is computed on them (:func:`~sumo_ai2.safety.pet_from_paths`: the second vehicle's front reaching the first crossing
  point of the two paths minus the first vehicle's rear leaving it); conflict while < ``pet_threshold_s``.
  Converging lanes at smaller angles (on-ramp merges) are covered by the lane TTC once the vehicles share a
  lane, as in SUMO.

Each step returns the :class:`~sumo_ai2.analysis.events.PairObservation` s of the pairs past a threshold (no
HF-TTC part); the event tracker merges them with the HF-TTC observations into one event per encounter.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from scipy.spatial import cKDTree

from sumo_ai2.analysis.config import ConflictRule, Selection
from sumo_ai2.analysis.events import PairObservation
from sumo_ai2.clock import DT_S
from sumo_ai2.records.ssam import conflict_angle_deg
from sumo_ai2.safety import drac, pet_from_paths, ttc_1d, ttc_rectangles

CROSSING_MIN_DEG = 30.0
CROSSING_MAX_DEG = 150.0
"""Pairs whose headings differ by more than ``CROSSING_MIN_DEG`` and less than this at some step keep their paths
for the measured PET (near-opposite headings are oncoming traffic on parallel paths)."""

_SHIFT = np.int64(1 << 32)


@dataclass
class _Run:
    """Contiguous samples (every step) of a crossing pair: the low-uid vehicle first."""

    t0: float
    rows: list = field(default_factory=list)  # per step: (x_a, y_a, z_a, h_a, v_a, x_b, y_b, z_b, h_b, v_b)


@dataclass
class _Static:
    """What an observation needs of a vehicle that is not in the current frame's arrays."""

    vid: str
    length_m: float
    width_m: float


class ClassicMonitor:
    """Every-step classic measures and encounter spans (module docstring).

    Use: ``observations = monitor.step(frame, leader, gap)`` after every SUMO step; ``monitor.span(a, b)``
    gives an encounter's (begin_s, last_s); ``monitor.ended(now_s, gone)`` the PET observations of encounters
    that ended (call before the event tracker closes them); ``monitor.prune(now_s, gone)`` forgets them.

    ``rule``: the :class:`~sumo_ai2.analysis.config.ConflictRule` (encounter range ``ssm_range_m``, the TTC, DRAC
    and PET thresholds, ``merge_gap_s``; None: its defaults); ``dz_max_m``: vehicles further apart vertically
    are on different levels [m] (None: :class:`~sumo_ai2.analysis.config.Selection`'s default).
    """

    def __init__(self, rule: ConflictRule | None = None, dz_max_m: float | None = None):
        rule = rule if rule is not None else ConflictRule()
        self.range_m, self.gap_s = float(rule.ssm_range_m), float(rule.merge_gap_s)
        self.dz_max_m = float(dz_max_m if dz_max_m is not None else Selection().dz_max_m)
        self.ttc_threshold_s = float(rule.ttc_threshold_s)
        self.drac_threshold_mps2 = float(rule.drac_threshold_mps2)
        self.pet_threshold_s = float(rule.pet_threshold_s)
        self._uid: dict[str, int] = {}
        self._next_uid = 0
        self._vid: dict[int, _Static] = {}
        self._begin: dict[int, float] = {}
        self._last: dict[int, float] = {}
        self._runs: dict[int, list[_Run]] = {}
        self.leader_of: dict[str, str] = {}  # the current step's leader along the lanes of each vehicle

    # ---- keys ---------------------------------------------------------------------------------------------
    def _uids(self, frame) -> np.ndarray:
        uid = self._uid
        out = np.empty(len(frame.ids), dtype=np.int64)
        for k, vid in enumerate(frame.ids):
            u = uid.get(vid)
            if u is None:
                u = uid[vid] = self._next_uid
                self._next_uid += 1
                self._vid[u] = _Static(vid, float(frame.length_m[k]), float(frame.width_m[k]))
            out[k] = u
        return out

    def _key(self, a: str, b: str) -> int | None:
        ua, ub = self._uid.get(a), self._uid.get(b)
        if ua is None or ub is None:
            return None
        return int(min(ua, ub) * _SHIFT + max(ua, ub))

    def span(self, a: str, b: str) -> tuple[float, float] | None:
        """(begin_s, last_s) of the pair's current encounter, None if it has none."""
        key = self._key(a, b)
        if key is None or key not in self._last:
            return None
        return self._begin[key], self._last[key]

    # ---- one step -----------------------------------------------------------------------------------------
    def step(self, frame, leader: np.ndarray, gap_m: np.ndarray) -> list[PairObservation]:
        """Measures of this step (module docstring); returns the observations past a threshold."""
        n = len(frame.ids)
        self.leader_of = {frame.ids[k]: frame.ids[leader[k]] for k in np.nonzero(leader >= 0)[0]}
        if n < 2:
            return []
        t = float(frame.time_s)
        uid = self._uids(frame)
        xyz = frame.xyz_m
        pairs = cKDTree(xyz[:, :2]).query_pairs(self.range_m, output_type="ndarray")
        pairs = pairs[np.abs(xyz[pairs[:, 0], 2] - xyz[pairs[:, 1], 2]) <= self.dz_max_m]
        fol = np.nonzero((leader >= 0) & (gap_m <= self.range_m))[0]
        lead = leader[fol]
        keys = np.concatenate([np.minimum(uid[pairs[:, 0]], uid[pairs[:, 1]]) * _SHIFT
                               + np.maximum(uid[pairs[:, 0]], uid[pairs[:, 1]]),
                               np.minimum(uid[fol], uid[lead]) * _SHIFT + np.maximum(uid[fol], uid[lead])])
        key_list = keys.tolist()
        new = set(key_list).difference(self._begin)
        self._begin.update(dict.fromkeys(new, t))
        self._last.update(dict.fromkeys(key_list, t))
        heading, speed = frame.heading_rad, frame.speed_mps
        vel = speed[:, None] * np.column_stack([np.cos(heading), np.sin(heading)])
        size = np.column_stack([frame.length_m, frame.width_m])
        i, j = pairs[:, 0], pairs[:, 1]
        # 2-D TTC only where it can be finite: centres closing, or boxes within reach of touching now
        rel = xyz[j, :2] - xyz[i, :2]
        reach = 0.5 * (np.hypot(size[i, 0], size[i, 1]) + np.hypot(size[j, 0], size[j, 1]))
        live = (np.einsum("ij,ij->i", rel, vel[j] - vel[i]) < 0) | (np.einsum("ij,ij->i", rel, rel) <= reach**2)
        ci, cj = i[live], j[live]
        ttc2 = ttc_rectangles(xyz[ci, :2], heading[ci], vel[ci], size[ci], xyz[cj, :2], heading[cj], vel[cj],
                              size[cj])
        fin = ttc2 < np.inf
        ttc2_of = {(int(a), int(b)): float(v) for a, b, v in zip(ci[fin], cj[fin], ttc2[fin])}
        dv = speed[fol] - speed[lead]
        lane_ttc = ttc_1d(gap_m[fol], dv)
        # gap <= 0 (the boxes touch along the lane): TTC 0 as SUMO writes it; DRAC has no meaning there (no inf)
        lane_drac = np.where(gap_m[fol] > 0, drac(np.maximum(gap_m[fol], 1e-9), dv), 0.0)
        out = []
        seen = set()
        for f, l, tt, dr in zip(fol, lead, lane_ttc, lane_drac):
            if tt < self.ttc_threshold_s or dr > self.drac_threshold_mps2:
                pair2d = ttc2_of.get((min(f, l), max(f, l)), math.inf)
                out.append(self._observation(frame, vel, int(f), int(l), True, float(tt), pair2d, float(dr)))
                seen.add((min(f, l), max(f, l)))
        for (a, b), tt in ttc2_of.items():
            if tt < self.ttc_threshold_s and (a, b) not in seen:
                rel = xyz[b, :2] - xyz[a, :2]
                b_ahead = rel @ np.array([math.cos(heading[a]), math.sin(heading[a])]) > 0
                host, amb = (a, b) if b_ahead else (b, a)  # the one behind is the host, as for a follower
                following = self.leader_of.get(frame.ids[host]) == frame.ids[amb]
                out.append(self._observation(frame, vel, host, amb, following, math.inf, tt, 0.0))
        self._record_crossing(frame, uid, i, j, t)
        return out

    def _observation(self, frame, vel, h: int, a: int, following: bool, lane_ttc: float, ttc2d: float,
                     drac_v: float) -> PairObservation:
        """A classic observation from host ``h`` (the follower, or the one behind) of ambient ``a`` ahead."""
        return PairObservation(
            time_s=float(frame.time_s), host=frame.ids[h], ambient=frame.ids[a], host_xyz_m=frame.xyz_m[h].copy(),
            amb_xyz_m=frame.xyz_m[a].copy(), host_heading_rad=float(frame.heading_rad[h]),
            amb_heading_rad=float(frame.heading_rad[a]), host_vel_mps=vel[h].copy(), amb_vel_mps=vel[a].copy(),
            host_accel_mps2=float(frame.accel_mps2[h]), host_size_m=np.array([frame.length_m[h], frame.width_m[h]]),
            amb_size_m=np.array([frame.length_m[a], frame.width_m[a]]), edge=frame.edge_id[h],
            lane=frame.lane_id[h], lane_pos_m=float(frame.lane_pos_m[h]), ambient_ahead=True, ttc_s=lane_ttc,
            drac_mps2=drac_v, pet_s=math.nan, ttc_2d_s=ttc2d, following=following, amb_lane=frame.lane_id[a])

    def _record_crossing(self, frame, uid, i, j, t: float) -> None:
        """Append this step's sample to the paths of crossing pairs (and of pairs that crossed before)."""
        angle = conflict_angle_deg(frame.heading_rad[i], frame.heading_rad[j])
        ui, uj = uid[i], uid[j]
        keys = np.minimum(ui, uj) * _SHIFT + np.maximum(ui, uj)
        runs = self._runs
        crossing = (angle > CROSSING_MIN_DEG) & (angle < CROSSING_MAX_DEG)
        known = np.fromiter((k in runs for k in keys.tolist()), bool, keys.size) if runs else np.zeros(keys.size, bool)
        xyz, h, v = frame.xyz_m, frame.heading_rad, frame.speed_mps
        for k in np.nonzero(crossing | known)[0]:
            a, b = (i[k], j[k]) if ui[k] < uj[k] else (j[k], i[k])
            row = (xyz[a, 0], xyz[a, 1], xyz[a, 2], h[a], v[a], xyz[b, 0], xyz[b, 1], xyz[b, 2], h[b], v[b])
            lst = runs.setdefault(int(keys[k]), [])
            if lst and abs(lst[-1].t0 + len(lst[-1].rows) * DT_S - t) < 1e-6:
                lst[-1].rows.append(row)
            else:
                lst.append(_Run(t, [row]))

    # ---- ends of encounters -------------------------------------------------------------------------------
    def _stale(self, now_s: float, gone) -> list[int]:
        gone_uid = {self._uid[v] for v in gone if v in self._uid}
        limit = now_s - self.gap_s - 1e-9
        return [k for k, last in self._last.items()
                if last < limit or (gone_uid and (k // _SHIFT in gone_uid or k % _SHIFT in gone_uid))]

    def ended(self, now_s: float, gone=frozenset()) -> list[PairObservation]:
        """PET observations (< ``pet_threshold_s``) of the crossing encounters that have ended by ``now_s``."""
        out = []
        self._ended = (now_s, frozenset(gone), self._stale(now_s, gone))
        for key in self._ended[2]:
            for run in self._runs.get(key, ()):
                obs = self._pet(key, run)
                if obs is not None:
                    out.append(obs)
        return out

    def prune(self, now_s: float, gone=frozenset()) -> None:
        """Forget the encounters that have ended and the vehicles that left."""
        cached = getattr(self, "_ended", None)
        stale = cached[2] if cached and cached[:2] == (now_s, frozenset(gone)) else self._stale(now_s, gone)
        self._ended = None
        for key in stale:
            for d in (self._begin, self._last, self._runs):
                d.pop(key, None)
        for vid in gone:
            u = self._uid.pop(vid, None)
            if u is not None:
                self._vid.pop(u, None)

    def _pet(self, key: int, run: _Run) -> PairObservation | None:
        rows = np.asarray(run.rows, float)
        if len(rows) < 2:
            return None
        sa, sb = self._vid.get(key // _SHIFT), self._vid.get(key % _SHIFT)
        if sa is None or sb is None:
            return None
        pet = float(pet_from_paths(rows[:, 0:2], rows[:, 5:7], DT_S, sa.length_m, sb.length_m))
        if not pet < self.pet_threshold_s:
            return None
        # the moment of the measure (SUMO's ego view): the second vehicle's centre passing the crossing point
        d = rows[:, None, 0:2] - rows[None, :, 5:7]
        ia, ib = np.unravel_index(np.argmin(np.einsum("ijk,ijk->ij", d, d)), d.shape[:2])
        second_is_b = ib >= ia
        k = int(max(ia, ib))
        (h, sh), (a, sa2) = ((5, sb), (0, sa)) if second_is_b else ((0, sa), (5, sb))
        r = rows[k]
        vel = lambda o: r[o + 4] * np.array([math.cos(r[o + 3]), math.sin(r[o + 3])])  # noqa: E731
        return PairObservation(
            time_s=round(run.t0 + k * DT_S, 9), host=sh.vid, ambient=sa2.vid, host_xyz_m=r[h:h + 3].copy(),
            amb_xyz_m=r[a:a + 3].copy(), host_heading_rad=float(r[h + 3]), amb_heading_rad=float(r[a + 3]),
            host_vel_mps=vel(h), amb_vel_mps=vel(a), host_accel_mps2=math.nan,
            host_size_m=np.array([sh.length_m, sh.width_m]), amb_size_m=np.array([sa2.length_m, sa2.width_m]),
            edge="", lane="", lane_pos_m=math.nan, ambient_ahead=False, ttc_s=math.inf, drac_mps2=0.0,
            pet_s=pet, ttc_2d_s=math.inf, following=False)
