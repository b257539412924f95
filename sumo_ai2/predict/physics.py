"""The physics-only predictor: what the analysis uses outside a checkpoint's training domain.

Same interface as :class:`~sumo_ai2.predict.api.Predictor` (``predict``, ``self_predictor``), no learning:
every ambient vehicle gets the M = 6 constant-acceleration modes of :func:`~sumo_ai2.predict.baselines.
constant_acceleration` (-1, -0.5, -0.2, 0.2, 0.5, 1 m/s^2 along its current heading, no reversing) with equal
probabilities, whatever the host plan; the incidence is empty (no inferred groups). The host's own
"self-prediction" is its constant-velocity path. This is the documented fallback of a run outside the domain
(:func:`~sumo_ai2.predict.model_card.domain_verdict`): HF-TTC then measures the host plans against simple
kinematic futures instead of a model's forecast for traffic it never saw.
"""

from __future__ import annotations

import numpy as np

from sumo_ai2.predict.api import PredictionResult
from sumo_ai2.predict.baselines import DEFAULT_ACCELS_MPS2, constant_acceleration, constant_velocity

DT_S = 0.1
FUT_STEPS = 50


class PhysicsPredictor:
    """Constant-acceleration modes for every agent (module docstring)."""

    n_modes = len(DEFAULT_ACCELS_MPS2)

    def predict(self, batch, host_plans_xy) -> PredictionResult:
        """batch: SceneBatch (S scenes of N); host_plans_xy (S, B, T, 2) (only B is used) -> (S, B, N, M, 50, 2)."""
        p0 = np.asarray(batch.hist_xy, float)[:, :, -1]
        speed = np.asarray(batch.agent_speed_mps, float)[:, :, -1]
        heading = np.asarray(batch.agent_heading_rad, float)[:, :, -1]
        traj, prob = constant_acceleration(np.nan_to_num(p0), np.nan_to_num(speed), np.nan_to_num(heading),
                                           DEFAULT_ACCELS_MPS2, FUT_STEPS, DT_S)  # (S, N, M, T, 2), (S, N, M)
        b = np.asarray(host_plans_xy).shape[1]
        s, n = p0.shape[:2]
        return PredictionResult(np.broadcast_to(traj[:, None], (s, b) + traj.shape[1:]),
                                np.broadcast_to(prob[:, None], (s, b) + prob.shape[1:]),
                                np.zeros((s, n, n), dtype=bool))

    def self_predictor(self, host_lead=None, host_valid=None):
        """Host history (..., T_h, 4) [x, y, heading, speed] -> its constant-velocity path (..., 50, 2)."""

        def predict(history: np.ndarray) -> np.ndarray:
            h = np.asarray(history, float)[..., -1, :]
            return constant_velocity(h[..., :2], h[..., 3], h[..., 2], FUT_STEPS, DT_S)[0][..., 0, :, :]

        return predict
