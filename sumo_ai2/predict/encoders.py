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
_REL_SCALE_M = 10.0
_VEL_SCALE_MPS = 10.0
_POS_SCALE_M = 50.0


def agent_features(hist_xy: torch.Tensor, hist_valid: torch.Tensor, dt_s: float) -> torch.Tensor:
    """Per-step encoder input (S, N, T_h, N_FEATURES) from positions (S, N, T_h, 2) [m] and validity (S, N, T_h).

    Invalid steps are zeroed (``torch.where``, so NaN or garbage in them cannot leak through).
    """
    valid = hist_valid[..., None]  # (S, N, T, 1)
    xy = torch.where(valid, hist_xy, torch.zeros_like(hist_xy))
    rel = torch.where(valid, xy - xy[..., -1:, :], torch.zeros_like(xy))
    vel = torch.zeros_like(xy)
    both = valid[..., 1:, :] & valid[..., :-1, :]
    vel[..., 1:, :] = torch.where(both, (xy[..., 1:, :] - xy[..., :-1, :]) / dt_s, torch.zeros_like(rel[..., 1:, :]))
    return torch.cat([rel / _REL_SCALE_M, vel / _VEL_SCALE_MPS, xy / _POS_SCALE_M, valid.to(xy.dtype)], dim=-1)


def sinusoid(n_steps: int, dim: int) -> torch.Tensor:
    """Sinusoidal time code (n_steps, dim) as in Vaswani et al. (2017)."""
    pos = torch.arange(n_steps, dtype=torch.float32)[:, None]
    freq = torch.exp(torch.arange(0, dim, 2, dtype=torch.float32) * (-math.log(10000.0) / dim))
    code = torch.zeros(n_steps, dim)
    code[:, 0::2] = torch.sin(pos * freq)
    code[:, 1::2] = torch.cos(pos * freq)
    return code


class GRUEncoder(nn.Module):
    """F_NI as a GRU: features (S, N, T_h, N_FEATURES) -> last hidden state n^(0) (S, N, d)."""

    def __init__(self, cfg: HGTConfig):
        super().__init__()
        self.step_in = nn.Linear(N_FEATURES, cfg.d_model)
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
        self.step_in = nn.Linear(N_FEATURES, cfg.d_model)
        self.step_mix = nn.Linear(cfg.d_model, cfg.d_model)
        self.register_buffer("time_code", sinusoid(cfg.hist_steps, cfg.d_model), persistent=False)
        self.out = nn.Linear(cfg.hist_steps * cfg.d_model, cfg.d_model)

    def forward(self, feats: torch.Tensor) -> torch.Tensor:
        h = F.relu(self.step_mix(F.relu(self.step_in(feats) + self.time_code)))  # (S, N, T, d)
        return self.out(h.flatten(-2))  # (S, N, T*d) -> (S, N, d)
