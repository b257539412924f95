"""SceneBatch (numpy, from ``sumo_ai2.data.scenes``) -> the tensors the HGT consumes, and host plans.

The model reads positions (history x/y relative to the host at t0, host heading = +x) and, where its config
asks for them, each agent's leader-chain features (:mod:`sumo_ai2.data.leaders`); the current velocity of each
agent, speed * (cos psi, sin psi) at t0, anchors the constant-velocity prior its decoder adds residuals to.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch

from sumo_ai2.clock import DT_S
from sumo_ai2.dynamics import plan_hosts


@dataclass
class SceneTensors:
    """Model inputs for S scenes of N agents (host at index 0)."""

    hist_xy: torch.Tensor  # (S, N, T_h, 2) [m]
    hist_valid: torch.Tensor  # (S, N, T_h) bool
    agent_mask: torch.Tensor  # (S, N) bool
    cur_vel: torch.Tensor  # (S, N, 2) [m/s]
    lead: torch.Tensor | None = None  # (S, N, LEAD_WIDTH) leader-chain features; None = no leader known

    def take(self, idx) -> "SceneTensors":
        return SceneTensors(self.hist_xy[idx], self.hist_valid[idx], self.agent_mask[idx], self.cur_vel[idx],
                            None if self.lead is None else self.lead[idx])

    def to(self, device) -> "SceneTensors":
        """The same tensors on ``device`` (no copy when they are there already)."""
        return SceneTensors(self.hist_xy.to(device), self.hist_valid.to(device), self.agent_mask.to(device),
                            self.cur_vel.to(device), None if self.lead is None else self.lead.to(device))


def current_velocity(speed_mps: np.ndarray, heading_rad: np.ndarray) -> np.ndarray:
    """speed (..., T_h) [m/s], heading (..., T_h) [rad] -> velocity at the last step (..., 2) [m/s]; NaN -> 0."""
    v = np.stack([speed_mps[..., -1] * np.cos(heading_rad[..., -1]),
                  speed_mps[..., -1] * np.sin(heading_rad[..., -1])], axis=-1)
    return np.nan_to_num(v, nan=0.0, posinf=0.0, neginf=0.0)


def scene_tensors(batch) -> SceneTensors:
    """A ``SceneBatch`` -> :class:`SceneTensors` (float32)."""
    hist_valid = np.asarray(batch.hist_valid, dtype=bool)
    hist_xy = np.where(hist_valid[..., None], np.asarray(batch.hist_xy, dtype=float), 0.0)
    vel = current_velocity(np.asarray(batch.agent_speed_mps, float), np.asarray(batch.agent_heading_rad, float))
    return SceneTensors(
        hist_xy=torch.as_tensor(hist_xy, dtype=torch.float32),
        hist_valid=torch.as_tensor(hist_valid),
        agent_mask=torch.as_tensor(np.asarray(batch.agent_mask, dtype=bool)),
        cur_vel=torch.as_tensor(vel, dtype=torch.float32),
        lead=None if batch.lead_feat is None else torch.as_tensor(np.asarray(batch.lead_feat), dtype=torch.float32),
    )


def host_plans(batch, behaviours, n_steps: int = 50, self_predictor=None) -> np.ndarray:
    """RK4 host plans (S, B, n_steps, 2) [m], one per behaviour (a :class:`Behaviour` list), in the scene frame."""
    hist = np.asarray(batch.host_hist_state, dtype=float)  # (S, T_h, 4)
    return plan_hosts(hist, DT_S, n_steps, behaviours, self_predictor=self_predictor,
                      valid=batch.hist_valid[:, 0])[..., 1:, :2]
