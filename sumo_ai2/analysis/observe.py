"""From one step's arrays to records: conflict observations, distribution rows, exposure, snapshots.

Conflict rule (defaults in :class:`~sumo_ai2.analysis.config.AnalysisConfig`): a (host, ambient) pair is
recorded at an analysis step when the rule's P(conflict) (:mod:`sumo_ai2.analysis.rule`: the mean over
behaviours of P(HF-TTC <= ``hf_ttc_threshold_s``)) > ``p_conflict_level`` (the HF-TTC set). The classic set
comes from the every-step measures (:mod:`~sumo_ai2.analysis.encounters`); each event says which flagged it
(``ConflictEvent.criterion``).

Exposure per host (network.parquet): TTC* exposure uses the host's constant-velocity TTC to its nearest
conflicting leader (ambient ahead, in its lane band); expected exposure uses max over ambient vehicles of
P(HF-TTC <= TTC*) under the ``average`` behaviour (or the first behaviour analysed).
"""

from __future__ import annotations

import numpy as np

from sumo_ai2.analysis.events import PairObservation
from sumo_ai2.analysis.rule import calibration_in_use, rule_probability
from sumo_ai2.dynamics import Behaviour
from sumo_ai2.records.schema import CriticalPairSnapshot
from sumo_ai2.safety import p_conflict


def conflict_mask(res, scenes, config, predictor=None) -> np.ndarray:
    """(S, N) bool pairs in conflict at this step (P(conflict) recalibrated by ``predictor``'s map, if any)."""
    hf = rule_probability(res.p_threshold, axis=1, calibration=calibration_in_use(predictor, config))
    hf = hf > config.rule.p_conflict_level
    return hf & scenes.batch.ambient_mask


def observations(res, scenes, frame, mask: np.ndarray, leader_of: dict[str, str] | None = None,
                 calibration=None) -> list[PairObservation]:
    """HF-TTC PairObservations (world frame) of the pairs in ``mask``; ``leader_of`` maps a vehicle to its leader
    along its lanes at this step (the conflict type uses it); ``calibration`` recalibrates their P(conflict)."""
    leader_of = leader_of or {}
    out = []
    heading, speed = frame.heading_rad, frame.speed_mps
    for s, n in zip(*np.nonzero(mask)):
        h, a = int(scenes.agents[s, 0]), int(scenes.agents[s, n])
        out.append(PairObservation(
            time_s=frame.time_s, host=frame.ids[h], ambient=frame.ids[a], host_xyz_m=frame.xyz_m[h].copy(),
            amb_xyz_m=frame.xyz_m[a].copy(),
            host_heading_rad=float(heading[h]), amb_heading_rad=float(heading[a]),
            host_vel_mps=speed[h] * np.array([np.cos(heading[h]), np.sin(heading[h])]),
            amb_vel_mps=speed[a] * np.array([np.cos(heading[a]), np.sin(heading[a])]),
            host_accel_mps2=float(frame.accel_mps2[h]),
            host_size_m=np.array([frame.length_m[h], frame.width_m[h]]),
            amb_size_m=np.array([frame.length_m[a], frame.width_m[a]]),
            edge=frame.edge_id[h], lane=frame.lane_id[h], lane_pos_m=float(frame.lane_pos_m[h]),
            ambient_ahead=bool(res.lon_m[s, n] > 0), ttc_s=np.inf, drac_mps2=0.0, pet_s=np.nan,
            behaviours=res.behaviours, hfttc_s=res.hfttc_s[s, :, n].copy(), prob=res.prob[s, :, n].copy(),
            p_threshold=res.p_threshold[s, :, n].copy(), amb_lane=frame.lane_id[a], recalibration=calibration,
            following=leader_of.get(frame.ids[h]) == frame.ids[a] or leader_of.get(frame.ids[a]) == frame.ids[h]))
    return out


def distribution_rows(res, scenes, frame, every_pair: bool):
    """(host_ids, ambient_ids, prob (P, B, M), hfttc (P, B, M)) of the pairs written to hfttc.parquet."""
    valid = scenes.batch.ambient_mask
    keep = valid if every_pair else valid & (res.p_horizon.max(axis=1) > 0)
    s, n = np.nonzero(keep)
    ids = np.asarray(frame.ids, dtype=object)
    hosts = ids[scenes.agents[s, 0]]
    ambient = ids[scenes.agents[s, n]]
    return list(hosts), list(ambient), res.prob[s, :, n], res.hfttc_s[s, :, n]


def exposure(res, scenes, lat_band_m: np.ndarray, config):
    """Per host: (leader TTC (S,) [s], P(HF-TTC <= TTC*) (S,))."""
    ahead = (res.lon_m > 0) & (np.abs(res.lat_m) <= lat_band_m) & scenes.batch.ambient_mask
    ttc = np.where(ahead, res.ttc_s, np.inf).min(axis=1)
    b = res.behaviours.index(Behaviour.AVERAGE) if Behaviour.AVERAGE in res.behaviours else 0
    p = p_conflict(res.hfttc_s[:, b], res.prob[:, b], config.rule.ttc_threshold_s)  # (S, N), TTC* = ttc_threshold_s
    p[:, 0] = 0.0
    return ttc, p.max(axis=1)


def snapshot(res, scenes, frame, s: int, n: int) -> CriticalPairSnapshot:
    """The paper's plot data for pair (host of scene s, slot n), in the host's scene frame.

    Every array is a copy: a view would keep the whole step's results alive (at 720 hosts the modes alone are
    about 63 MB a step) for as long as the run keeps the snapshot."""
    batch = scenes.batch
    ids = frame.ids
    mask = batch.agent_mask[s]
    others = [k for k in range(1, mask.size) if mask[k] and k != n]
    inc_rows = np.nonzero(mask)[0]
    hv = batch.hist_valid[s]
    return CriticalPairSnapshot(
        time_s=frame.time_s, host_id=ids[scenes.agents[s, 0]], ambient_id=ids[scenes.agents[s, n]],
        behaviours=res.behaviours,
        host_history_xy_m=batch.hist_xy[s, 0][hv[0]], host_plans_xy_m=res.host_plans[s, :, :, :2].copy(),
        ambient_history_xy_m=batch.hist_xy[s, n][hv[n]],
        ambient_modes_xy_m=res.modes_xy[s, :, n].astype(float),
        probability=res.prob[s, :, n].copy(), hfttc_s=res.hfttc_s[s, :, n].copy(),
        others_xy_m=batch.hist_xy[s, others, -1].reshape(-1, 2),
        others_ids=tuple(ids[scenes.agents[s, k]] for k in others),
        incidence=np.asarray(res.incidence[s])[np.ix_(inc_rows, inc_rows)],
        incidence_ids=tuple(ids[scenes.agents[s, k]] for k in inc_rows))
