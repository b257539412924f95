"""One analysis step: host plans, conditioned predictions, HF-TTC distributions and classic measures.

For S hosts (scenes of N slots, slot 0 the host), B behaviour hypotheses, M modes, T = 50 steps of 0.1 s and
E extension steps:

1. host plans per behaviour over the horizon and the extension, with the grade profile ahead of the host and,
   for the road-aware behaviours, the host's lane ahead (``plan_hosts``)                -> (S, B, 51 + E, 4)
2. HGT predictions of every slot conditioned on each plan's first 5 s                   -> (S, B, N, M, 50, 2)
3. HF-TTC of every (host, slot, behaviour, mode) with size-based thresholds             -> (S, B, N, M)
4. pair-modes without a breach that can still reach each other are extended past the horizon: the ambient
   modes with their last controls (paper eq. state_space_horizon; on a flat road, a documented
   simplification), the host by its own plan's extension; their HF-TTC is looked for there -> 51 + E samples
5. the constant-velocity 2-D TTC of oriented boxes of the same pairs (the classic score of the scenes: critical
   pairs, exposure, validation)                                                         -> (S, N)
   The classic measures of the conflict records (lane TTC, DRAC, PET, 2-D TTC) are evaluated at every
   simulation step instead (:mod:`~sumo_ai2.analysis.encounters`).

Everything is in the scene frame (host at the origin heading +x); nothing here touches SUMO.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from sumo_ai2.clock import DT_S, FUTURE_STEPS
from sumo_ai2.dynamics import Behaviour, LaneReference, plan_hosts
from sumo_ai2.dynamics.class_limits import limit_acceleration
from sumo_ai2.dynamics.extend import extension
from sumo_ai2.dynamics.lane_extend import FramedLanes
from sumo_ai2.dynamics.reach import reachable
from sumo_ai2.dynamics.stopping import stop_profile
from sumo_ai2.records.road_context import RoadContext
from sumo_ai2.safety import default_thresholds, hf_ttc, p_conflict, ttc_rectangles
from sumo_ai2.safety.hfttc import hf_ttc_rows



@dataclass(frozen=True)
class StepResult:
    """Per-step arrays (scene frame). Invalid slots hold inf / NaN / 0.

    Attributes:
        behaviours: the B behaviour names.
        host_plans: (S, B, 51 + E, 4) host states [x, y, heading, speed] (extended past the horizon).
        modes_xy: (S, B, N, M, 51, 2) float32 ambient modes within the horizon (t0 prepended; with a ``scratch``
            a view valid until the next step; the host and empty rows hold no path).
        prob: (S, B, N, M) mode probabilities.
        incidence: (S, N, N) hypergraph incidence.
        hfttc_s: (S, B, N, M) HF-TTC [s] (inf = no breach).
        p_threshold: (S, B, N) P(HF-TTC <= conflict threshold).
        p_horizon: (S, B, N) P(HF-TTC within the extended horizon).
        ttc_s: (S, N) constant-velocity 2-D TTC [s].
        lon_m, lat_m: (S, N) ambient offsets at t0 in the host frame [m].
        r_lat_size_m: (S, N) size-based lateral threshold (W_i + W_j) / 2 + ``margin_lat_m`` [m] (before the
            oncoming cap): the lane band of the exposure.
        hold: (S, N) int8 :class:`~sumo_ai2.records.road_context.HoldReason` of each slot's vehicle, or None
            (nobody can be held).
    """

    behaviours: tuple[str, ...]
    host_plans: np.ndarray
    modes_xy: np.ndarray
    prob: np.ndarray
    incidence: np.ndarray
    hfttc_s: np.ndarray
    p_threshold: np.ndarray
    p_horizon: np.ndarray
    ttc_s: np.ndarray
    lon_m: np.ndarray
    lat_m: np.ndarray
    r_lat_size_m: np.ndarray
    hold: np.ndarray | None


def host_plans(host_hist: np.ndarray, host_valid: np.ndarray, slope_hist: np.ndarray, behaviours, grade,
               self_predictor, n_steps: int = FUTURE_STEPS, lane: LaneReference | None = None) -> np.ndarray:
    """(S, B, n_steps + 1, 4) plans of every behaviour; ``grade`` is a callable of distance (S, ...) or None;
    ``lane`` the hosts' lanes ahead in the scene frame (None: no lane known, the paper forms)."""
    return plan_hosts(host_hist, DT_S, n_steps, behaviours, lane=lane, grade=grade, self_predictor=self_predictor,
                      history_grade_rad=np.nan_to_num(slope_hist), valid=host_valid)


def classic_measures(batch) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Constant-velocity 2-D TTC [s] of host vs. each slot at t0 (inf for the host and padding), and the slots'
    offsets (lon, lat) [m] in the host frame; three (S, N) arrays."""
    pos = batch.hist_xy[:, :, -1].astype(float)  # (S, N, 2)
    head = batch.agent_heading_rad[:, :, -1].astype(float)
    speed = batch.agent_speed_mps[:, :, -1].astype(float)
    vel = speed[..., None] * np.stack([np.cos(head), np.sin(head)], -1)
    size = batch.size_m.astype(float)
    ttc = ttc_rectangles(pos[:, :1], head[:, :1], vel[:, :1], size[:, :1], pos, head, vel, size)
    return np.where(batch.ambient_mask, ttc, np.inf), pos[..., 0], pos[..., 1]


def _stops(batch, held: np.ndarray, stop_m: np.ndarray, t_s: np.ndarray):
    """(scene, slot) indices of held vehicles, their distance and speed stopping at the line (K, T), their
    current positions (K, 2) and headings (K,) in the scene frame (:func:`~sumo_ai2.dynamics.stopping.
    stop_profile`)."""
    s_idx, n_idx = np.nonzero(held)
    speed = np.asarray(batch.agent_speed_mps, float)[s_idx, n_idx, -1]
    dist, v = stop_profile(speed, stop_m[s_idx, n_idx], t_s)
    return s_idx, n_idx, dist, v, np.asarray(batch.hist_xy, float)[s_idx, n_idx, -1], \
        np.asarray(batch.agent_heading_rad, float)[s_idx, n_idx, -1]


def _hold_hosts(plans: np.ndarray, batch, held_host: np.ndarray, stop_m: np.ndarray) -> None:
    """A host held by a red light stops at its line under every behaviour (in place; host frame: along +x)."""
    hosts, _, dist, v, _, _ = _stops(batch, held_host[:, None], stop_m[:, :1], np.arange(1, plans.shape[2]) * DT_S)
    plans[hosts, :, 1:, 0] = dist[:, None]
    plans[hosts, :, 1:, 1:3] = 0.0
    plans[hosts, :, 1:, 3] = v[:, None]


def _hold_slots(traj_xy: np.ndarray, batch, held: np.ndarray, stop_m: np.ndarray) -> None:
    """A held ambient slot's modes (every behaviour and mode) stop at its line along its heading (in place)."""
    s_idx, n_idx, dist, _, p0, heading = _stops(batch, held, stop_m, np.arange(1, traj_xy.shape[-2] + 1) * DT_S)
    u = np.stack([np.cos(heading), np.sin(heading)], -1)
    traj_xy[s_idx, :, n_idx] = (p0[:, None] + dist[..., None] * u[:, None])[:, None, None]


def follows_lanes(predictor) -> bool:
    """Whether ``predictor`` lays its modes along each slot's lane (its ``predict`` then takes ``lanes``, e.g.
    :class:`~sumo_ai2.predict.physics.PhysicsPredictor`); a learnt predictor does not."""
    return bool(getattr(predictor, "follows_lanes", False))


def analyse(scenes, roads: RoadContext, predictor, config, scratch=None) -> StepResult:
    """Run steps 1-5 on one step's scenes (see module docstring).

    Args:
        scenes: :class:`~sumo_ai2.analysis.live_scenes.LiveScenes` (its ``agents`` index the frame rows of
            ``roads``; its ``host_slope_rad`` (S, T_h) is the hosts' road slope history [rad]).
        roads: the step's :class:`~sumo_ai2.records.road_context.RoadContext`: the hosts' grade and lanes ahead
            (plans along them), their acceleration bounds (every plan's speed profile is kept within them,
            :func:`~sumo_ai2.dynamics.class_limits.limit_acceleration`), the vehicles held at a stop line (held
            hosts' plans and held slots' modes stop at it: :func:`_hold_hosts`, :func:`_hold_slots`), the
            slots driving the other way (:func:`_oncoming_cap`) and every vehicle's lane (a predictor that
            follows lanes gets each slot's; with ``ambient_extension = "lane"`` modes are extended along them,
            :func:`~sumo_ai2.dynamics.lane_extend.lane_extension`, else by their last controls); per scene slot
            through :meth:`~sumo_ai2.records.road_context.RoadContext.at_slots`.
        predictor: a :class:`sumo_ai2.predict.api.Predictor` (or one with its ``prepare``, ``self_predictor``
            and ``predict``, e.g. :class:`~sumo_ai2.predict.physics.PhysicsPredictor`).
        config: :class:`~sumo_ai2.analysis.config.AnalysisConfig`.
        scratch: a :class:`~sumo_ai2.memory.Scratch` that holds the predicted modes from step to step (the
            result's ``modes`` is then a view of it, valid until the next step), or None (a new array).
    """
    batch, horizon = scenes.batch, config.horizon
    n_ext = int(round(horizon.extension_s / DT_S))
    slots = roads.at_slots(scenes.agents, batch.origin_xy, batch.origin_heading_rad, follows_lanes(predictor),
                           horizon.extends_along_lanes)
    held = slots.held
    prepared = predictor.prepare(batch)  # the scenes' tensors and history embeddings, shared by both predictions
    plans = _plans(scenes, roads, predictor, horizon.behaviours, n_ext, prepared)
    if held is not None and held[:, 0].any():  # before the prediction: the plans condition it
        _hold_hosts(plans, batch, held[:, 0], slots.stop_m)
    modes, prob, incidence = _predict(batch, predictor, plans, prepared, slots.lanes, scratch)
    if held is not None and held[:, 1:].any():
        ambient = held.copy()
        ambient[:, 0] = False
        _hold_slots(modes[..., 1:, :], batch, ambient, slots.stop_m)
    size = batch.size_m.astype(float)
    r_long, r_lat_size = default_thresholds(size[:, :1, 0], size[:, :1, 1], size[..., 0], size[..., 1],
                                            config.rule.margin_long_m, config.rule.margin_lat_m)  # (S, N)
    r_lat = r_lat_size if slots.oncoming is None else _oncoming_cap(r_lat_size, batch, slots.oncoming)
    ttc = _pair_ttc(plans[..., :3], modes, r_long, r_lat, n_ext, batch.ambient_mask, slots.framed)
    cv_ttc, lon, lat = classic_measures(batch)
    return StepResult(tuple(horizon.behaviours), plans, modes, prob, incidence, ttc,
                      p_conflict(ttc, prob, config.rule.hf_ttc_threshold_s), p_conflict(ttc, prob, np.inf), cv_ttc,
                      lon, lat, r_lat_size, slots.hold)


def _plans(scenes, roads: RoadContext, predictor, behaviours, n_ext: int, prepared) -> np.ndarray:
    """Step 1: (S, B, 51 + E, 4) host plans in the scene frame, within the hosts' acceleration bounds."""
    batch = scenes.batch
    wants_self = any(Behaviour(b).uses_self_prediction for b in behaviours)
    lane = None if roads.host_lanes is None else roads.host_lanes.rotated(batch.origin_xy, batch.origin_heading_rad)
    plans = host_plans(batch.host_hist_state, batch.hist_valid[:, 0], scenes.host_slope_rad, tuple(behaviours),
                       roads.grade, predictor.self_predictor(batch.host_lead_feat, batch.hist_valid[:, 0],
                                                             prepared=prepared) if wants_self else None,
                       FUTURE_STEPS + n_ext, lane)
    if roads.accel_bounds is not None:  # the vehicle's own bounds (a bus does not pull away at 5 m/s^2)
        plans = limit_acceleration(plans, DT_S, *roads.accel_bounds)
    return plans


def _predict(batch, predictor, plans: np.ndarray, prepared, lanes, scratch):
    """Step 2: (modes (S, B, N, M, 51, 2) float32 with t0 first, probabilities (S, B, N, M), incidence (S, N, N))
    of every slot conditioned on each plan's first 5 s; ``lanes``: each slot's lane (S x N rows, scene frame) for
    a predictor that follows lanes, or None."""
    valid = batch.ambient_mask
    s, n = valid.shape
    # float32 as the predictor gives them (half the bytes of float64; float32 keeps 0.1 mm at 1 km, and the
    # kernels read it as it is)
    shape = (s, plans.shape[1], n, predictor.n_modes, FUTURE_STEPS + 1, 2)
    modes = np.empty(shape, np.float32) if scratch is None else scratch.get("modes", shape, np.float32)
    modes[..., 0, :] = batch.hist_xy[:, None, :, None, -1]
    extra = {} if lanes is None else {"lanes": lanes}
    pred = predictor.predict(batch, plans[:, :, 1:FUTURE_STEPS + 1, :2], rows=valid,  # the host's rows unused
                             out=modes[..., 1:, :], prepared=prepared, **extra)
    prob = pred.prob / pred.prob.sum(axis=-1, keepdims=True)  # float32 softmax sums to 1 +- 1e-7
    return modes, prob, pred.incidence


def _pair_ttc(host_path, modes, r_long, r_lat, n_ext: int, valid: np.ndarray, ambient_lanes) -> np.ndarray:
    """Steps 3-4: (S, B, N, M) HF-TTC [s] of every (host, slot, behaviour, mode) within the horizon and, for
    those without a breach there, in the extension (inf for the host and empty slots)."""
    ttc = hf_ttc(host_path[:, :, None, :FUTURE_STEPS + 1], modes, DT_S, r_long[:, None, :, None],
                 r_lat[:, None, :, None])
    ttc = np.where(valid[:, None, :, None], ttc, np.inf)
    if n_ext:
        _extend_breaches(ttc, host_path, modes, r_long, r_lat, n_ext, valid, ambient_lanes)
    return ttc


ONCOMING_LAT_SHARE = 0.9


def _oncoming_cap(r_lat: np.ndarray, batch, oncoming: np.ndarray) -> np.ndarray:
    """Lateral thresholds (S, N) of oncoming slots in another lane capped at ``ONCOMING_LAT_SHARE`` of their
    lateral separation from the host now (scene frame: the host at the origin heading +x).

    Documented choice: SUMO moves two vehicles in opposite lanes past each other whatever their widths (a
    lane-based model has no lateral collisions between lanes), and old streets have lanes narrower than a car
    and a bus side by side; the |dy| <= (W_i + W_j) / 2 test then reads such a passing as a collision. With the
    cap such a pair is a conflict only when its predicted paths close in sideways by a tenth of their gap or
    more; on lanes wide enough for both (the shipped highway's 3.5 m) the cap never binds. Measured on Bologna
    (120 s): HF-TTC set 776 -> 771, near-head-on (> 150 degrees) "crossing" conflicts 82 -> 77, so the other 77
    come from something other than narrow-lane passings.
    """
    lat0 = np.abs(np.asarray(batch.hist_xy[:, :, -1, 1], dtype=float))
    return np.where(oncoming, np.minimum(r_lat, ONCOMING_LAT_SHARE * lat0), r_lat)


def _extend_breaches(ttc, host_path, modes, r_long, r_lat, n_ext: int, valid: np.ndarray,
                     ambient_lanes: FramedLanes | None = None) -> None:
    """Fill in HF-TTC past the horizon (in place) for the pair-modes that can still breach there.

    A pair-mode with no breach within the horizon is extended (eq. state_space_horizon) only if its vehicles
    can come within the breach distance in the extension time: :func:`~sumo_ai2.dynamics.reach.reachable`
    bounds how far each extended path (the host's plan, the ambient mode's controls or lane extension) leaves a
    straight line and keeps the pair-mode if the straight lines come that close (on the default scenario about
    a fifth of the pair-modes without a breach). The others cannot breach, so they keep inf without being
    integrated. Only the pair-modes to extend are gathered and extended (:func:`~sumo_ai2.dynamics.extend.
    extension`, or along their lanes with ``ambient_lanes``: :func:`~sumo_ai2.dynamics.lane_extend.
    lane_extension` where a lane applies), and only the extension is scanned
    (:func:`~sumo_ai2.safety.hfttc.hf_ttc_rows`). ``valid`` (S, N) marks real ambient slots (not the host, not
    padding).
    """
    t_end = modes.shape[-2] - 1
    near = reachable(ttc, host_path, modes, r_long, r_lat, n_ext, DT_S, valid,
                     None if ambient_lanes is None else ambient_lanes.bend())
    idx = np.nonzero(near)  # (s, b, n, m) of the pair-modes to extend
    if not idx[0].size:
        return
    s_, b_ = ttc.shape[:2]
    last = modes[idx[0], idx[1], idx[2], idx[3], -3:]  # (K, 3, 2)
    # only the extension is scanned: the horizon had no breach (the interval ending at its last sample included)
    if ambient_lanes is None:
        ext = extension(last[:, None], DT_S, n_ext)[:, 0]  # (K, E, 2)
    else:
        ext, used = ambient_lanes.extend(last, idx[0], idx[2], DT_S, n_ext)
        off = np.nonzero(~used)[0]  # modes off any known lane keep their controls
        if off.size:
            ext[off] = extension(last[off, None], DT_S, n_ext)[:, 0]
    amb = np.concatenate([last[:, -1:], ext], axis=1)  # (K, E+1, 2)
    host_tail = host_path[:, :, t_end:t_end + n_ext + 1].reshape(s_ * b_, n_ext + 1, 3)
    tail = hf_ttc_rows(host_tail, idx[0] * b_ + idx[1], amb, r_long[idx[0], idx[2]], r_lat[idx[0], idx[2]], DT_S)
    ttc[idx] = t_end * DT_S + tail
