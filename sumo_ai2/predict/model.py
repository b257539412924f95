"""Hypergraph transformer (HGT) trajectory predictor (paper Section 3.2): topology, layers and the whole model.

The pieces live beside it: ``hgt_config`` (HGTConfig), ``encoders`` (F_NI), ``decoder`` (F_emb and the heads).

Pipeline for S scenes of N agents (padded; ``agent_mask`` marks real ones), history T_h, future T_p:

1. ``GRUEncoder`` (F_NI, Eq. hist_embed; default) runs a GRU over the per-step features and keeps its last
   state; ``HistoryEncoder`` (``encoder = "mlp"``) is MART's Linear + sinusoidal time code -> flatten ->
   Linear. Either gives node features n^(0) (S, N, d). The GRU generalises better on the small NGSIM set
   (121 training vehicles): most probable RMSE@50 3.01 m against 3.41 m, with the changes below.
2. ``infer_incidence`` (HTI): A_ij = cos(n_i^(0), n_j^(0)), G_ij = 1[A_ij >= tau] (diagonal forced to 1), row i
   is hyperedge "agents similar to i"; incidence H[v, e] = G[e, v], restricted to real agents.
3. ``HGTLayer`` x L: q_i = n_i W^Q_n + mean_{e ni i} h_e W^Q_h (same for k, v); multi-head attention over all
   real agents; n^(l+1) = LN(n^(l) + FFN(attn)); m_e = ReLU([h_e; mean_{j in e} n_j^(l+1)] W_m);
   h^(l+1) = LN(h + MLP(m)).  The HGT-GNN ablation (``Interaction.GRAPH``) drops the hyperedges and lets node i
   attend only to its graph neighbours G_ij = 1 (pairwise edges).
4. ``PlanEmbedding`` (F_emb): the host's future (true in training, an RK4 plan per behaviour in evaluation),
   taken relative to each agent's current position, flattened through an MLP -> Z (S, B, N, d); a learned
   "no host" vector replaces it where the host is absent (host dropout in training, self-prediction).
5. ``DecoderHeads``: M independent MLP heads on [n^(L); n^(0); Z] -> a residual path and one logit each.
   The residual is a combination of K = ``decoder_basis`` smooth functions of time per axis (orthonormal
   polynomials tau .. tau^K, tau = t / T_p, zero at t0), so a head outputs 2K numbers instead of 2 T_p:
   a smoothness prior that curbs over-fitting. Mode m's path is a constant-acceleration prior
   (acceleration a_m along the current heading, a fixed anchor per head, so the heads start out diverse)
   plus its residual; softmax over the M logits gives the mode probabilities. With ``central_mode`` mode 0's
   path is replaced by the probability-weighted mean of modes 1..M-1 (weights softmax of their logits):
   with the mixture average of :mod:`sumo_ai2.predict.loss` it is trained as the conditional mean while the
   other modes spread by winner-takes-all, so the most probable mode is a good single guess without
   shrinking the others.
6. With ``pair_history`` the pair terms of the relative attention also see the displacement of agent j
   minus that of agent i over the last 1 s and 2 s (how a gap has been closing), not only the state at t0.
7. With ``leader_features`` each agent's leader-chain features (:mod:`sumo_ai2.data.leaders`: gap, relative
   speed and recent speed change of the first three vehicles ahead in its lane band, found among all vehicles
   of the frame, not only the scene's) pass through an MLP and are added to n^(0). On the simulated highway the
   leaders that matter are mostly outside the 40 m scene (only 35 % of scored agents have their leader in it).

Everything before step 4 does not depend on the host plan, so ``encode`` runs once per scene and ``decode``
once per behaviour hypothesis B. With ``agent_frame`` (the shipped checkpoints) step 1 sees each agent's history
in its own frame and adds the agent's pose in the scene to n^(0), so the history encoder runs once per vehicle,
not once per scene it appears in (``HGT.embed_history``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import torch
import torch.nn.functional as F
from torch import nn

from sumo_ai2.data.leaders import LEAD_WIDTH
from sumo_ai2.predict.decoder import DecoderHeads, PlanEmbedding, smooth_basis
from sumo_ai2.predict.encoders import (_POS_SCALE_M, _REL_SCALE_M, _VEL_SCALE_MPS, N_POSE_FEATURES,
                                       N_POSE_HISTORY_FEATURES, GRUEncoder, HistoryEncoder, agent_features,
                                       agent_frame_features, pose_features, recent_displacements)
from sumo_ai2.predict.hgt_config import HGTConfig, Interaction

__all__ = ["HGT", "HGTConfig", "Interaction", "Encoded", "infer_incidence", "smooth_basis"]


def infer_incidence(n0: torch.Tensor, agent_mask: torch.Tensor, tau: float) -> torch.Tensor:
    """Hypergraph topology inference: incidence H (S, N, E = N) bool, H[s, v, e] = agent v is in hyperedge e.

    Hyperedge e is {j : cos(n_e, n_j) >= tau} and always contains e itself; only real agents belong to or own
    hyperedges. tau <= -1 gives one group of all real agents; tau > 1 gives singletons.
    """
    z = F.normalize(n0, dim=-1)
    g = (z @ z.transpose(-1, -2)) >= tau  # (S, N, N): G[e, j]
    g = g | torch.eye(n0.shape[-2], dtype=torch.bool, device=n0.device)
    g = g & agent_mask[:, :, None] & agent_mask[:, None, :]
    return g.transpose(-1, -2)  # H[v, e] = G[e, v]


def _pair_history(hist_xy: torch.Tensor, valid: torch.Tensor) -> torch.Tensor:
    """(S, N, N, 4): displacement of key j minus that of query i over the last 1 s and 2 s (m / 10); 0 where
    either agent misses one of the steps."""
    out = []
    for d, ok in recent_displacements(hist_xy, valid):  # (S, N, 2), (S, N)
        both = (ok[:, None] & ok[:, :, None])[..., None]
        out.append(torch.where(both, d[:, None] - d[:, :, None], torch.zeros(())) / _REL_SCALE_M)
    return torch.cat(out, dim=-1)


def _mean_over(member: torch.Tensor, x: torch.Tensor) -> torch.Tensor:
    """Mean of rows of x (S, K, C) selected by bool member (S, R, K) -> (S, R, C); empty selections give 0."""
    w = member.to(x.dtype)
    return (w @ x) / w.sum(-1, keepdim=True).clamp(min=1.0)


class GroupAttention(nn.Module):
    """Multi-head attention whose q/k/v add the mean of the node's incident hyperedge projections.

    With ``relative_attention`` the keys and values seen by query i also add a projection r_ij of the pair
    features of agents i and j (relative position and velocity at t0), as in Shaw et al. (2018):
    alpha_ij = softmax_j(q_i . (k_j + r_ij) / sqrt(d_h)), n~_i = sum_j alpha_ij (v_j + r_ij).
    """

    def __init__(self, cfg: HGTConfig, with_edges: bool):
        super().__init__()
        self.n_heads = cfg.n_heads
        self.node_qkv = nn.Linear(cfg.d_model, 3 * cfg.d_model)  # W^Q_n, W^K_n, W^V_n
        self.edge_qkv = nn.Linear(cfg.d_model, 3 * cfg.d_model, bias=False) if with_edges else None  # W_h
        self.pair_proj = nn.Linear(cfg.d_model, cfg.d_model) if cfg.relative_attention else None
        self.proj = nn.Linear(cfg.d_model, cfg.d_model)

    def forward(self, n, h, incidence, allowed, pair):
        """n (S, N, d), h (S, E, d) or None, incidence (S, N, E), allowed (S, N, N) query i may attend key j,
        pair: (pair_hidden (S, N, N, d'), pair_out) with the pair embedding pair_ij = pair_out(pair_hidden_ij)
        (used with relative attention; None without it).

        r_ij = W_r pair_ij + b_r is affine in pair_hidden_ij: r_ij = W_c pair_hidden_ij + b_c with
        W_c = W_r W_out, b_c = W_r b_out + b_r. Per head (W_c^h, b_c^h its rows) the same sums are then taken
        without forming r (S, N, N, d):
            q_i . r_ij = (W_c^h^T q_i) . pair_hidden_ij + q_i . b_c^h
            sum_j alpha_ij r_ij = W_c^h (sum_j alpha_ij pair_hidden_ij) + b_c^h     (sum_j alpha_ij = 1)
        """
        s, k, d = n.shape
        nh, hs = self.n_heads, d // self.n_heads
        qkv = self.node_qkv(n)
        if self.edge_qkv is not None:
            qkv = qkv + _mean_over(incidence, self.edge_qkv(h))  # (S, N, 3d)
        q_n, key, v = (t.view(s, k, nh, hs) for t in qkv.split(d, -1))  # (S, N, nh, hs)
        q, key, v = q_n.transpose(1, 2), key.transpose(1, 2), v.transpose(1, 2)  # (S, nh, N, hs)
        if self.pair_proj is None:
            y = F.scaled_dot_product_attention(q, key, v, attn_mask=allowed[:, None])  # (S, nh, N, hs)
        else:
            pair_hidden, pair_out = pair
            w_c = (self.pair_proj.weight @ pair_out.weight).view(nh, hs, -1)  # (nh, hs, d')
            b_c = (self.pair_proj.weight @ pair_out.bias + self.pair_proj.bias).view(nh, hs)
            q_w = torch.einsum("sihc,hce->sihe", q_n, w_c)  # (S, i, nh, d')
            q_r = (pair_hidden @ q_w.transpose(-1, -2)).permute(0, 3, 1, 2)  # (S, nh, i, j)
            q_b = (q_n * b_c).sum(-1).transpose(1, 2)[..., None]  # (S, nh, i, 1)
            att = (q @ key.transpose(-1, -2) + q_r + q_b) / math.sqrt(hs)  # (S, nh, N, N)
            att = torch.softmax(att.masked_fill(~allowed[:, None], float("-inf")), dim=-1)
            a_h = att.transpose(1, 2) @ pair_hidden  # (S, i, nh, d')
            att_r = torch.einsum("sihe,hce->sihc", a_h, w_c) + b_c  # (S, i, nh, hs)
            y = att @ v + att_r.transpose(1, 2)  # (S, nh, N, hs)
        return self.proj(y.transpose(1, 2).reshape(s, k, d))  # (S, N, d)


class HGTLayer(nn.Module):
    """One hypergraph-transformer layer updating nodes and (for the hypergraph) hyperedges."""

    def __init__(self, cfg: HGTConfig):
        super().__init__()
        self.with_edges = cfg.interaction is Interaction.HYPERGRAPH
        self.attn = GroupAttention(cfg, self.with_edges)
        self.ffn = nn.Sequential(nn.Linear(cfg.d_model, cfg.d_ffn), nn.ReLU(), nn.Linear(cfg.d_ffn, cfg.d_model))
        self.ln_node = nn.LayerNorm(cfg.d_model)
        if self.with_edges:
            self.msg = nn.Linear(2 * cfg.d_model, cfg.d_model)  # W_m
            self.edge_ffn = nn.Sequential(nn.Linear(cfg.d_model, cfg.d_ffn), nn.ReLU(),
                                          nn.Linear(cfg.d_ffn, cfg.d_model))  # F_h
            self.ln_edge = nn.LayerNorm(cfg.d_model)

    def forward(self, n, h, incidence, allowed, pair):
        """``pair``: as in :meth:`GroupAttention.forward`."""
        n = self.ln_node(n + self.ffn(self.attn(n, h, incidence, allowed, pair)))
        if self.with_edges:
            members = _mean_over(incidence.transpose(-1, -2), n)  # (S, E, d)
            m = F.relu(self.msg(torch.cat([h, members], dim=-1)))
            h = self.ln_edge(h + self.edge_ffn(m))
        return n, h


@dataclass
class Encoded:
    """Plan-independent part of a forward pass (computed once per scene)."""

    n0: torch.Tensor  # (S, N, d) history embedding
    n_final: torch.Tensor  # (S, N, d) after L layers
    incidence: torch.Tensor  # (S, N, E) bool
    cur_xy: torch.Tensor  # (S, N, 2) current positions [m]
    cur_vel: torch.Tensor  # (S, N, 2) current velocities [m/s]


class HGT(nn.Module):
    """The hypergraph transformer predictor; see the module docstring."""

    def __init__(self, cfg: HGTConfig):
        super().__init__()
        self.cfg = cfg
        self.encoder = GRUEncoder(cfg) if cfg.encoder == "gru" else HistoryEncoder(cfg)
        self.edge_init = nn.Sequential(nn.Linear(cfg.d_model, cfg.d_model), nn.ReLU(),
                                       nn.Linear(cfg.d_model, cfg.d_model))
        self.layers = nn.ModuleList(HGTLayer(cfg) for _ in range(cfg.n_layers))
        if cfg.relative_attention:
            self.pair = nn.Sequential(nn.Linear(8 if cfg.pair_history else 4, cfg.d_model), nn.ReLU(), nn.Linear(cfg.d_model, cfg.d_model))
        if cfg.leader_features:
            self.lead_in = nn.Sequential(nn.Linear(LEAD_WIDTH, cfg.d_model), nn.ReLU(), nn.Linear(cfg.d_model, cfg.d_model))
        if cfg.agent_frame:
            n_pose = N_POSE_FEATURES + (N_POSE_HISTORY_FEATURES if cfg.pose_history else 0)
            self.pose_in = nn.Sequential(nn.Linear(n_pose, cfg.d_model), nn.ReLU(),
                                         nn.Linear(cfg.d_model, cfg.d_model))
        self.plan = PlanEmbedding(cfg)
        self.heads = DecoderHeads(cfg)
        self.register_buffer("t_s", cfg.dt_s * torch.arange(1, cfg.fut_steps + 1, dtype=torch.float32),
                             persistent=False)
        accel = torch.linspace(-cfg.anchor_accel_mps2, cfg.anchor_accel_mps2, cfg.n_modes)
        self.register_buffer("accel_mps2", accel if cfg.n_modes > 1 else torch.zeros(1), persistent=False)

    def anchors(self, cur_xy, cur_vel):
        """Constant-acceleration priors (S, N, M, T_p, 2) from positions and velocities (S, N, 2)."""
        speed = cur_vel.norm(dim=-1, keepdim=True)  # (S, N, 1)
        u = cur_vel / speed.clamp(min=1e-3)  # unit heading (0 when standing)
        v0, a, t = speed[..., None], self.accel_mps2[:, None], self.t_s  # (S, N, 1, 1), (M, 1), (T,)
        t_stop = torch.where(a < 0, v0 / (-a).clamp(min=1e-6), torch.full_like(v0, float("inf")))
        s_m = torch.where(t < t_stop, v0 * t + 0.5 * a * t**2, v0**2 / (2 * (-a).clamp(min=1e-6)))  # (S,N,M,T)
        return cur_xy[:, :, None, None, :] + s_m[..., None] * u[:, :, None, None, :]

    def embed_history(self, hist_xy, valid, agent_mask, cur_vel, heading=None, agent_key=None):
        """The history encoder's n^(0) (S, N, d), before leader features (arguments as :meth:`encode`).

        With ``agent_frame`` and ``agent_key`` each distinct key (a vehicle at a t0) is encoded once, from its
        first slot, and copied to its other slots: the agent-frame features are the same in every scene up to
        float32 rounding (:func:`~sumo_ai2.predict.encoders.agent_frame_features`). The pose features of each
        slot are added after that.
        """
        dt = self.cfg.dt_s
        if not self.cfg.agent_frame:
            return self.encoder(agent_features(hist_xy, valid, dt))
        if heading is None:
            heading = torch.atan2(cur_vel[..., 1], cur_vel[..., 0])
        past = (hist_xy, valid) if self.cfg.pose_history else (None, None)
        pose = self.pose_in(pose_features(hist_xy[:, :, -1], heading, cur_vel, *past))
        if agent_key is None:
            return self.encoder(agent_frame_features(hist_xy, valid, heading, dt)) + pose
        s, n = agent_mask.shape
        key = torch.where(agent_mask, agent_key, -1).flatten()
        rows = torch.nonzero(key >= 0).squeeze(-1)
        uniq, inverse = torch.unique(key[rows], return_inverse=True)
        first = torch.full((len(uniq),), s * n, dtype=rows.dtype, device=rows.device)
        first = first.scatter_reduce(0, inverse, rows, reduce="amin")  # each vehicle's first slot
        emb = self.encoder(agent_frame_features(hist_xy.flatten(0, 1)[first], valid.flatten(0, 1)[first],
                                                heading.flatten()[first], dt))  # (V, d)
        out = torch.zeros(s * n, emb.shape[-1], dtype=emb.dtype, device=emb.device)
        out[rows] = emb[inverse]
        return out.view(s, n, -1) + pose

    def encode(self, hist_xy, hist_valid, agent_mask, cur_vel, lead=None, heading=None, agent_key=None,
               n_hist=None) -> Encoded:
        """hist_xy (S, N, T_h, 2) [m], hist_valid (S, N, T_h), agent_mask (S, N), cur_vel (S, N, 2) [m/s],
        lead (S, N, LEAD_WIDTH) leader-chain features or None (= no leader known; used with
        ``leader_features``); heading (S, N) [rad] at t0 and agent_key (S, N) int64 (one value per vehicle and
        t0) are used with ``agent_frame`` (heading None: the direction of ``cur_vel``; key None: every slot
        encoded on its own); n_hist (S, N, d), when given, is :meth:`embed_history`'s result computed before
        (e.g. over a larger batch, so that each vehicle is encoded once)."""
        real = agent_mask[:, :, None]
        valid = hist_valid & real
        n0 = self.embed_history(hist_xy, valid, agent_mask, cur_vel, heading, agent_key) if n_hist is None else n_hist
        if self.cfg.leader_features:
            if lead is None:
                lead = torch.zeros(*agent_mask.shape, LEAD_WIDTH, device=agent_mask.device)
                lead[..., 0] = 0.46  # a car's length / 10 m
            n0 = n0 + self.lead_in(lead)
        n0 = torch.where(real, n0, torch.zeros(()))  # (S, N, d)
        incidence = infer_incidence(n0, agent_mask, self.cfg.tau)
        eye = torch.eye(n0.shape[1], dtype=torch.bool, device=n0.device)
        if self.cfg.interaction is Interaction.GRAPH:
            allowed = incidence.transpose(-1, -2) | eye  # (S, N, N): pairwise edges G_ij only
        elif self.cfg.attention_scope == "hyperedges":
            inc = incidence.to(n0.dtype)
            allowed = (inc @ inc.transpose(-1, -2) > 0) | eye  # keys sharing a hyperedge with query i
        else:
            allowed = agent_mask[:, None, :] | eye  # every real key, self for padded queries
        h = self.edge_init(_mean_over(incidence.transpose(-1, -2), n0))  # (S, E, d)
        n = n0
        cur_xy = torch.where(real, hist_xy[:, :, -1], torch.zeros(()))
        cur_vel = torch.where(real, cur_vel, torch.zeros(()))
        pair = None
        if self.cfg.relative_attention:
            rel = torch.cat([(cur_xy[:, None] - cur_xy[:, :, None]) / _POS_SCALE_M,
                             (cur_vel[:, None] - cur_vel[:, :, None]) / _VEL_SCALE_MPS]
                            + ([_pair_history(hist_xy, valid)] if self.cfg.pair_history else []), dim=-1)
            # the pair MLP's hidden layer (S, N, N, d): row i = query agent, column j = key agent; its output
            # layer is folded into each attention layer's pair terms (GroupAttention.forward)
            pair = (self.pair[1](self.pair[0](rel)), self.pair[2])
        for layer in self.layers:
            n, h = layer(n, h, incidence, allowed, pair)
        return Encoded(n0, n, incidence, cur_xy, cur_vel)

    def decode(self, enc: Encoded, plan_xy, plan_valid, rows=None):
        """plan_xy (S, B, T_p, 2) [m], plan_valid (S,) -> traj (S, B, N, M, T_p, 2), logits (S, B, N, M).

        ``rows`` (S, N) bool decodes only those agents (e.g. the ambient ones: the host's and empty slots'
        outputs are not needed) -> traj (R, B, M, T_p, 2), logits (R, B, M) in ``nonzero(rows)`` order. The
        plan-independent part of the heads' first layer is computed once per agent, not once per plan
        (:class:`DecoderHeads`), and the plan embedding's first layer once per plan (:class:`PlanEmbedding`).
        """
        if rows is None:
            z = self.plan(plan_xy, enc.cur_xy, plan_valid)  # (S, B, N, d)
            nodes = torch.cat([enc.n_final, enc.n0], dim=-1)[:, None]  # (S, 1, N, 2d)
            return self._decode(nodes, z, self.anchors(enc.cur_xy, enc.cur_vel)[:, None])
        parts = list(self.decode_rows(enc, plan_xy, plan_valid, rows))
        return torch.cat([p[2] for p in parts]), torch.cat([p[3] for p in parts])

    def decode_rows(self, enc: Encoded, plan_xy, plan_valid, rows, block: int = 256, residual: bool = False):
        """:meth:`decode` of the agents ``rows`` (S, N) bool in blocks of ``block`` agents: yields (lo, hi, traj
        (hi - lo, B, M, T_p, 2), logits (hi - lo, B, M)) for the agents lo..hi of ``nonzero(rows)`` order.

        Blocks keep a block's temporaries (about 3 MB for 256 agents and 4 plans) in the CPU's cache; the
        plans' first-layer term is computed once for all blocks. ``residual``: traj is the heads' output alone,
        before the priors and the central mode (:mod:`~sumo_ai2.predict.finish` adds them at inference)."""
        s_idx, n_idx = torch.nonzero(rows, as_tuple=True)
        per_plan = self.plan.per_plan(plan_xy)
        nodes = torch.cat([enc.n_final, enc.n0], dim=-1)  # (S, N, 2d)
        for lo in range(0, max(len(s_idx), 1), block):  # no rows: one empty block (empty outputs)
            si, ni = s_idx[lo:lo + block], n_idx[lo:lo + block]
            z = self.plan(None, enc.cur_xy, plan_valid, (si, ni), per_plan=per_plan)  # (R, B, d)
            if residual:
                yield (lo, lo + len(si), *self.heads(nodes[si, ni][:, None], z))
                continue
            prior = self.anchors(enc.cur_xy[si, ni][None], enc.cur_vel[si, ni][None])[0][:, None]
            traj, logits = self._decode(nodes[si, ni][:, None], z, prior)
            yield lo, lo + len(si), traj, logits

    def _decode(self, nodes, z, prior):
        """Heads plus priors, and the central mode: (..., B, M, T_p, 2) paths and (..., B, M) logits."""
        residual, logits = self.heads(nodes, z)
        grad = torch.is_grad_enabled()
        traj = prior + residual if grad else residual.add_(prior)
        if self.cfg.central_mode and self.cfg.n_modes > 1:
            w = torch.softmax(logits[..., 1:], dim=-1)[..., None, None]  # (..., M-1, 1, 1)
            centre = (w * traj[..., 1:, :, :]).sum(-3, keepdim=True)
            if grad:
                traj = torch.cat([centre, traj[..., 1:, :, :]], dim=-3)
            else:  # in place: mode 0 is not read by the centre
                traj[..., :1, :, :] = centre
        return traj, logits

    def forward(self, hist_xy, hist_valid, agent_mask, cur_vel, plan_xy, plan_valid, lead=None, heading=None,
                agent_key=None):
        enc = self.encode(hist_xy, hist_valid, agent_mask, cur_vel, lead, heading, agent_key)
        traj, logits = self.decode(enc, plan_xy, plan_valid)
        return traj, logits, enc.incidence
