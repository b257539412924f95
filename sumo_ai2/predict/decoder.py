"""Decoder side of the HGT: the host-plan embedding F_emb and the M decoder heads with their smooth basis."""

from __future__ import annotations

import math

import numpy as np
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

    def per_plan(self, plan_xy):
        """The first layer's plan term (S, B, F) of plans (S, B, T_p, 2) [m]."""
        return plan_xy.flatten(-2) @ self.mlp[0].weight.T / _POS_SCALE_M

    def per_agent(self, cur_xy):
        """The first layer's position term (..., F) of agents at (..., 2) [m], to subtract."""
        w = self.mlp[0].weight  # (F, 2 T_p), columns x_1, y_1, x_2, ...
        return cur_xy @ torch.stack([w[:, 0::2].sum(1), w[:, 1::2].sum(1)]) / _POS_SCALE_M

    def forward(self, plan_xy, cur_xy, plan_valid, rows=None, per_plan=None):
        """``rows`` (s_idx, n_idx) of R agents -> Z (R, B, d) for those agents only; ``per_plan``:
        :meth:`per_plan` of ``plan_xy`` computed before (``plan_xy`` is then not read)."""
        first, act, second = self.mlp
        per_plan = self.per_plan(plan_xy) if per_plan is None else per_plan  # (S, B, F)
        if rows is None:
            pre = per_plan[:, :, None] - self.per_agent(cur_xy)[:, None]  # (S, B, N, F)
            valid = plan_valid[:, None, None, None]
        else:
            pre = per_plan[rows[0]] - self.per_agent(cur_xy[rows])[:, None]  # (R, B, F)
            valid = plan_valid[rows[0]][:, None, None]
        z = second(act(pre + first.bias))
        return torch.where(valid, z, self.no_host)


class DecoderHeads(nn.Module):
    """M independent MLP heads on [n^(L); n^(0); Z] -> residual trajectories (..., M, T_p, 2), logits (..., M).

    The first layer acts on the concatenation; it is evaluated as the nodes' part (once per agent) plus the
    plan's part (once per agent and plan), which is the same sum, with the M heads side by side as one matrix
    (one product instead of M). The smooth basis expands each mode's 2K coefficients into its T_p positions as
    one product with kron(basis^T, I_2)."""

    def __init__(self, cfg: HGTConfig):
        super().__init__()
        k = cfg.decoder_basis or cfg.fut_steps
        d_in, hid, out = 3 * cfg.d_model, cfg.d_head_hidden, 2 * k + 1
        self.d_nodes = 2 * cfg.d_model
        self.fut_steps = cfg.fut_steps
        if cfg.decoder_basis:
            self.register_buffer("basis", smooth_basis(cfg.fut_steps, k), persistent=False)
            self.register_buffer("expand", torch.kron(self.basis.T, torch.eye(2)), persistent=False)  # (2K, 2T)
        else:
            self.basis = self.expand = None
        self.drop = nn.Dropout(cfg.dropout)
        self.w1 = nn.Parameter(torch.randn(cfg.n_modes, d_in, hid) / math.sqrt(d_in))
        self.b1 = nn.Parameter(torch.zeros(cfg.n_modes, hid))
        self.w2 = nn.Parameter(torch.randn(cfg.n_modes, hid, out) * 0.1 / math.sqrt(hid))
        self.b2 = nn.Parameter(torch.zeros(cfg.n_modes, out))

    def forward(self, nodes, z):
        """nodes (..., 2d) broadcastable against z (..., d) (e.g. (S, 1, N, 2d) and (S, B, N, d)).

        Computed mode-major, (M, ..., hid) throughout, so that the second layer is a batched product of
        contiguous operands; the outputs are (..., M, T_p, 2) and (..., M) views of it."""
        dn, m = self.d_nodes, self.b1.shape[0]
        nodes, z = self.drop(nodes), self.drop(z)
        lead = np.broadcast_shapes(tuple(nodes.shape[:-1]), tuple(z.shape[:-1]))  # torch's imports torch.fx
        flat = nodes.reshape(1, -1, dn).expand(m, -1, dn)
        hid = self.b1.shape[1]
        per_agent = torch.baddbmm(self.b1[:, None], flat, self.w1[:, :dn]).view(m, *nodes.shape[:-1], hid)
        pre = torch.matmul(z.reshape(-1, z.shape[-1]), self.w1[:, dn:]).view(m, *z.shape[:-1], hid)  # (M, .., hid)
        if torch.is_grad_enabled() or tuple(z.shape[:-1]) != tuple(lead):
            hidden = self.drop(F.relu(pre + per_agent))
        else:  # inference: in place, no temporaries
            hidden = pre.add_(per_agent).relu_()
        out = torch.baddbmm(self.b2[:, None], hidden.reshape(m, -1, hid), self.w2)  # (M, X, 2K + 1)
        coef = out[..., :-1]  # (M, X, 2K): k-major, (x, y) within
        if self.expand is not None:
            coef = coef @ self.expand  # (M, X, 2 T_p)
        paths = coef.view(m, *lead, self.fut_steps, 2).movedim(0, -3)
        return paths, out[..., -1].view(m, *lead).movedim(0, -1)
