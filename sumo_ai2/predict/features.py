"""SceneBatch (numpy, from ``sumo_ai2.data.scenes``) -> the tensors the HGT consumes, and host plans.

The model reads positions (history x/y relative to the host at t0, host heading = +x) and, where its config
asks for them, each agent's leader-chain features (:mod:`sumo_ai2.data.leaders`); the current velocity of each
agent, speed * (cos psi, sin psi) at t0, anchors the constant-velocity prior its decoder adds residuals to.
"""

from __future__ import annotations

from dataclasses import dataclass, fields

import numpy as np
import pandas as pd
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
    heading: torch.Tensor | None = None  # (S, N) heading at t0 [rad] in the scene frame; None = from cur_vel
    key: torch.Tensor | None = None  # (S, N) int64: one number per (vehicle, t0), -1 for empty slots; None = unknown

    def map(self, fn) -> "SceneTensors":
        """``fn`` applied to every tensor (None stays None)."""
        return SceneTensors(**{f.name: None if getattr(self, f.name) is None else fn(getattr(self, f.name))
                               for f in fields(self)})

    def take(self, idx) -> "SceneTensors":
        return self.map(lambda t: t[idx])

    def to(self, device) -> "SceneTensors":
        """The same tensors on ``device`` (no copy when they are there already)."""
        return self.map(lambda t: t.to(device))

    def cat(self, other: "SceneTensors") -> "SceneTensors":
        """Both sets' scenes (same N, T_h); an optional field missing in either is dropped (None). Keys are
        offset so that the two sets' vehicles stay apart."""
        out = {}
        for f in fields(self):
            a, b = getattr(self, f.name), getattr(other, f.name)
            if a is None or b is None:
                out[f.name] = None
            elif f.name == "key":
                out[f.name] = torch.cat([a, torch.where(b >= 0, b + int(a.max()) + 1, b)])
            else:
                out[f.name] = torch.cat([a, b])
        return SceneTensors(**out)

    def model_inputs(self) -> dict:
        """The optional inputs of :meth:`~sumo_ai2.predict.model.HGT.encode` as keyword arguments."""
        return {"lead": self.lead, "heading": self.heading, "agent_key": self.key}


def agent_keys(track_ids: np.ndarray, t0_frame: np.ndarray, mask: np.ndarray) -> np.ndarray:
    """(S, N) int64, equal for the slots that hold the same vehicle at the same t0 (-1 for empty slots): what
    lets an agent-frame encoder embed each vehicle's history once however many scenes it is in."""
    s, n = mask.shape
    ids = np.asarray(track_ids, dtype=object).ravel()
    t0 = np.repeat(np.asarray(t0_frame, dtype=np.int64), n)
    one_t0 = len(t0) == 0 or (t0 == t0[0]).all()  # a live step: the ids alone
    key = pd.factorize(ids)[0] if one_t0 else pd.factorize(pd.MultiIndex.from_arrays([ids, t0]))[0]
    return np.where(np.asarray(mask, bool).ravel(), key, -1).reshape(s, n).astype(np.int64)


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
        heading=torch.as_tensor(np.nan_to_num(np.asarray(batch.agent_heading_rad, float)[..., -1]),
                                dtype=torch.float32),
        key=torch.as_tensor(agent_keys(batch.track_ids, batch.t0_frame, batch.agent_mask)),
    )


def host_plans(batch, behaviours, n_steps: int = 50, self_predictor=None) -> np.ndarray:
    """RK4 host plans (S, B, n_steps, 2) [m], one per behaviour (a :class:`Behaviour` list), in the scene frame."""
    hist = np.asarray(batch.host_hist_state, dtype=float)  # (S, T_h, 4)
    return plan_hosts(hist, DT_S, n_steps, behaviours, self_predictor=self_predictor,
                      valid=batch.hist_valid[:, 0])[..., 1:, :2]
