"""Host behaviour hypotheses: planned host trajectories from a 10 Hz history (paper Section 4.4).

- ``LAST_STEP``: the last estimated commanded acceleration and yaw rate are held over the horizon.
- ``AVERAGE``: the mean commanded acceleration and yaw rate over the (usable) history window are held.
- ``SELF_PREDICTION``: a predictor returns the host's future positions; the controls are re-derived at every
  step from that path (:func:`track_path`) and integrated by RK4, so the plan stays dynamically feasible.
- ``TRADITIONAL``: constant velocity and heading, no control updates and no grade (the classic TTC
  assumption).

All hypotheses start from the last history sample and integrate the gradient-aware bicycle model
(:func:`sumo_ai2.dynamics.rollout`), except ``TRADITIONAL`` which is exactly straight-line motion.

Road-aware plans (docs/method.md, *Host behaviour hypotheses*): given a :class:`~sumo_ai2.dynamics.lane_follow.LaneReference`, ``LAST_STEP``,
``AVERAGE`` and ``SELF_PREDICTION`` keep only their longitudinal motion (distance travelled per step) and follow
the host's lane (:mod:`sumo_ai2.dynamics.lane_follow`); their paper forms, which hold the yaw rate or track the
predicted path as it is, stay available as ``LAST_STEP_HELD_YAW``, ``AVERAGE_HELD_YAW`` and
``SELF_PREDICTION_PATH``. Without a lane reference (training scenes, recorded data without lanes, a parked
vehicle) the road-aware names plan like their paper forms.
"""

from __future__ import annotations

from enum import Enum
from typing import Callable

import numpy as np

from sumo_ai2.arrays import check_array
from sumo_ai2.dynamics.bicycle import G_MPS2
from sumo_ai2.dynamics.controls import DEFAULT_LIMITS, ControlLimits, estimate_controls
from sumo_ai2.dynamics.grade import GradeLike
from sumo_ai2.dynamics.extend import extend_modes
from sumo_ai2.dynamics.integrate import rollout
from sumo_ai2.dynamics.lane_follow import DEFAULT_LANE_FOLLOWING, LaneFollowing, LaneReference, lane_reference_path
from sumo_ai2.dynamics.track import track_path

SelfPredictor = Callable[[np.ndarray], np.ndarray]
"""Maps a host history (..., Th, 4) [x, y, heading, speed] to predicted positions (..., n_steps, 2)."""


class Behaviour(str, Enum):
    """Host behaviour hypothesis (the paper's behaviour models)."""

    LAST_STEP = "last_step"
    AVERAGE = "average"
    SELF_PREDICTION = "self_prediction"
    TRADITIONAL = "traditional"
    LAST_STEP_HELD_YAW = "last_step_held_yaw"
    AVERAGE_HELD_YAW = "average_held_yaw"
    SELF_PREDICTION_PATH = "self_prediction_path"

    @property
    def longitudinal(self) -> "Behaviour":
        """The paper form whose controls give the longitudinal motion (itself for the paper forms)."""
        return _PAPER_FORM.get(self, self)

    @property
    def uses_self_prediction(self) -> bool:
        """True for the behaviours planned from the predictor's forecast of the host (need a self-predictor)."""
        return self.longitudinal is Behaviour.SELF_PREDICTION_PATH

    @property
    def follows_lane(self) -> bool:
        """True for the road-aware hypotheses (lateral motion along the lane when a lane is known)."""
        return self in _PAPER_FORM


_PAPER_FORM = {Behaviour.LAST_STEP: Behaviour.LAST_STEP_HELD_YAW, Behaviour.AVERAGE: Behaviour.AVERAGE_HELD_YAW,
               Behaviour.SELF_PREDICTION: Behaviour.SELF_PREDICTION_PATH}


def plan_hosts(history: np.ndarray, dt_s: float, n_steps: int, behaviours, lane: LaneReference | None = None,
               lane_following: LaneFollowing = DEFAULT_LANE_FOLLOWING, **kwargs) -> np.ndarray:
    """:func:`plan_host` for several behaviours: (..., Th, 4) -> (..., B, n_steps + 1, 4).

    With ``lane`` (histories (K, Th, 4), a reference of K hosts) the road-aware behaviours follow the lane
    (module docstring): the paper form's plan gives the distance travelled per step, the reference
    (:func:`~sumo_ai2.dynamics.lane_follow.lane_reference_path`) is driven by :func:`track_path` with the same
    grade and limits; hosts whose reference is not ``valid`` keep the paper form's plan.
    """
    behaviours = [Behaviour(b) for b in behaviours]
    on_lane = lane is not None and bool(np.any(lane.valid))
    if "controls" not in kwargs and any(b.longitudinal in _FROM_CONTROLS for b in behaviours):
        kwargs["controls"] = _history_controls(history, dt_s, kwargs)  # once for all the behaviours holding them
    plans = []
    for b in behaviours:  # the road-aware forms' longitudinal motion relaxes its acceleration (LaneFollowing)
        relax = lane_following.accel_relax_s if on_lane and b.follows_lane and not b.uses_self_prediction else None
        plans.append(plan_host(history, dt_s, n_steps, b.longitudinal, accel_relax_s=relax, **kwargs))
    plans = np.stack(plans, axis=-3)
    follow = [i for i, b in enumerate(behaviours) if b.follows_lane]
    if not on_lane or not follow:
        return plans
    rows = np.nonzero(lane.valid)[0]
    if len(rows) < len(lane.valid):  # hosts without a lane keep the paper form, held acceleration included
        off = np.nonzero(~np.asarray(lane.valid))[0]
        for i in follow:
            if not behaviours[i].uses_self_prediction:
                plans[off, i] = plan_host(history, dt_s, n_steps, behaviours[i].longitudinal, **kwargs)[off]
    part = plans[rows][:, follow]  # (R, B', T + 1, 4)
    ref = lane_reference_path(part, lane.take(rows), dt_s, lane_following)
    grade = kwargs.get("grade")
    grade_rows = grade.take(rows) if hasattr(grade, "take") else grade
    tracked = track_path(part[:, :, 0], ref, dt_s, grade=grade_rows,
                         limits=kwargs.get("limits", DEFAULT_LIMITS))
    plans[np.ix_(rows, follow)] = tracked
    return plans


_FROM_CONTROLS = (Behaviour.LAST_STEP_HELD_YAW, Behaviour.AVERAGE_HELD_YAW)


def _history_controls(history, dt_s: float, kwargs: dict):
    """:func:`~sumo_ai2.dynamics.controls.estimate_controls` of histories (..., Th, 4) with ``plan_host``'s
    keyword arguments: (controls (..., Th, 2), usable (..., Th))."""
    hist = check_array("history", history, trailing=(None, 4))
    return estimate_controls(hist[..., 3], hist[..., 2], dt_s, xy_m=hist[..., :2],
                             grade_rad=kwargs.get("history_grade_rad", 0.0),
                             limits=kwargs.get("limits", DEFAULT_LIMITS), valid=kwargs.get("valid"))


def plan_host(history: np.ndarray, dt_s: float, n_steps: int, behaviour: Behaviour | str,
              grade: GradeLike = None, self_predictor: SelfPredictor | None = None,
              history_grade_rad: np.ndarray | float = 0.0, valid: np.ndarray | None = None,
              limits: ControlLimits = DEFAULT_LIMITS, accel_relax_s: float | None = None,
              controls: tuple[np.ndarray, np.ndarray] | None = None) -> np.ndarray:
    """The host's planned trajectory under one behaviour hypothesis.

    Args:
        history: (..., Th, 4) [x_m, y_m, heading_rad, speed_mps], oldest first; the last sample is t0.
        dt_s: history sample spacing and rollout step [s].
        n_steps: number of future steps.
        behaviour: a :class:`Behaviour` (or its value); a road-aware one plans as its paper form here (lane
            following needs a lane reference: :func:`plan_hosts`).
        grade: grade ahead of the host as a function of distance travelled from t0 (see :func:`rollout`).
        self_predictor: required for ``SELF_PREDICTION``; a path shorter than ``n_steps`` is extended with its
            last controls (:func:`~sumo_ai2.dynamics.extend.extend_modes`).
        history_grade_rad: (..., Th) or scalar grade at the history samples, to turn the observed
            acceleration into the commanded one.
        valid: (..., Th) bool, False for padded samples (at the start of short histories).
        accel_relax_s: None (the paper's hold) or tau [s]: ``LAST_STEP`` / ``AVERAGE`` then command
            a_k = a_hold + (a - a_hold) exp(-t_k / tau), a_hold = g sin(alpha(t0)) (the command that held the
            speed at t0), instead of holding a: the held-acceleration error grows like t^2 over 5 s.
        controls: the history's (controls, usable) from :func:`~sumo_ai2.dynamics.controls.estimate_controls`
            with these arguments, computed before (:func:`plan_hosts`: once for several behaviours), or None.

    Returns:
        (..., n_steps + 1, 4) states; index 0 is the last history sample.
    """
    behaviour = Behaviour(behaviour).longitudinal
    hist = check_array("history", history, trailing=(None, 4))
    x0 = hist[..., -1, :]
    if behaviour is Behaviour.TRADITIONAL:
        return rollout(x0, np.zeros(x0.shape[:-1] + (n_steps, 2)), dt_s, grade=None)
    if behaviour is Behaviour.SELF_PREDICTION_PATH:
        if self_predictor is None:
            raise ValueError("self_predictor: required for the self_prediction behaviour")
        path = check_array("self_predictor output", self_predictor(hist), trailing=(None, 2))
        if path.shape[-2] < n_steps:  # past the predictor's horizon: its last controls (eq. state_space_horizon)
            full = np.concatenate([np.broadcast_to(x0[..., None, :2], path.shape[:-2] + (1, 2)), path], axis=-2)
            path = extend_modes(full[..., None, :, :], dt_s, n_steps - path.shape[-2], limits=limits)[..., 0, 1:, :]
        return track_path(x0, path[..., :n_steps, :], dt_s, grade=grade, limits=limits)
    controls, usable = controls if controls is not None else _history_controls(
        hist, dt_s, {"history_grade_rad": history_grade_rad, "limits": limits, "valid": valid})
    if behaviour is Behaviour.LAST_STEP_HELD_YAW:
        u = controls[..., -1, :]
    else:
        weight = usable[..., None].astype(float)
        u = (controls * weight).sum(axis=-2) / np.maximum(weight.sum(axis=-2), 1.0)
    u_seq = np.broadcast_to(u[..., None, :], u.shape[:-1] + (n_steps, 2))
    if accel_relax_s is not None:
        a_hold = G_MPS2 * np.sin(np.broadcast_to(history_grade_rad, hist.shape[:-1])[..., -1])
        decay = np.exp(-np.arange(n_steps) * dt_s / accel_relax_s)
        u_seq = u_seq.copy()
        u_seq[..., 0] = a_hold[..., None] + (u[..., 0] - a_hold)[..., None] * decay
    return rollout(x0, u_seq, dt_s, grade=grade)
