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

from sumo_ai2.data.branches import keep_twin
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


def _host_speed(sset) -> np.ndarray:
    """(S,) the host's current speed [m/s] (0 where unknown)."""
    return np.nan_to_num(np.asarray(sset.batch.agent_speed_mps, dtype=float)[:, 0, -1])


def _most_probable_end(traj: np.ndarray, prob: np.ndarray) -> np.ndarray:
    """traj (S, B, N, M, T, 2), prob (S, B, N, M) -> last position of the most probable mode (S, B, N, 2)."""
    top = prob.argmax(-1)
    return np.take_along_axis(traj[..., -1, :], top[..., None, None], axis=-2)[..., 0, :]


def _mean(values: np.ndarray, mask: np.ndarray) -> float:
    return float(values[mask].mean()) if mask.any() else float("nan")


def plan_response(predictor, sset, brake_mps2: float = 3.0) -> dict:
    """-> {"brake_mps2", "host_change_m", "followers", "follower_change_m", "others", "other_change_m"}."""
    n_steps = predictor.model.cfg.fut_steps
    plans = keep_and_brake_plans(_host_speed(sset), n_steps, brake_mps2)
    end_x = _most_probable_end(*predictor.predict_tensors(sset.x, plans)[:2])[..., 0]  # (S, 2, N)
    change = end_x[:, 1] - end_x[:, 0]  # (S, N)
    follow = followers(sset)
    others = sset.scored.numpy() & ~follow
    return {"brake_mps2": float(brake_mps2), "host_change_m": float((plans[:, 1, -1, 0] - plans[:, 0, -1, 0]).mean()),
            "followers": int(follow.sum()), "follower_change_m": _mean(change, follow),
            "others": int(others.sum()), "other_change_m": _mean(change, others)}


def branch_pairs(sset) -> tuple[np.ndarray, np.ndarray]:
    """Scene indices (P,), (P,) of the ``brake`` and ``keep`` arms of the same branch host
    (host ids ``<id>#b<k>`` / ``<id>#k<k>``, :mod:`sumo_ai2.sim.branches`)."""
    hosts = [str(h) for h in sset.batch.track_ids[:, 0]]
    where = {h: i for i, h in enumerate(hosts)}
    brake, keep = [], []
    for i, h in enumerate(hosts):
        twin = keep_twin(h)
        if twin in where:
            brake.append(i)
            keep.append(where[twin])
    return np.array(brake, dtype=np.int64), np.array(keep, dtype=np.int64)


def branch_response(predictor, sset) -> dict:
    """The true reaction to a host's braking against the predicted one, on a counterfactual-branch scene set.

    For each branch pair, both arms are predicted conditioned on their own true host future (the host's
    action). Followers (:func:`followers` of the brake arm, scored in both arms; the arms share the history,
    so slot n is the same vehicle in both) are compared at the last frame along x: the true change (brake
    minus keep) and the most probable mode's change. Also the followers' most-probable RMSE at the last frame
    in the brake arm, conditioned on the true host future and on a keep-speed plan (what a model that is not
    told about the braking can do). The other scored agents (in both arms) get the same true and predicted change.
    -> {"pairs", "followers", "host_change_m", "true_change_m", "predicted_change_m", "rmse_true_plan_m",
    "rmse_keep_plan_m", "others", "others_true_change_m", "others_predicted_change_m"}.
    """
    brake, keep = branch_pairs(sset)
    if len(brake) == 0:
        return {"pairs": 0}
    n_steps = predictor.model.cfg.fut_steps
    true_plan = sset.true_host_plans(n_steps)  # (S, 1, T, 2)
    keep_plan = keep_and_brake_plans(_host_speed(sset), n_steps, 1.0)[:, :1]  # the keep-speed plan only
    traj, prob, _ = predictor.predict_tensors(sset.x, np.concatenate([true_plan, keep_plan], axis=1))
    end = _most_probable_end(traj, prob)  # (S, 2, N, 2)
    truth = sset.fut_xy.numpy()[:, :, n_steps - 1]  # (S, N, 2)
    scored = sset.scored.numpy()
    both = scored[brake] & scored[keep]
    follow = followers(sset)[brake] & both  # (P, N)
    others = both & ~follow
    true_change = truth[brake, :, 0] - truth[keep, :, 0]  # (P, N)
    pred_change = end[brake, 0, :, 0] - end[keep, 0, :, 0]
    host = sset.host_fut_xy.numpy()[:, n_steps - 1, 0]

    def rmse(k):
        return float(np.sqrt(((end[brake, k] - truth[brake]) ** 2).sum(-1)[follow].mean())) if follow.any() else float("nan")

    return {"pairs": int(len(brake)), "followers": int(follow.sum()),
            "host_change_m": float((host[brake] - host[keep]).mean()),
            "true_change_m": _mean(true_change, follow), "predicted_change_m": _mean(pred_change, follow),
            "rmse_true_plan_m": rmse(0), "rmse_keep_plan_m": rmse(1), "others": int(others.sum()),
            "others_true_change_m": _mean(true_change, others), "others_predicted_change_m": _mean(pred_change, others)}
