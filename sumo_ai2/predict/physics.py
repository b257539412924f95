"""The physics-only predictor: what the analysis uses outside a checkpoint's training domain.

Same interface as :class:`~sumo_ai2.predict.api.Predictor` (``predict``, ``self_predictor``), no learning:
every ambient vehicle gets the M = 6 constant-acceleration modes of :func:`~sumo_ai2.predict.baselines.
constant_acceleration` (-1, -0.5, -0.2, 0.2, 0.5, 1 m/s^2 along its current heading, no reversing) with equal
probabilities, whatever the host plan; the incidence is empty (no inferred groups). Where the analysis gives
each slot's lane ahead (``lanes`` of ``predict``, a :class:`~sumo_ai2.dynamics.lane_follow.LaneReference` of S x N rows
in the scene frames), the distances are laid along the lane's centreline at the vehicle's current lateral
offset instead of along its heading, so modes on a curved street stay in their lane rather than cutting into
the oncoming one. The host's own "self-prediction" is its constant-velocity path. This is the documented fallback of a run outside the domain
(:func:`~sumo_ai2.predict.model_card.domain_verdict`): HF-TTC then measures the host plans against simple
kinematic futures instead of a model's forecast for traffic it never saw.
"""

from __future__ import annotations

import numpy as np

from sumo_ai2.clock import DT_S
from sumo_ai2.dynamics.lane_follow import centreline_at
from sumo_ai2.predict.api import PredictionResult
from sumo_ai2.predict.baselines import DEFAULT_ACCELS_MPS2, constant_acceleration, constant_velocity

FUT_STEPS = 50


class PhysicsPredictor:
    """Constant-acceleration modes for every agent (module docstring)."""

    n_modes = len(DEFAULT_ACCELS_MPS2)
    follows_lanes = True  # the analysis gives ``predict`` each slot's lane (``lanes``)

    def prepare(self, batch) -> tuple[None, None]:
        """The learnt predictor's interface (:meth:`~sumo_ai2.predict.api.Predictor.prepare`): nothing is
        shared between the hosts' self-prediction and the scenes' prediction."""
        return None, None

    def predict(self, batch, host_plans_xy, rows=None, out=None, prepared=None, lanes=None) -> PredictionResult:
        """batch: SceneBatch (S scenes of N); host_plans_xy (S, B, T, 2) (only B is used) -> (S, B, N, M, 50, 2).
        ``rows`` and ``prepared`` are accepted for the learnt predictor's interface (every row is computed: it
        is cheap); ``out``, when given, receives the paths; ``lanes``: each slot's lane ahead (S x N rows, scene
        frames) or None (modes along the headings)."""
        p0 = np.asarray(batch.hist_xy, float)[:, :, -1]
        speed = np.asarray(batch.agent_speed_mps, float)[:, :, -1]
        heading = np.asarray(batch.agent_heading_rad, float)[:, :, -1]
        traj, prob = constant_acceleration(np.nan_to_num(p0), np.nan_to_num(speed), np.nan_to_num(heading),
                                           DEFAULT_ACCELS_MPS2, FUT_STEPS, DT_S)  # (S, N, M, T, 2), (S, N, M)
        b = np.asarray(host_plans_xy).shape[1]
        s, n = p0.shape[:2]
        ref = lanes
        if ref is not None and len(ref.valid) == s * n and ref.valid.any():
            traj = _along_lanes(traj, np.nan_to_num(p0), ref)
        paths = np.broadcast_to(traj[:, None], (s, b) + traj.shape[1:])
        if out is not None:
            out[...] = paths
        return PredictionResult(paths if out is None else out,
                                np.broadcast_to(prob[:, None], (s, b) + prob.shape[1:]),
                                np.zeros((s, n, n), dtype=bool))

    def self_predictor(self, host_lead=None, host_valid=None, prepared=None):
        """Host history (..., T_h, 4) [x, y, heading, speed] -> its constant-velocity path (..., 50, 2)."""

        def predict(history: np.ndarray) -> np.ndarray:
            h = np.asarray(history, float)[..., -1, :]
            return constant_velocity(h[..., :2], h[..., 3], h[..., 2], FUT_STEPS, DT_S)[0][..., 0, :, :]

        return predict


def _along_lanes(traj: np.ndarray, p0: np.ndarray, ref) -> np.ndarray:
    """Straight modes (S, N, M, T, 2) -> the same distances along each slot's lane centreline (valid rows)."""
    s_, n_, m_, t_ = traj.shape[:4]
    dist = np.linalg.norm(traj - p0[:, :, None, None, :], axis=-1).reshape(s_ * n_, m_ * t_)
    rows = np.nonzero(ref.valid)[0]
    xy, tangent = centreline_at(ref.centre_xy[rows], ref.ds_m, dist[rows])  # (R, M*T, 2)
    normal = np.stack([-tangent[..., 1], tangent[..., 0]], axis=-1)
    out = traj.reshape(s_ * n_, m_ * t_, 2).copy()
    out[rows] = xy + ref.offset_m[rows, None, None] * normal
    return out.reshape(traj.shape)
