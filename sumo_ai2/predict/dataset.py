"""Trajectory table -> scene tensors for training and evaluation (one place that calls the data layer)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd
import torch

from sumo_ai2.data.branches import branch_host_ids, read_branch_hosts
from sumo_ai2.data.resources import SHIPPED_NGSIM, ngsim_dev_path
from sumo_ai2.data.scenes import SceneConfig, build_scenes, scored_mask
from sumo_ai2.data.trajectories import load_trajectories
from sumo_ai2.errors import UserError
from sumo_ai2.predict.features import SceneTensors, scene_tensors



@dataclass
class SceneSet:
    """Scenes as tensors plus the targets (S scenes, N agents, T_p future frames)."""

    x: SceneTensors
    fut_xy: torch.Tensor  # (S, N, T_p, 2) [m]
    fut_valid: torch.Tensor  # (S, N, T_p) bool
    scored: torch.Tensor  # (S, N) bool: agents whose predictions are scored (full future, not the host)
    host_fut_xy: torch.Tensor  # (S, T_p, 2) [m] true host future
    batch: object  # the SceneBatch (numpy), for host plans and baselines

    def __len__(self) -> int:
        return self.fut_xy.shape[0]

    def true_host_plans(self, n_steps: int) -> np.ndarray:
        """(S, 1, n_steps, 2) the host's true future as a one-behaviour plan (the plan an ego vehicle knows)."""
        return self.host_fut_xy.numpy()[:, None, :n_steps]

    def concat(self, other: "SceneSet") -> "SceneSet":
        """Both sets' scenes (same N, T_h, T_p); the numpy ``batch`` is dropped (None)."""
        return SceneSet(self.x.cat(other.x), *(torch.cat([getattr(self, k), getattr(other, k)])
                             for k in ("fut_xy", "fut_valid", "scored", "host_fut_xy")), None)


def load_table(kind: str, path: str) -> pd.DataFrame:
    """``kind``/``path`` as in the CLI; ``shipped:ngsim-dev`` names the packaged NGSIM dev data."""
    if path == SHIPPED_NGSIM:
        return load_trajectories("ngsim", ngsim_dev_path())
    return load_trajectories(kind, path)


def frame_slice(table: pd.DataFrame, frames: tuple[int, int] | None) -> pd.DataFrame:
    """Rows with first <= frame < end (whole windows then fall inside the slice)."""
    if frames is None:
        return table
    lo, hi = frames
    return table[(table["frame"] >= lo) & (table["frame"] < hi)].reset_index(drop=True)


def load_scenes(kind: str, path: str, frames: tuple[int, int] | None, scene_overrides: dict | None = None,
                where: str = "data") -> SceneSet:
    """Scenes of the frames [first, end) of a data set. A counterfactual-branch table
    (:mod:`sumo_ai2.data.branches`) gives the scenes of its branch hosts whose t0 lies in the range, both arms."""
    table = load_table(kind, path)
    hosts = read_branch_hosts(path) if kind == "sumo" else None
    if hosts is None:
        return scene_set(frame_slice(table, frames), scene_overrides, where)
    overrides = {**(scene_overrides or {}), "stride_frames": 1}
    return scene_set(table, overrides, where, host_ids=branch_host_ids(hosts, frames))


def scene_set(table: pd.DataFrame, scene_overrides: dict | None = None, where: str = "data",
              host_ids=None) -> SceneSet:
    """Build scenes from a trajectory table (hosts: ``host_ids``, default every track); scored =
    ``scored_mask`` and a complete future."""
    try:
        config = SceneConfig(**(scene_overrides or {}))
    except (TypeError, ValueError) as exc:
        raise UserError(f"{where} [scenes]: {exc}") from None
    batch = build_scenes(table, config, host_ids=host_ids)
    fut_valid = np.asarray(batch.fut_valid, dtype=bool)
    scored = np.asarray(scored_mask(batch), dtype=bool) & fut_valid.all(-1)  # ambient slots only
    if not scored.any():
        raise UserError(f"{where}: no scene with a scored agent (need 3 s of history and 5 s of future)")
    fut_xy = np.where(fut_valid[..., None], np.asarray(batch.fut_xy, dtype=float), 0.0)
    host = np.nan_to_num(np.asarray(batch.host_fut_xy, dtype=float))
    return SceneSet(scene_tensors(batch), torch.as_tensor(fut_xy, dtype=torch.float32), torch.as_tensor(fut_valid),
                    torch.as_tensor(scored), torch.as_tensor(host, dtype=torch.float32), batch)
