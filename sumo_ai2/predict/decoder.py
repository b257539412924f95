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
    """F_emb: host plan (S, B, T_p, 2) relative to agent positions (S, N, 2) -> Z (S, B, N, d).

    The MLP's first layer is linear in (plan - agent position), so it is evaluated as W plan (once per plan)
    minus (the sums of W's x and y columns) . position (once per agent): the same numbers as on the flattened
    relative plan up to float32 rounding, at a fraction of the cost."""

    def __init__(self, cfg: HGTConfig):
        super().__init__()
        self.mlp = nn.Sequential(nn.Linear(2 * cfg.fut_steps, cfg.d_ffn), nn.ReLU(), nn.Linear(cfg.d_ffn, cfg.d_model))
        self.no_host = nn.Parameter(torch.zeros(cfg.d_model))

    def forward(self, plan_xy, cur_xy, plan_valid, rows=None):
        """``rows`` (s_idx, n_idx) of R agents -> Z (R, B, d) for those agents only."""
        first, act, second = self.mlp
        w = first.weight  # (F, 2 T_p), columns x_1, y_1, x_2, ...
        per_plan = plan_xy.flatten(-2) @ w.T / _POS_SCALE_M  # (S, B, F)
        per_agent = cur_xy @ torch.stack([w[:, 0::2].sum(1), w[:, 1::2].sum(1)]) / _POS_SCALE_M  # (S, N, F)
        if rows is None:
            pre = per_plan[:, :, None] - per_agent[:, None]  # (S, B, N, F)
            valid = plan_valid[:, None, None, None]
        else:
            pre = per_plan[rows[0]] - per_agent[rows][:, None]  # (R, B, F)
            valid = plan_valid[rows[0]][:, None, None]
        z = second(act(pre + first.bias))
        return torch.where(valid, z, self.no_host)


class DecoderHeads(nn.Module):
    """M independent MLP heads on [n^(L); n^(0); Z] -> residual trajectories (..., M, T_p, 2), logits (..., M).

    The first layer acts on the concatenation; it is evaluated as the nodes' part (once per agent) plus the
    plan's part (once per agent and plan), which is the same sum."""

    def __init__(self, cfg: HGTConfig):
        super().__init__()
        k = cfg.decoder_basis or cfg.fut_steps
        d_in, hid, out = 3 * cfg.d_model, cfg.d_head_hidden, 2 * k + 1
        self.d_nodes = 2 * cfg.d_model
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

    def forward(self, nodes, z):
        """nodes (..., 2d) broadcastable against z (..., d) (e.g. (S, 1, N, 2d) and (S, B, N, d))."""
        dn = self.d_nodes
        pre = (torch.einsum("...i,mih->...mh", self.drop(nodes), self.w1[:, :dn]) + self.b1
               + torch.einsum("...i,mih->...mh", self.drop(z), self.w1[:, dn:]))
        hidden = self.drop(F.relu(pre))  # (..., M, hid)
        out = torch.einsum("...mh,mho->...mo", hidden, self.w2) + self.b2  # (..., M, 2K + 1)
        coef = out[..., :-1].unflatten(-1, (-1, 2))  # (..., M, K, 2)
        if self.basis is not None:
            coef = torch.einsum("tk,...kc->...tc", self.basis, coef)
        return coef, out[..., -1]
