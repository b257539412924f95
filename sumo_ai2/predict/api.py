"""Inference API used by the analyzer and by ``sumo-ai2 evaluate``.

>>> p = Predictor.load("ngsim")                               # or a checkpoint file
>>> res = p.predict(batch, host_plans_xy)                     # batch: SceneBatch, plans (S, B, 50, 2)
>>> res.traj_xy.shape, res.prob.shape, res.incidence.shape    # (S, B, N, M, 50, 2), (S, B, N, M), (S, N, E)

The encoder and the topology run once per scene; only the decoder runs once per behaviour hypothesis. With an
agent-frame checkpoint (``HGTConfig.agent_frame``) the history encoder runs once per vehicle over the whole
batch, and ``rows`` lets the caller decode only the agents it needs (the analysis: ambient slots).
"""

from __future__ import annotations

import os
from dataclasses import dataclass

import numpy as np
import torch

from sumo_ai2.errors import UserError
from sumo_ai2.predict import checkpoint
from sumo_ai2.predict.checkpoint import HostPlan
from sumo_ai2.predict.features import SceneTensors, scene_tensors
from sumo_ai2.predict.finish import finish_rows
from sumo_ai2.threads import resolve_threads


@dataclass(frozen=True)
class PredictionResult:
    """Predictions for S scenes, B host plans, N agents, M modes, in the scene frame.

    Attributes:
        traj_xy: (S, B, N, M, T_p, 2) predicted centre positions [m] at t0 + 0.1 s .. t0 + T_p * 0.1 s (float32
            from a checkpoint); the host row (index 0), padded rows and rows not asked for carry no meaning.
        prob: (S, B, N, M) mode probabilities (sum to 1 over M; uniform on rows not asked for).
        incidence: (S, N, E) bool, agent v belongs to hyperedge e (E = N; hyperedge e is agent e's group).
    """

    traj_xy: np.ndarray
    prob: np.ndarray
    incidence: np.ndarray


DEVICES = ("auto", "cpu", "cuda")


def resolve_device(device: str = "auto") -> torch.device:
    """``auto``: CUDA when torch sees a GPU, else the CPU; ``cpu`` / ``cuda`` as asked (``cuda`` without a GPU is
    a one-line error)."""
    if device not in DEVICES:
        raise UserError(f"device {device!r}: expected one of {', '.join(DEVICES)}")
    if device == "auto":
        device = "cuda" if torch.cuda.is_available() else "cpu"
    if device == "cuda" and not torch.cuda.is_available():
        raise UserError("device 'cuda': torch sees no CUDA GPU here (use 'auto' or 'cpu')")
    return torch.device(device)


class Predictor:
    """A loaded HGT checkpoint ready for batched inference, on the CPU or a CUDA GPU (``device``, default
    ``auto``: the GPU when there is one), with ``num_threads`` torch threads (0: :func:`resolve_threads`).
    Inputs and outputs are numpy on the host either way."""

    def __init__(self, model, config: dict, num_threads: int = 1, device: str = "auto"):
        self.device = resolve_device(device)
        self.model = model.eval().to(self.device)
        self.config = config
        self.host_plan = HostPlan(config.get("host_plan", HostPlan.BICYCLE.value))
        self.num_threads = resolve_threads(num_threads)
        self.recalibration = None  # set by load: the checkpoint card's map of P(conflict) (predict/recalibration.py)

    @classmethod
    def load(cls, name_or_path: str | os.PathLike, num_threads: int = 1, device: str = "auto") -> "Predictor":
        """A shipped name (``highway``, ``ngsim``) or a checkpoint file; UserError if missing or corrupt."""
        from sumo_ai2.predict.recalibration import for_checkpoint

        model, config, _blob = checkpoint.load(name_or_path)
        out = cls(model, config, num_threads, device)
        out.recalibration = for_checkpoint(checkpoint.resolve(name_or_path))  # the card's map of P(conflict)
        return out

    @property
    def n_modes(self) -> int:
        return self.model.cfg.n_modes

    def embed_histories(self, x: SceneTensors):
        """The history encoder's output (S, N, d) of every slot of ``x``, each vehicle encoded once (an
        agent-frame checkpoint and vehicle keys), or None (then each call encodes its own)."""
        if not (self.model.cfg.agent_frame and x.key is not None):
            return None
        torch.set_num_threads(self.num_threads)
        with torch.inference_mode():
            full = x.to(self.device)
            return self.model.embed_history(full.hist_xy, full.hist_valid & full.agent_mask[..., None],
                                            full.agent_mask, full.cur_vel, full.heading, full.key)

    def prepare(self, batch) -> tuple[SceneTensors, object]:
        """A step's tensors and history embeddings (:meth:`embed_histories`), shared by the self-prediction
        of the hosts (:meth:`self_predictor`) and the prediction of their scenes (:meth:`predict`)."""
        x = scene_tensors(batch)
        return x, self.embed_histories(x)

    def predict_tensors(self, x: SceneTensors, host_plans_xy, plan_valid=None, chunk: int = 512, rows=None,
                        out=None, n_hist=None):
        """Like :meth:`predict` on prepared tensors; returns numpy (traj, prob, incidence).

        ``rows`` (S, N) bool: decode only those agents (default: every slot); the others' paths are 0 and
        their modes equally likely. ``out`` (S, B, N, M, T_p, 2), any float dtype, receives the paths (and is
        returned as traj); default a new float32 array. ``n_hist`` (S, N, d): the history embeddings computed
        before (:meth:`embed_histories`; default: computed here)."""
        torch.set_num_threads(self.num_threads)
        model, dev = self.model, self.device
        plans = torch.as_tensor(np.asarray(host_plans_xy), dtype=torch.float32)
        s, n = x.agent_mask.shape
        b, m, t = plans.shape[1], model.cfg.n_modes, model.cfg.fut_steps
        valid = torch.ones(s, dtype=torch.bool) if plan_valid is None else torch.as_tensor(plan_valid)
        traj = np.zeros((s, b, n, m, t, 2), np.float32) if out is None else out
        if out is not None and rows is not None:
            si, ni = np.nonzero(~np.asarray(rows, bool))
            traj[si, :, ni] = 0.0
        prob = np.full((s, b, n, m), 1.0 / m, np.float32)
        inc = np.zeros((s, n, n), bool)
        accel, t_s = model.accel_mps2.cpu().numpy(), model.t_s.cpu().numpy()
        central = model.cfg.central_mode and m > 1
        with torch.inference_mode():
            if n_hist is None:  # each vehicle's history once over all chunks (with vehicle keys)
                n_hist = self.embed_histories(x)
            for lo in range(0, s, chunk):
                sl = slice(lo, min(s, lo + chunk))
                part = x.take(sl).to(dev)
                enc = model.encode(part.hist_xy, part.hist_valid, part.agent_mask, part.cur_vel,
                                   n_hist=None if n_hist is None else n_hist[sl], **part.model_inputs())
                if rows is None:
                    tr, logits = model.decode(enc, plans[sl].to(dev), valid[sl].to(dev))
                    traj[sl], prob[sl] = tr.cpu().numpy(), torch.softmax(logits, dim=-1).cpu().numpy()
                else:  # block by block straight into the output (model.decode_rows, predict/finish.py)
                    want = np.asarray(rows[sl], bool)
                    si, ni = np.nonzero(want)
                    xy, vel = enc.cur_xy.cpu().numpy()[si, ni], enc.cur_vel.cpu().numpy()[si, ni]
                    si += lo
                    for a, b_, res, logits in model.decode_rows(enc, plans[sl].to(dev), valid[sl].to(dev),
                                                                torch.as_tensor(want, device=dev), residual=True):
                        finish_rows(res.cpu().numpy(), logits.cpu().numpy(), xy[a:b_], vel[a:b_], accel, t_s,
                                    central, si[a:b_], ni[a:b_], traj, prob)
                inc[sl] = enc.incidence.cpu().numpy()
        return traj, prob, inc

    def predict(self, batch, host_plans_xy, rows=None, out=None, prepared=None) -> PredictionResult:
        """batch: SceneBatch (S scenes); host_plans_xy (S, B, 50, 2) [m]; rows (S, N) bool, the agents to
        decode (default all); out: an array for the paths (:meth:`predict_tensors`); prepared: :meth:`prepare`
        of ``batch`` (default: prepared here) -> :class:`PredictionResult`."""
        x, n_hist = self.prepare(batch) if prepared is None else prepared
        traj, prob, inc = self.predict_tensors(x, host_plans_xy, rows=rows, out=out, n_hist=n_hist)
        return PredictionResult(traj, prob.astype(np.float64), inc)

    def self_predictor(self, host_lead=None, host_valid=None, prepared=None):
        """A ``plan_host`` self-predictor: host history (..., T_h, 4) -> positions (..., T_p, 2).

        The host is put alone in a scene as an ordinary agent with no host plan (the "no host" embedding the
        model learns through host dropout) and its most probable mode is returned. ``host_lead``
        (..., LEAD_WIDTH), the hosts' leader-chain features in the order of the histories (e.g.
        ``batch.host_lead_feat``), lets a model trained with leader features see the host's leaders; without
        it the host has none. ``host_valid`` (..., T_h) marks the observed history samples in the same order
        (False for the zero padding of a young host); without it every sample counts as observed.
        ``prepared``: :meth:`prepare` of the scenes whose hosts (slot 0) these histories are, in that order:
        their history embeddings are reused (the host alone in its scene frame is encoded as in its scene, up
        to float32 rounding) instead of encoding the histories again.
        """
        host_hist = None if prepared is None or prepared[1] is None else prepared[1][:, :1]

        def predict(history: np.ndarray) -> np.ndarray:
            hist = np.asarray(history, dtype=float)
            lead = hist.shape[:-2]
            flat = hist.reshape(-1, *hist.shape[-2:])  # (K, T_h, 4)
            k = flat.shape[0]
            vel = np.stack([flat[:, -1, 3] * np.cos(flat[:, -1, 2]), flat[:, -1, 3] * np.sin(flat[:, -1, 2])], -1)
            leaders = None if host_lead is None else torch.as_tensor(
                np.asarray(host_lead, dtype=np.float32).reshape(k, 1, -1))
            valid = torch.ones(k, 1, flat.shape[1], dtype=torch.bool) if host_valid is None else torch.as_tensor(
                np.asarray(host_valid, dtype=bool).reshape(k, 1, flat.shape[1]))
            xy = np.where(valid.numpy()[:, 0, :, None], flat[:, :, :2], 0.0)
            x = SceneTensors(torch.as_tensor(xy[:, None], dtype=torch.float32), valid,
                             torch.ones(k, 1, dtype=torch.bool), torch.as_tensor(vel[:, None], dtype=torch.float32),
                             leaders, heading=torch.as_tensor(flat[:, -1:, 2], dtype=torch.float32))
            plans = np.zeros((k, 1, self.model.cfg.fut_steps, 2))
            reuse = host_hist is not None and host_hist.shape[0] == k
            traj, prob, _ = self.predict_tensors(x, plans, plan_valid=np.zeros(k, dtype=bool),
                                                 n_hist=host_hist if reuse else None)
            best = prob[:, 0, 0].argmax(-1)
            out = traj[np.arange(k), 0, 0, best]  # (K, T_p, 2)
            return out.reshape(*lead, *out.shape[-2:]).astype(np.float64)

        return predict
