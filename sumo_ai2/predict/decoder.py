"""Decoder side of the HGT: the host-plan embedding F_emb and the M decoder heads with their smooth basis."""

from __future__ import annotations

import math

import torch
import torch.nn.functional as F
from torch import nn

from sumo_ai2.predict.encoders import _POS_SCALE_M
from sumo_ai2.predict.hgt_config import HGTConfig


def smooth_basis(n_steps: int, k: int) -> torch.Tensor:
    """(n_steps, k) orthonormal columns spanning tau, tau^2, .., tau^k with tau = t / n_steps (zero at t = 0)."""
    tau = torch.arange(1, n_steps + 1, dtype=torch.float64) / n_steps
    mono = torch.stack([tau ** (i + 1) for i in range(k)], dim=-1)
    q, _ = torch.linalg.qr(mono)
    return (q * math.sqrt(n_steps)).to(torch.float32)  # columns of RMS 1, so coefficients are in metres


class PlanEmbedding(nn.Module):
    """F_emb: host plan (S, B, T_p, 2) relative to agent positions (S, N, 2) -> Z (S, B, N, d)."""

    def __init__(self, cfg: HGTConfig):
        super().__init__()
        self.mlp = nn.Sequential(nn.Linear(2 * cfg.fut_steps, cfg.d_ffn), nn.ReLU(), nn.Linear(cfg.d_ffn, cfg.d_model))
        self.no_host = nn.Parameter(torch.zeros(cfg.d_model))

    def forward(self, plan_xy, cur_xy, plan_valid):
        rel = plan_xy[:, :, None] - cur_xy[:, None, :, None, :]  # (S, B, N, T, 2)
        z = self.mlp(rel.flatten(-2) / _POS_SCALE_M)  # (S, B, N, d)
        return torch.where(plan_valid[:, None, None, None], z, self.no_host)


class DecoderHeads(nn.Module):
    """M independent MLP heads: (..., 3d) -> residual trajectories (..., M, T_p, 2) and logits (..., M)."""

    def __init__(self, cfg: HGTConfig):
        super().__init__()
        k = cfg.decoder_basis or cfg.fut_steps
        d_in, hid, out = 3 * cfg.d_model, cfg.d_head_hidden, 2 * k + 1
        self.fut_steps = cfg.fut_steps
        if cfg.decoder_basis:
            self.register_buffer("basis", smooth_basis(cfg.fut_steps, k), persistent=False)
        else:
            self.basis = None
        self.drop = nn.Dropout(cfg.dropout)
        self.w1 = nn.Parameter(torch.randn(cfg.n_modes, d_in, hid) / math.sqrt(d_in))
        self.b1 = nn.Parameter(torch.zeros(cfg.n_modes, hid))
        self.w2 = nn.Parameter(torch.randn(cfg.n_modes, hid, out) * 0.1 / math.sqrt(hid))
        self.b2 = nn.Parameter(torch.zeros(cfg.n_modes, out))

    def forward(self, x):
        pre = torch.einsum("...i,mih->...mh", self.drop(x), self.w1) + self.b1
        hidden = self.drop(F.relu(pre))  # (..., M, hid)
        out = torch.einsum("...mh,mho->...mo", hidden, self.w2) + self.b2  # (..., M, 2*T_p + 1)
        coef = out[..., :-1].unflatten(-1, (-1, 2))  # (..., M, K, 2)
        if self.basis is not None:
            coef = torch.einsum("tk,...kc->...tc", self.basis, coef)
        return coef, out[..., -1]
