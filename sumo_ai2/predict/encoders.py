"""History encoders F_NI of the HGT: per-step agent features -> node embedding n^(0) (GRU or MART's MLP)."""

from __future__ import annotations

import math

import torch
import torch.nn.functional as F
from torch import nn

from sumo_ai2.predict.hgt_config import HGTConfig

#: per-step input features: position relative to the agent's current position (2, m / 10), finite-difference
#: velocity (2, m/s / 10), position in the scene frame (2, m / 50), valid flag (1).
N_FEATURES = 7
#: per-step input features of an agent-frame encoder (``HGTConfig.agent_frame``): position relative to the
#: agent's current position (2, m / 10) and finite-difference velocity (2, m/s / 10), both in the agent's own
#: frame at t0 (its heading = +x), and the valid flag (1). Nothing depends on the scene it is seen in.
N_AGENT_FEATURES = 5
#: where the agent is in the scene (added to n^(0) after the history encoder): position at t0 (2, m / 50),
#: heading at t0 (cos, sin) and velocity (2, m/s / 10), in the scene frame; with ``HGTConfig.pose_history`` also
#: its displacement over the last 1 s and 2 s in the scene frame (4, m / 10; 0 where a sample is missing).
N_POSE_FEATURES = 6
N_POSE_HISTORY_FEATURES = 4
_REL_SCALE_M = 10.0
_VEL_SCALE_MPS = 10.0
_POS_SCALE_M = 50.0


def agent_features(hist_xy: torch.Tensor, hist_valid: torch.Tensor, dt_s: float) -> torch.Tensor:
    """Per-step encoder input (S, N, T_h, N_FEATURES) from positions (S, N, T_h, 2) [m] and validity (S, N, T_h).

    Invalid steps are zeroed (``torch.where``, so NaN or garbage in them cannot leak through).
    """
    xy, rel, vel, valid = _steps(hist_xy, hist_valid, dt_s)
    return torch.cat([rel / _REL_SCALE_M, vel / _VEL_SCALE_MPS, xy / _POS_SCALE_M, valid.to(xy.dtype)], dim=-1)


def _steps(hist_xy: torch.Tensor, hist_valid: torch.Tensor, dt_s: float):
    """Positions with invalid steps zeroed, positions relative to t0, finite-difference velocities (each
    (..., T, 2); 0 where a step or its predecessor is invalid) and the validity (..., T, 1)."""
    valid = hist_valid[..., None]
    xy = torch.where(valid, hist_xy, torch.zeros_like(hist_xy))
    rel = torch.where(valid, xy - xy[..., -1:, :], torch.zeros_like(xy))
    vel = torch.zeros_like(xy)
    both = valid[..., 1:, :] & valid[..., :-1, :]
    vel[..., 1:, :] = torch.where(both, (xy[..., 1:, :] - xy[..., :-1, :]) / dt_s, torch.zeros_like(rel[..., 1:, :]))
    return xy, rel, vel, valid


def agent_frame_features(hist_xy: torch.Tensor, hist_valid: torch.Tensor, heading_rad: torch.Tensor,
                         dt_s: float) -> torch.Tensor:
    """Per-step encoder input (..., T_h, N_AGENT_FEATURES) in the agent's own frame: positions (..., T_h, 2)
    [m] and validity (..., T_h) in any frame, the agent's heading at t0 (...) [rad] in that same frame.

    The result is invariant under a rigid motion of the input frame (positions rotated and shifted, headings
    rotated by the same angle): the same vehicle gives the same features in every scene it is in.
    """
    c, s = torch.cos(heading_rad)[..., None], torch.sin(heading_rad)[..., None]  # (..., 1)
    xy, rel, step, valid = _steps(hist_xy, hist_valid, dt_s)

    def own(v):  # rotate by -heading: (..., T, 2) -> along, left of the agent's heading
        return torch.stack([c * v[..., 0] + s * v[..., 1], c * v[..., 1] - s * v[..., 0]], dim=-1)

    return torch.cat([own(rel) / _REL_SCALE_M, own(step) / _VEL_SCALE_MPS, valid.to(xy.dtype)], dim=-1)


def pose_features(cur_xy: torch.Tensor, heading_rad: torch.Tensor, cur_vel: torch.Tensor, hist_xy=None,
                  hist_valid=None) -> torch.Tensor:
    """(..., N_POSE_FEATURES [+ N_POSE_HISTORY_FEATURES]) from positions (..., 2) [m], headings (...) [rad],
    velocities (..., 2) [m/s] at t0 in the scene frame, and with ``hist_xy`` (..., T_h, 2) / ``hist_valid``
    (..., T_h) the displacements over the last 1 s and 2 s."""
    parts = [cur_xy / _POS_SCALE_M, torch.cos(heading_rad)[..., None], torch.sin(heading_rad)[..., None],
             cur_vel / _VEL_SCALE_MPS]
    if hist_xy is not None:
        parts += [d / _REL_SCALE_M for d, _ok in recent_displacements(hist_xy, hist_valid)]
    return torch.cat(parts, dim=-1)


def recent_displacements(hist_xy: torch.Tensor, hist_valid: torch.Tensor, lags=(10, 20)):
    """[(displacement (..., 2) [m], ok (...) bool)] over the last ``lags`` frames (1 s and 2 s) from positions
    (..., T_h, 2) and validity (..., T_h): position at t0 minus the one ``lag`` frames before, 0 where either
    sample is missing."""
    out = []
    for lag in lags:
        lag = min(lag, hist_xy.shape[-2] - 1)
        ok = hist_valid[..., -1] & hist_valid[..., -1 - lag]
        d = hist_xy[..., -1, :] - hist_xy[..., -1 - lag, :]
        out.append((torch.where(ok[..., None], d, torch.zeros_like(d)), ok))
    return out


def sinusoid(n_steps: int, dim: int) -> torch.Tensor:
    """Sinusoidal time code (n_steps, dim) as in Vaswani et al. (2017)."""
    pos = torch.arange(n_steps, dtype=torch.float32)[:, None]
    freq = torch.exp(torch.arange(0, dim, 2, dtype=torch.float32) * (-math.log(10000.0) / dim))
    code = torch.zeros(n_steps, dim)
    code[:, 0::2] = torch.sin(pos * freq)
    code[:, 1::2] = torch.cos(pos * freq)
    return code


class GRUEncoder(nn.Module):
    """F_NI as a GRU: features (..., T_h, N_FEATURES or N_AGENT_FEATURES) -> last hidden state n^(0) (..., d)."""

    def __init__(self, cfg: HGTConfig):
        super().__init__()
        self.step_in = nn.Linear(N_AGENT_FEATURES if cfg.agent_frame else N_FEATURES, cfg.d_model)
        self.gru = nn.GRU(cfg.d_model, cfg.d_model, batch_first=True)

    def forward(self, feats: torch.Tensor) -> torch.Tensor:
        lead = feats.shape[:-2]
        x = F.relu(self.step_in(feats.flatten(0, -3)))  # (S*N, T, d)
        _, h = self.gru(x)
        return h[-1].view(*lead, -1)


class HistoryEncoder(nn.Module):
    """F_NI: features (S, N, T_h, N_FEATURES) -> n^(0) (S, N, d)."""

    def __init__(self, cfg: HGTConfig):
        super().__init__()
        self.step_in = nn.Linear(N_AGENT_FEATURES if cfg.agent_frame else N_FEATURES, cfg.d_model)
        self.step_mix = nn.Linear(cfg.d_model, cfg.d_model)
        self.register_buffer("time_code", sinusoid(cfg.hist_steps, cfg.d_model), persistent=False)
        self.out = nn.Linear(cfg.hist_steps * cfg.d_model, cfg.d_model)

    def forward(self, feats: torch.Tensor) -> torch.Tensor:
        h = F.relu(self.step_mix(F.relu(self.step_in(feats) + self.time_code)))  # (S, N, T, d)
        return self.out(h.flatten(-2))  # (S, N, T*d) -> (S, N, d)
