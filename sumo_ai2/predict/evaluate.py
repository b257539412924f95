"""Score checkpoints and baselines on the same scored agents (``sumo-ai2 evaluate``, ``sumo-ai2 tables``).

Scored agents: every non-host agent that ``sumo_ai2.data.scenes.scored_mask`` marks and whose 50 future
frames are all observed; one such agent in one scene is a "window". Checkpoints with a bicycle host plan are
conditioned on the RK4 plan of the ``average`` behaviour unless another is asked for; HGT-Kinematic
checkpoints on the constant-velocity plan (``traditional``).
"""

from __future__ import annotations

import numpy as np

from sumo_ai2.dynamics import Behaviour
from sumo_ai2.predict.api import Predictor
from sumo_ai2.predict.baselines import DEFAULT_ACCELS_MPS2, constant_acceleration, constant_velocity
from sumo_ai2.predict.dataset import SceneSet
from sumo_ai2.predict.features import DT_S, host_plans
from sumo_ai2.predict.metrics import forecast_metrics

BASELINES = ("constant_velocity", "constant_acceleration_modes")


def model_forecasts(predictor: Predictor, sset: SceneSet, behaviour: Behaviour | None = None,
                    known_plan: bool = False):
    """-> traj (K, M, T, 2), prob (K, M) of the scored agents under one host behaviour.

    ``known_plan``: a bicycle-plan checkpoint is conditioned on the host's true future instead (the plan an ego
    vehicle knows it will drive); a kinematic checkpoint keeps its constant-velocity plan, which is what the
    HGT-Kinematic ablation means."""
    behaviour = Behaviour(behaviour) if behaviour is not None else predictor.host_plan.behaviour
    n_steps = predictor.model.cfg.fut_steps
    if known_plan and not predictor.host_plan.constant_velocity:
        plans = sset.true_host_plans(n_steps)
    else:
        b = sset.batch
        wants_self = behaviour.uses_self_prediction
        helper = predictor.self_predictor(b.host_lead_feat, b.hist_valid[:, 0]) if wants_self else None
        plans = host_plans(b, [behaviour], n_steps, self_predictor=helper)
    traj, prob, _ = predictor.predict_tensors(sset.x, plans, rows=sset.scored.numpy())
    sel = sset.scored.numpy()
    return traj[:, 0][sel].astype(np.float64), prob[:, 0][sel].astype(np.float64)


def baseline_forecasts(name: str, sset: SceneSet, n_steps: int = 50):
    """-> traj (K, M, T, 2), prob (K, M) of a baseline on the scored agents."""
    b = sset.batch
    sel = sset.scored.numpy()
    p0 = np.asarray(b.hist_xy, dtype=float)[:, :, -1][sel]
    speed = np.asarray(b.agent_speed_mps, dtype=float)[:, :, -1][sel]
    heading = np.asarray(b.agent_heading_rad, dtype=float)[:, :, -1][sel]
    if name == "constant_velocity":
        return constant_velocity(p0, speed, heading, n_steps, DT_S)
    if name == "constant_acceleration_modes":
        return constant_acceleration(p0, speed, heading, DEFAULT_ACCELS_MPS2, n_steps, DT_S)
    raise ValueError(f"unknown baseline {name!r}")


def truth(sset: SceneSet) -> np.ndarray:
    """True futures (K, T, 2) of the scored agents."""
    return sset.fut_xy.numpy()[sset.scored.numpy()].astype(np.float64)


def evaluate(sset: SceneSet, predictors: dict[str, Predictor], behaviour: Behaviour | None = None) -> dict:
    """-> ``{"windows": K, "models": {name: {"best_of_m": S, "most_probable": S}}}`` incl. the baselines."""
    fut = truth(sset)
    models = {}
    for name, predictor in predictors.items():
        models[name] = forecast_metrics(*model_forecasts(predictor, sset, behaviour), fut)
    for name in BASELINES:
        models[name] = forecast_metrics(*baseline_forecasts(name, sset, fut.shape[1]), fut)
    return {"windows": int(fut.shape[0]), "scenes": len(sset), "models": models}
