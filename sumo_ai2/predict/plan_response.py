"""How much a checkpoint's predictions respond to the host plan: the counterfactual "host brakes" probe.

Each scene is predicted twice with two host plans along the host heading (+x of the scene frame), from the
host's current speed v0: keep speed, x(t) = v0 t, and brake at a constant a to a standstill,
x(t) = v0 t - a t^2 / 2 for t < v0 / a and v0^2 / (2 a) after. *Followers* are the scored agents behind the
host in its lane at t0 (-reach <= x < 0 and |y| < half lane width in the scene frame). Reported: the mean change
(brake minus keep) of the most probable mode's position along x at the last frame, for the followers and for
the other scored agents, next to the host plan's own change. A model that reacts to its conditioning moves the
followers back by a good part of the host's change (a car-following model would keep them behind the host);
one that ignores the plan moves nobody. This is what the analyzer's behaviour hypotheses rely on: the ambient
predictions differ between hypotheses only as far as the model responds to the plan.
"""

from __future__ import annotations

import numpy as np

from sumo_ai2.data.leaders import LANE_HALF_WIDTH_M
from sumo_ai2.predict.baselines import constant_acceleration
from sumo_ai2.predict.features import DT_S


def keep_and_brake_plans(v0_mps: np.ndarray, n_steps: int, brake_mps2: float, dt_s: float = DT_S) -> np.ndarray:
    """v0 (S,) [m/s] -> plans (S, 2, n_steps, 2) [m] at t = dt .. n_steps dt: [keep speed, brake to a stop]
    (the constant-acceleration baseline's paths with accelerations 0 and -brake, from the origin along +x)."""
    v0 = np.asarray(v0_mps, dtype=float)
    zeros = np.zeros(v0.shape)
    plans, _ = constant_acceleration(np.zeros((*v0.shape, 2)), v0, zeros, (0.0, -brake_mps2), n_steps, dt_s)
    return plans


def followers(sset, reach_m: float = 40.0, half_lane_m: float = LANE_HALF_WIDTH_M) -> np.ndarray:
    """(S, N) bool: scored agents behind the host in its lane at t0."""
    cur = np.asarray(sset.batch.hist_xy, dtype=float)[:, :, -1]  # (S, N, 2)
    behind = (cur[..., 0] < 0.0) & (cur[..., 0] >= -reach_m) & (np.abs(cur[..., 1]) < half_lane_m)
    return sset.scored.numpy() & behind


def plan_response(predictor, sset, brake_mps2: float = 3.0) -> dict:
    """-> {"brake_mps2", "host_change_m", "followers", "follower_change_m", "others", "other_change_m"}."""
    n_steps = predictor.model.cfg.fut_steps
    v0 = np.nan_to_num(np.asarray(sset.batch.agent_speed_mps, dtype=float)[:, 0, -1])
    plans = keep_and_brake_plans(v0, n_steps, brake_mps2)
    traj, prob, _ = predictor.predict_tensors(sset.x, plans)  # (S, 2, N, M, T, 2), (S, 2, N, M)
    top = prob.argmax(-1)  # (S, 2, N)
    end_x = np.take_along_axis(traj[..., -1, 0], top[..., None], axis=-1)[..., 0]  # (S, 2, N)
    change = end_x[:, 1] - end_x[:, 0]  # (S, N)
    follow = followers(sset)
    others = sset.scored.numpy() & ~follow

    def mean(mask):
        return float(change[mask].mean()) if mask.any() else float("nan")

    return {"brake_mps2": float(brake_mps2), "host_change_m": float((plans[:, 1, -1, 0] - plans[:, 0, -1, 0]).mean()),
            "followers": int(follow.sum()), "follower_change_m": mean(follow),
            "others": int(others.sum()), "other_change_m": mean(others)}
