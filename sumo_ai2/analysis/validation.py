"""HF-TTC against what really happened next (``sumo-ai2 validate``).

On recorded trajectories every window (a host with 3 s of history and 5 s of recorded future, and its
neighbours) is analysed as an analysis step would analyse it, and each host-ambient pair's scores are compared
with the recorded future.

Realized near-miss (the label; documented choice): the recorded paths bring the two vehicles within the
conflict envelope within ``horizon_s`` (3 s), i.e. the true-future HF-TTC (:func:`~sumo_ai2.safety.hf_ttc` on
the recorded host path and the recorded ambient path) is at most 3 s, with the envelope the size-based
thresholds plus ``margin_long_m`` (5 m: bumper to bumper closer than 5 m, 0.5 s at 10 m/s) and
``margin_lat_m`` (0: the boxes overlap sideways, i.e. one drives into the other's path; a lateral margin
turns the sway of neighbours in adjacent lanes into "near-misses", which was most of them on NGSIM). Without
a longitudinal margin the label would be a collision, which recorded traffic (almost) never has. Pairs
already inside the envelope at t0 are left out (nothing is left to predict). The analysis uses the same
margins, so P(HF-TTC <= 3 s) predicts exactly the labelled event and its calibration can be read.
:data:`SENSITIVITY` relabels the same scores with other envelopes and horizons.

Scores per pair (higher = riskier):
- ``<behaviour>``: P(HF-TTC <= horizon) under that host behaviour;
- ``rule``: the shipped conflict rule's P(conflict) over the default behaviours (:mod:`sumo_ai2.analysis.rule`,
  their mean; its decision, P(conflict) > ``p_conflict_level``, is reported as ``rule_decision``);
  ``rule_max``: their maximum, the rule before it;
- ``rule_recalibrated``: ``rule`` through the recalibration (:mod:`~sumo_ai2.predict.recalibration`; the
  checkpoint card's map, or the map fitted here with ``fit_calibration``: in-sample then, and strictly
  increasing, so its AUC and precision are the raw rule's); ``rule_recalibrated_crossfit``: each pair's P
  through a map fitted without its 20 s block of frames (leave-one-block-out, plus the ``extra`` cell
  statistics of other data): the calibration a new recording can expect;
- ``classic_ttc_2d``: -TTC of the constant-velocity oriented boxes;
- ``lane_ttc``: -TTC of the lane-based follower TTC (as SUMO's SSM device): only pairs in the same lane at t0,
  gap = |lon| - (L_h + L_a) / 2 along the host heading, closing speed = follower speed - leader speed along it.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from sumo_ai2.analysis.rule import rule_probability
from sumo_ai2.analysis.scoring import ece_floor, reliability, score_summary
from sumo_ai2.analysis.step import analyse
from sumo_ai2.clock import DT_S
from sumo_ai2.predict import recalibration
from sumo_ai2.records.road_context import RoadContext
from sumo_ai2.safety import default_thresholds, hf_ttc

#: (name, margin_long_m, margin_lat_m, horizon_s) of the alternative labels.
SENSITIVITY = (("margin_3m", 3.0, 0.0, 3.0), ("margin_7m", 7.0, 0.0, 3.0), ("margin_lat_0.5m", 5.0, 0.5, 3.0),
               ("horizon_2s", 5.0, 0.0, 2.0), ("horizon_4s", 5.0, 0.0, 4.0))


@dataclasses.dataclass(frozen=True)
class _Scenes:
    """What :func:`~sumo_ai2.analysis.step.analyse` reads of its live scenes: the scenes, no frame rows (the
    road context is the flat one) and a flat road's slope history."""

    batch: object

    @property
    def agents(self) -> np.ndarray:
        """(S, N) -1: no slot is a row of a frame."""
        return np.full(self.batch.agent_mask.shape, -1, np.int64)

    @property
    def host_slope_rad(self) -> np.ndarray:
        """(S, T_h) zeros: the recorded scenes carry no slope."""
        return np.zeros(self.batch.hist_valid.shape[::2])


def host_true_path(batch) -> np.ndarray:
    """(S, 51, 3) the host's recorded path [x, y, heading] from t0 (scene frame; heading from the steps)."""
    fut = np.asarray(batch.host_fut_xy, float)
    xy = np.concatenate([np.zeros((len(fut), 1, 2)), fut], axis=1)
    d = np.diff(xy, axis=1)
    heading = np.zeros(xy.shape[:2])
    for k in range(1, xy.shape[1]):
        moving = np.linalg.norm(d[:, k - 1], axis=-1) > 1e-3
        heading[:, k] = np.where(moving, np.arctan2(d[:, k - 1, 1], d[:, k - 1, 0]), heading[:, k - 1])
    return np.concatenate([xy, heading[..., None]], axis=-1)


def realized_ttc(batch, margin_long_m: float, margin_lat_m: float) -> np.ndarray:
    """(S, N) true-future HF-TTC [s] of the host and every slot (inf: no breach in the recorded 5 s)."""
    size = np.asarray(batch.size_m, float)
    r_long, r_lat = default_thresholds(size[:, :1, 0], size[:, :1, 1], size[..., 0], size[..., 1],
                                       margin_long_m, margin_lat_m)
    amb = np.concatenate([np.asarray(batch.hist_xy, float)[:, :, -1:], np.asarray(batch.fut_xy, float)], axis=2)
    return hf_ttc(host_true_path(batch), amb, DT_S, r_long, r_lat)


def lane_ttc(batch, lanes_t0: np.ndarray) -> np.ndarray:
    """(S, N) lane-based follower TTC [s] (module docstring); inf for other lanes or an opening gap."""
    pos = np.asarray(batch.hist_xy, float)[:, :, -1]
    head = np.asarray(batch.agent_heading_rad, float)[:, :, -1]
    v_lon = np.asarray(batch.agent_speed_mps, float)[:, :, -1] * np.cos(head)
    length = np.asarray(batch.size_m, float)[..., 0]
    lon = pos[..., 0]
    gap = np.abs(lon) - 0.5 * (length[:, :1] + length)
    closing = np.where(lon >= 0, v_lon[:, :1] - v_lon, v_lon - v_lon[:, :1])
    same = (lanes_t0 == lanes_t0[:, :1]) & (lanes_t0 != "")
    with np.errstate(divide="ignore", invalid="ignore"):
        ttc = np.where(same & (closing > 0), np.maximum(gap, 0.0) / closing, np.inf)
    return ttc


def _analyse_in_chunks(batch, predictor, cfg, lane, chunk: int = 256):
    """-> behaviours, P(HF-TTC <= threshold) (S, B, N), constant-velocity TTC (S, N) of every scene, analysed
    ``chunk`` scenes at a time (an analysis step's temporaries grow with hosts x behaviours x modes)."""
    p, ttc, behaviours = [], [], tuple(cfg.horizon.behaviours)
    for start in range(0, len(batch), chunk):
        idx = np.arange(start, min(start + chunk, len(batch)))
        part = batch.take(idx)
        roads = RoadContext.flat(np.arange(len(part)), host_lanes=None if lane is None else lane.take(idx))
        res = analyse(_Scenes(part), roads, predictor, cfg)
        p.append(res.p_threshold)
        ttc.append(res.ttc_s)
        behaviours = res.behaviours
    return behaviours, np.concatenate(p), np.concatenate(ttc)


#: The recalibrated scores (module docstring).
RECALIBRATED = ("rule_recalibrated", "rule_recalibrated_crossfit")


def _decision(prob: np.ndarray, label: np.ndarray, level: float) -> dict:
    """``{"flagged", "precision", "recall"}`` of the pairs with (K,) ``prob`` > ``level`` against (K,) labels."""
    flagged = prob > level
    hits = int((flagged & label).sum())
    return {"flagged": int(flagged.sum()), "precision": hits / max(int(flagged.sum()), 1),
            "recall": hits / max(int(label.sum()), 1)}


def _recalibrate(rule, label, t0, calibration, fit, extra, scores) -> dict | None:
    """Add the recalibrated scores of (K,) raw ``rule`` to ``scores``; -> the fitted ``calibration`` block (fit)."""
    if fit:
        scores["rule_recalibrated_crossfit"] = (
            recalibration.cross_fit(rule, label, recalibration.time_folds(t0), extra), True)
        pooled = recalibration.pool_stats([recalibration.cell_stats(rule, label), *extra])
        calibration = recalibration.fit_stats(pooled)
    if calibration is not None:
        scores["rule_recalibrated"] = (calibration(rule), True)
    if not fit:
        return None
    return {"method": recalibration.METHOD, "pairs": int(sum(pooled["n"])),
            "positives": int(sum(pooled["positives"])), **calibration.to_json()}


def validate(batch, lanes_t0: np.ndarray, predictor, config, behaviours, lane=None, margin_long_m: float = 5.0,
             margin_lat_m: float = 0.0, horizon_s: float = 3.0, calibration=None, fit_calibration: bool = False,
             extra=()) -> dict:
    """The validation.json document for scenes ``batch`` (hosts with full futures).

    Args:
        batch: a :class:`~sumo_ai2.data.scene_batch.SceneBatch`; lanes_t0: (S, N) lane labels at t0 ('' empty).
        predictor: the :class:`~sumo_ai2.predict.api.Predictor`. config: the analysis config (its default
            behaviours make the rule); behaviours: every behaviour to score. lane: the hosts' lanes (world
            frame) or None.
        calibration: the map to score as ``rule_recalibrated`` (None: none); fit_calibration: fit one here
            instead (on these pairs and ``extra``, cell statistics of other data), stored as ``calibration``.
    """
    cfg = config.replace(behaviours=tuple(behaviours), margin_long_m=margin_long_m, margin_lat_m=margin_lat_m,
                         hf_ttc_threshold_s=horizon_s)
    behaviours, p, ttc_2d = _analyse_in_chunks(batch, predictor, cfg, lane)
    pairs = batch.ambient_mask & np.asarray(batch.fut_valid, bool).all(-1)
    pairs &= realized_ttc(batch, margin_long_m, margin_lat_m) > 0.0  # not already inside the envelope at t0
    truth = realized_ttc(batch, margin_long_m, margin_lat_m)[pairs]
    label = truth <= horizon_s
    rule_b = [i for i, b in enumerate(behaviours) if b in config.horizon.behaviours]
    scores = {b: (p[:, i][pairs], True) for i, b in enumerate(behaviours)}
    rule = rule_probability(p[:, rule_b], axis=1)[pairs]
    scores["rule"] = (rule, True)
    scores["rule_max"] = (p[:, rule_b].max(axis=1)[pairs], True)
    t0 = np.broadcast_to(np.asarray(batch.t0_frame)[:, None], pairs.shape)[pairs]
    fitted = _recalibrate(rule, label, t0, calibration, fit_calibration, extra, scores)
    scores["classic_ttc_2d"] = (-ttc_2d[pairs], False)
    scores["lane_ttc"] = (-lane_ttc(batch, lanes_t0)[pairs], False)
    level = config.rule.p_conflict_level
    levels = {f"{v:.1f}": _decision(rule, label, v) for v in np.round(np.arange(0.1, 1.0, 0.1), 1)}
    doc = {
        "pairs": int(pairs.sum()), "positives": int(label.sum()), "scenes": int(len(batch)),
        "label": {"margin_long_m": margin_long_m, "margin_lat_m": margin_lat_m, "horizon_s": horizon_s},
        "rule_behaviours": list(config.horizon.behaviours),
        "scores": {name: score_summary(s, label, prob) for name, (s, prob) in scores.items()},
        "rule_decision": {**_decision(rule, label, level), "levels": levels},  # and at other levels
        "rule_decision_recalibrated": {k: _decision(scores[k][0], label, level) for k in RECALIBRATED
                                       if k in scores},
        "reliability": {"rule": reliability(rule, label), **{b: reliability(p[:, i][pairs], label)
                                                           for i, b in enumerate(behaviours)},
                        **{k: reliability(scores[k][0], label) for k in RECALIBRATED if k in scores}},
        "calibration_data": recalibration.cell_stats(rule, label),
        "ece_p_ge_0.1_floor": {k: ece_floor(scores[k][0]) for k in ("rule", *RECALIBRATED) if k in scores},
        "sensitivity": {},
    }
    if fitted is not None:
        doc["calibration"] = fitted
    for name, m_long, m_lat, horizon in SENSITIVITY:
        alt = realized_ttc(batch, m_long, m_lat)[pairs] <= horizon
        doc["sensitivity"][name] = {"positives": int(alt.sum()), "auc": {
            k: score_summary(s, alt, False)["auc"] for k, (s, _) in scores.items()}}
    return doc
