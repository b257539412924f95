"""Training loop: scenes from a trajectory table, Adam on :func:`hgt_loss`, best epoch kept by validation.

Reads top to bottom: load data -> build scenes (train and validation time slices) -> model and optimiser
(resumed from ``out_dir/last.pt`` when it exists and matches) -> epochs of shuffled mini-batches with
neighbour and host dropout and a cosine-decayed learning rate -> validation (most-probable-mode RMSE at the
last frame, host plan from the evaluation-time behaviour) -> ``last.pt`` every epoch, ``best.pt`` when
validation improves (``select = "best"``) or every epoch (``select = "last"``). A training scene is
conditioned on the true host future with probability ``true_plan_fraction`` and otherwise on the plan it will
see in evaluation; the scenes of a counterfactual-branch table (``branches_path``) join every epoch and always
get the true host future (the host's action is what tells their two arms apart).
"""

from __future__ import annotations

import dataclasses
import json
import math
import sys
from pathlib import Path

import numpy as np
import torch
from tqdm import tqdm

from sumo_ai2.errors import UserError
from sumo_ai2.predict import checkpoint
from sumo_ai2.predict.checkpoint import HostPlan
from sumo_ai2.predict.dataset import SceneSet, frame_slice, load_scenes, load_table, scene_set
from sumo_ai2.predict.features import host_plans
from sumo_ai2.predict.loss import hgt_loss
from sumo_ai2.predict.model import HGT
from sumo_ai2.predict.train_config import Select, TrainConfig


def eval_plans(cfg: TrainConfig, sset: SceneSet) -> torch.Tensor:
    """The RK4 host plans (S, T_p, 2) of the behaviour the checkpoint is validated and evaluated with."""
    rk4 = host_plans(sset.batch, [cfg.host_plan.behaviour], cfg.model.fut_steps)[:, 0]
    return torch.as_tensor(rk4, dtype=torch.float32)


def training_plans(cfg: TrainConfig, sset: SceneSet) -> tuple[torch.Tensor, torch.Tensor]:
    """Host plans the model may be conditioned on in training: (true future, evaluation-time plan), each
    (S, T_p, 2); a KINEMATIC_ONLY model gets its constant-velocity plan in both places."""
    rk4 = eval_plans(cfg, sset)
    if cfg.host_plan is HostPlan.KINEMATIC_ONLY:
        return rk4, rk4
    return sset.host_fut_xy, rk4


def validate(model: HGT, sset: SceneSet, plans: torch.Tensor, chunk: int = 256) -> dict:
    """Pooled RMSE at the last frame of the most probable and of the best-of-M mode on scored agents."""
    model.eval()
    sq_top = sq_best = 0.0
    count = 0
    with torch.inference_mode():
        for lo in range(0, len(sset), chunk):
            sl = slice(lo, lo + chunk)
            x = sset.x.take(sl)
            traj, logits, _ = model(x.hist_xy, x.hist_valid, x.agent_mask, x.cur_vel, plans[sl][:, None],
                                    torch.ones(x.hist_xy.shape[0], dtype=torch.bool), **x.model_inputs())
            sel = sset.scored[sl]
            end = traj[:, 0, :, :, -1][sel]  # (K, M, 2)
            truth = sset.fut_xy[sl][:, :, -1][sel]  # (K, 2)
            err = ((end - truth[:, None]) ** 2).sum(-1)  # (K, M)
            top = logits[:, 0][sel].argmax(-1)
            sq_top += float(err[torch.arange(len(top)), top].sum())
            sq_best += float(err.min(-1).values.sum())
            count += int(sel.sum())
    return {"rmse_last_most_probable_m": (sq_top / count) ** 0.5, "rmse_last_best_of_m_m": (sq_best / count) ** 0.5}


def _dropout(x, rng: torch.Generator, p_agent: float, p_host: float):
    """Random agent mask (S, N) and plan validity (S,) for one mini-batch."""
    s, n = x.agent_mask.shape
    keep = torch.rand(s, n, generator=rng) >= p_agent
    host = torch.rand(s, generator=rng) >= p_host
    keep[:, 0] = host
    return x.agent_mask & keep, host


def _mirror(x, plans, fut_xy):
    """Mirror scenes across the host's heading: y -> -y in positions, velocities, plans and futures, headings
    negated (the leader-chain features hold no signed lateral quantity and stay)."""
    flip = torch.tensor([1.0, -1.0])
    heading = None if x.heading is None else -x.heading
    return (dataclasses.replace(x, hist_xy=x.hist_xy * flip, cur_vel=x.cur_vel * flip, heading=heading),
            plans * flip, fut_xy * flip)


def _resume(path: Path, cfg: TrainConfig, model: HGT, opt) -> tuple[int, list, float]:
    """Load ``last.pt`` into model and optimiser -> (next epoch, history, best validation)."""
    _m, config, blob = checkpoint.load(path)
    if config["model"] != cfg.to_dict()["model"] or config.get("host_plan") != cfg.host_plan.value:
        raise UserError(f"{path}: trained with a different model configuration; use another out_dir "
                        "or --no-resume")
    model.load_state_dict(blob["model"])
    if "optimizer" in blob:
        opt.load_state_dict(blob["optimizer"])
    history = config.get("history", [])
    best = min((h["val"]["rmse_last_most_probable_m"] for h in history), default=float("inf"))
    return int(blob["epoch"]), history, best


def _add_branches(cfg: TrainConfig, train_set: SceneSet, true_plans, rk4_plans):
    """The training scenes and plans followed by the branch scenes whose t0 lies in the training frames."""
    branch_set = load_scenes("sumo", cfg.branches_path, cfg.train_frames, cfg.scenes, cfg.branches_path)
    b_true, b_rk4 = training_plans(cfg, branch_set)
    return train_set.concat(branch_set), torch.cat([true_plans, b_true]), torch.cat([rk4_plans, b_rk4])


def _epoch_order(cfg: TrainConfig, n_main: int, n_total: int, rng: torch.Generator) -> torch.Tensor:
    """The scene order of one epoch: the main scenes shuffled (at most ``max_train_scenes``), then every branch
    scene (rows ``n_main`` on) ``branches_repeat`` times, all shuffled together."""
    order = torch.randperm(n_main, generator=rng)
    if cfg.max_train_scenes:
        order = order[: cfg.max_train_scenes]
    if n_total > n_main:  # every branch scene in every epoch
        order = torch.cat([order, torch.arange(n_main, n_total).repeat(cfg.branches_repeat)])
        order = order[torch.randperm(len(order), generator=rng)]
    return order


def _step(cfg: TrainConfig, model: HGT, opt, train_set: SceneSet, idx: torch.Tensor, plans, rng) -> list[float]:
    """One optimiser step on the scenes ``idx``; ``plans``: (true plans, evaluation-time plans, scenes that
    always take the true plan); returns [loss, best-mode MSE, average MSE, cross-entropy]."""
    true_plans, rk4_plans, always_true = plans
    x = train_set.x.take(idx)
    mask, plan_valid = _dropout(x, rng, cfg.neighbour_dropout, cfg.host_dropout)
    use_true = (torch.rand(len(idx), generator=rng) < cfg.true_plan_fraction) | always_true[idx]
    plan = torch.where(use_true[:, None, None], true_plans[idx], rk4_plans[idx])
    fut_xy = train_set.fut_xy[idx]
    if cfg.flip_lateral and float(torch.rand((), generator=rng)) < cfg.flip_lateral:
        x, plan, fut_xy = _mirror(x, plan, fut_xy)
    traj, logits, _ = model(x.hist_xy, x.hist_valid, mask, x.cur_vel, plan[:, None], plan_valid, **x.model_inputs())
    loss, parts = hgt_loss(traj[:, 0], logits[:, 0], fut_xy, train_set.fut_valid[idx], train_set.scored[idx] & mask,
                           lam=cfg.lam, beta=cfg.beta, average=cfg.average, centre_margin=cfg.centre_margin)
    opt.zero_grad(set_to_none=True)
    loss.backward()
    torch.nn.utils.clip_grad_norm_(model.parameters(), 5.0)
    opt.step()
    return [float(loss.detach()), parts["best"], parts["average"], parts["ce"]]


def train(cfg: TrainConfig, resume: bool = True, progress: bool = True) -> Path:
    """Train per ``cfg``; returns the path of the best checkpoint (``out_dir/best.pt``)."""
    torch.set_num_threads(cfg.num_threads)
    torch.manual_seed(cfg.seed)
    rng = torch.Generator().manual_seed(cfg.seed)
    base = None
    if cfg.init_from:  # fine-tuning: the checkpoint's architecture and weights, its scenes under the user's keys
        base, base_cfg, _ = checkpoint.load(cfg.init_from)
        cfg = dataclasses.replace(cfg, model=checkpoint.model_config_from_dict(base_cfg["model"], f"checkpoint {cfg.init_from}"),
                                  scenes={**base_cfg.get("scenes", {}), **cfg.scenes})
        print(f"fine-tuning from {cfg.init_from}", file=sys.stderr)
    table = load_table(cfg.data_kind, cfg.data_path)
    train_set = scene_set(frame_slice(table, cfg.train_frames), cfg.scenes, "training slice")
    val_set = scene_set(frame_slice(table, cfg.val_frames), cfg.scenes, "validation slice")
    true_plans, rk4_plans = training_plans(cfg, train_set)
    n_main = len(train_set)
    if cfg.branches_path:
        train_set, true_plans, rk4_plans = _add_branches(cfg, train_set, true_plans, rk4_plans)
    always_true = torch.arange(len(train_set)) >= n_main  # branch scenes: the plan is the host's action
    val_plans = eval_plans(cfg, val_set)
    print(f"train: {len(train_set)} scenes ({int(train_set.scored.sum())} scored agents; "
          f"{len(train_set) - n_main} branch scenes), validation: {len(val_set)} scenes", file=sys.stderr)

    model = HGT(cfg.model)
    if base is not None:
        model.load_state_dict(base.state_dict())
    opt = torch.optim.Adam(model.parameters(), lr=cfg.lr, weight_decay=cfg.weight_decay)
    out = Path(cfg.out_dir)
    last, best_path = out / "last.pt", out / "best.pt"
    start, history, best_val = 0, [], float("inf")
    if resume and last.exists():
        start, history, best_val = _resume(last, cfg, model, opt)
        print(f"resuming from {last} at epoch {start}", file=sys.stderr)

    for epoch in range(start, cfg.epochs):
        model.train()
        batches = _epoch_order(cfg, n_main, len(train_set), rng).split(cfg.batch_size)
        sums = np.zeros(4)
        bar = tqdm(batches, desc=f"epoch {epoch + 1}/{cfg.epochs}", disable=not progress, file=sys.stderr)
        for step, idx in enumerate(bar):
            frac = (epoch + step / len(batches)) / cfg.epochs
            for group in opt.param_groups:  # cosine decay of the learning rate over all epochs
                group["lr"] = cfg.lr * 0.5 * (1.0 + math.cos(math.pi * frac))
            plans = (true_plans, rk4_plans, always_true)
            sums += _step(cfg, model, opt, train_set, idx, plans, rng)
            bar.set_postfix(loss=f"{sums[0] / (bar.n + 1):.3f}")
        val = validate(model, val_set, val_plans)
        mean = sums / max(len(batches), 1)
        history.append({"epoch": epoch + 1, "loss": mean[0], "best_mse": mean[1], "avg_mse": mean[2],
                        "ce": mean[3], "val": val})
        print(json.dumps(history[-1]), file=sys.stderr)
        config = {**cfg.to_dict(), "history": history}
        if val["rmse_last_most_probable_m"] < best_val or cfg.select is Select.LAST:
            best_val = min(best_val, val["rmse_last_most_probable_m"])
            checkpoint.save(best_path, model, config, epoch=epoch + 1)
        checkpoint.save(last, model, config, optimizer=opt, epoch=epoch + 1)
    return best_path
