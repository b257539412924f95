"""Accuracy of host plans against what the host really did (``sumo-ai2 host-plans``).

For S windows (a host with 3 s of history and 5 s of future) and each behaviour the analyzer can run, the
plan's positions P_k (k = 1..50, 0.1 s apart, scene frame) are compared with the true positions Q_k:

    e_k = |P_k - Q_k|,   RMSE@k = sqrt(mean_S e_k^2),   ADE = mean_{S,k} e_k,   FDE = mean_S e_50
    lateral error at 5 s: the component of P_50 - Q_50 across the true direction of travel there
    (Q_50 - Q_49); ``lateral_off_share`` = share of windows where it exceeds 1.8 m (half a lane).

``lateral_off_share_lane_keeping`` is the same share over the windows whose lane label at t0 + 5 s is the one
at t0 (vehicles not changing lane); ``constant_velocity`` is the straight-line plan at the t0 speed and heading.
Plans of the road-aware behaviours follow the recording's straight lanes (:mod:`sumo_ai2.data.lane_axes`).
"""

from __future__ import annotations

import numpy as np

from sumo_ai2.dynamics import Behaviour, plan_hosts

HORIZONS = (10, 20, 30, 40, 50)
LATERAL_OFF_M = 1.8


def plan_metrics(plan_xy: np.ndarray, truth_xy: np.ndarray, lane_keeping: np.ndarray) -> dict:
    """Scores of plans (S, 50, 2) against the truth (S, 50, 2); ``lane_keeping`` (S,) bool (module docstring)."""
    err = np.linalg.norm(plan_xy - truth_xy, axis=-1)  # (S, T)
    d = truth_xy[:, -1] - truth_xy[:, -2]
    norm = np.linalg.norm(d, axis=-1)
    u = np.where(norm[:, None] > 1e-6, d / np.maximum(norm, 1e-12)[:, None], [1.0, 0.0])
    miss = plan_xy[:, -1] - truth_xy[:, -1]
    lateral = np.abs(-u[:, 1] * miss[:, 0] + u[:, 0] * miss[:, 1])
    off = lateral > LATERAL_OFF_M
    keep = np.asarray(lane_keeping, bool)
    return {
        "rmse_m": {str(h): float(np.sqrt(np.mean(err[:, h - 1] ** 2))) for h in HORIZONS},
        "ade_m": float(err.mean()),
        "fde_m": float(err[:, -1].mean()),
        "lateral_off_share": float(off.mean()),
        "lateral_off_share_lane_keeping": float(off[keep].mean()) if keep.any() else None,
    }


def constant_velocity_plan(host_hist_state: np.ndarray, n_steps: int, dt_s: float) -> np.ndarray:
    """(S, n_steps, 2) straight-line positions at the t0 speed and heading (scene frame)."""
    x0 = host_hist_state[:, -1]
    t = np.arange(1, n_steps + 1) * dt_s
    vel = x0[:, 3:4] * np.stack([np.cos(x0[:, 2]), np.sin(x0[:, 2])], -1)
    return x0[:, None, :2] + vel[:, None, :] * t[None, :, None]


def host_plan_table(batch, lane, behaviours, lane_keeping: np.ndarray, self_predictor, dt_s: float = 0.1,
                    default=()) -> dict:
    """The plans.json document: scores of every behaviour and of constant velocity.

    Args:
        batch: a :class:`~sumo_ai2.data.scene_batch.SceneBatch` whose hosts have full 50-step futures.
        lane: the hosts' :class:`~sumo_ai2.dynamics.LaneReference` in the scene frame (or None).
        behaviours: behaviour names. lane_keeping: (S,) bool. self_predictor: for the self-prediction forms.
        default: the behaviours the analyzer runs by default (listed under ``"default"``).
    """
    hist = np.asarray(batch.host_hist_state, dtype=float)
    truth = np.asarray(batch.host_fut_xy, dtype=float)
    n = truth.shape[1]
    needs_self = any(Behaviour(b).uses_self_prediction for b in behaviours)
    plans = plan_hosts(hist, dt_s, n, list(behaviours), lane=lane, valid=batch.hist_valid[:, 0],
                       self_predictor=self_predictor if needs_self else None)
    scores = {b: plan_metrics(plans[:, i, 1:, :2], truth, lane_keeping) for i, b in enumerate(behaviours)}
    scores["constant_velocity"] = plan_metrics(constant_velocity_plan(hist, n, dt_s), truth, lane_keeping)
    return {"windows": int(len(truth)), "lane_keeping_windows": int(np.sum(lane_keeping)),
            "lane_reference_share": float(np.mean(lane.valid)) if lane is not None else 0.0,
            "default": [b for b in default if b in behaviours], "behaviours": scores}
