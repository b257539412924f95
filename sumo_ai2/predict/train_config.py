"""Training configuration: a TOML file with ``[data]``, ``[scenes]``, ``[model]`` and ``[train]`` tables,
plus ``--set section.key=value`` overrides (values parsed as TOML, bare words as strings).
"""

from __future__ import annotations

import dataclasses
import enum
import os
from functools import partial
from dataclasses import dataclass, field

from sumo_ai2.errors import UserError
from sumo_ai2.tomlio import load_toml, parse_value
from sumo_ai2.predict.dataset import SHIPPED_NGSIM
from sumo_ai2.predict.checkpoint import HostPlan, model_config_from_dict, model_config_to_dict
from sumo_ai2.predict.loss import Average
from sumo_ai2.predict.model import HGTConfig


class Select(str, enum.Enum):
    """Which epoch ``best.pt`` holds (see :attr:`TrainConfig.select`)."""

    BEST = "best"
    LAST = "last"


@dataclass(frozen=True)
class TrainConfig:
    """How to train one checkpoint.

    Attributes:
        data_kind: trajectory loader (ngsim, highd, sumo).
        data_path: file or folder of trajectories; ``shipped:ngsim-dev`` for the packaged NGSIM dev data.
            A relative path is taken relative to the TOML file's folder.
        record_sumocfg: with ``data_kind = "sumo"``, a SUMO scenario to record ``data_path`` from when that
            file is missing (``[data] record_sumocfg``; relative to the TOML file's folder), so one
            ``sumo-ai2 train`` command records and trains; empty: never record.
        record_duration_s: simulated seconds to record.
        record_seed: SUMO random seed of the recording.
        branches_path: a counterfactual-branch table (``sumo_ai2.sim.branches``) whose hosts with t0 in
            ``train_frames`` are added to every training epoch (both arms, always conditioned on the true host
            future: a branch host's plan is its action); recorded from ``record_sumocfg`` with
            ``branches_seed`` when missing; empty: none.
        branches_seed: SUMO random seed of the branch recording.
        train_frames: [first, end) frame range used for training (10 Hz frames).
        val_frames: [first, end) frame range validated every epoch (held out from training; picks the best
            epoch with ``select = "best"``).
        scenes: keyword overrides of ``sumo_ai2.data.scenes.SceneConfig``.
        model: the :class:`HGTConfig`.
        host_plan: bicycle (true future / RK4 plan in training, RK4 plan in evaluation), kinematic (the
            HGT-Kinematic ablation: true future / constant-velocity-and-heading plan in training, that plan in
            evaluation) or kinematic_only (the constant-velocity plan everywhere, never the true future); see
            :class:`sumo_ai2.predict.checkpoint.HostPlan`.
        true_plan_fraction: the probability that a training scene is conditioned on the true host future rather
            than on the plan the model sees in evaluation (the RK4 ``average``-behaviour plan, or constant
            velocity for kinematic; ignored by kinematic_only).
        epochs: passes over the training scenes.
        batch_size: scenes per optimiser step.
        lr: Adam learning rate.
        weight_decay: Adam weight decay.
        lam: weight of the average-MSE term.
        average: how that term weighs the modes (uniform, probability or mixture, see
            ``sumo_ai2.predict.loss``).
        beta: weight of the mode-probability cross-entropy term.
        centre_margin: a spread mode is the cross-entropy target only when its error is below that of the
            central mode 0 divided by 1 + centre_margin (see ``sumo_ai2.predict.loss``; 0 = plain best mode).
        neighbour_dropout: probability of removing each non-host agent from a training scene.
        host_dropout: probability of removing the host (and its plan) from a training scene.
        flip_lateral: probability of mirroring a training mini-batch across the host's heading (y -> -y for
            every position, velocity and plan), a left/right symmetry augmentation.
        select: which epoch ``best.pt`` holds: "best" (the lowest validation most-probable RMSE at the last
            frame) or "last" (the final epoch; with the cosine-decayed learning rate the weights settle there,
            and a small validation slice makes "best" a noisy pick; validation is still computed and logged).
        max_train_scenes: random subset of training scenes per epoch (0 = all; branch scenes not counted).
        branches_repeat: how many times each branch scene appears per epoch.
        seed: random seed.
        num_threads: torch CPU threads.
        out_dir: folder for ``last.pt`` (resumable) and ``best.pt``; a relative path is taken relative to the
            TOML file's folder.
        init_from: fine-tuning: a checkpoint (a shipped name such as ``highway``, or a file; relative to the
            TOML file's folder) whose weights start the training; its model settings replace the ``[model]``
            table (the architecture must be the checkpoint's) and its scene settings are the defaults of the
            ``[scenes]`` table. Empty: random initial weights.
    """

    data_kind: str = "ngsim"
    data_path: str = SHIPPED_NGSIM
    record_sumocfg: str = ""
    record_duration_s: float = 600.0
    record_seed: int = 7
    branches_path: str = ""
    branches_seed: int = 8
    train_frames: tuple[int, int] = (0, 3000)
    val_frames: tuple[int, int] = (3000, 3300)
    scenes: dict = field(default_factory=dict)
    model: HGTConfig = HGTConfig()
    host_plan: HostPlan = HostPlan.BICYCLE
    true_plan_fraction: float = 0.5
    epochs: int = 8
    batch_size: int = 64
    lr: float = 1e-3
    weight_decay: float = 0.0
    lam: float = 1.0
    average: Average = Average.MIXTURE
    beta: float = 1.0
    centre_margin: float = 0.0
    neighbour_dropout: float = 0.3
    host_dropout: float = 0.1
    flip_lateral: float = 0.5
    select: Select = Select.BEST
    max_train_scenes: int = 0
    branches_repeat: int = 1
    seed: int = 0
    num_threads: int = 1
    out_dir: str = "runs/hgt"
    init_from: str = ""

    def __post_init__(self):
        for name in ("true_plan_fraction", "neighbour_dropout", "host_dropout", "flip_lateral"):
            if not 0.0 <= getattr(self, name) <= 1.0:
                raise ValueError(f"{name} must be in [0, 1], got {getattr(self, name)}")
        for name in ("epochs", "batch_size", "num_threads", "branches_repeat"):
            if getattr(self, name) < 1:
                raise ValueError(f"{name} must be >= 1, got {getattr(self, name)}")
        if self.record_sumocfg and not self.record_duration_s > 0:
            raise ValueError(f"record_duration_s must be > 0, got {self.record_duration_s}")
        if not self.lr > 0:
            raise ValueError(f"lr must be > 0, got {self.lr}")
        if not self.centre_margin >= 0:
            raise ValueError(f"centre_margin must be >= 0, got {self.centre_margin}")

    def to_dict(self) -> dict:
        d = {f.name: getattr(self, f.name) for f in dataclasses.fields(self)}
        d["model"] = model_config_to_dict(self.model)
        d["host_plan"] = self.host_plan.value
        d["average"] = self.average.value
        d["select"] = self.select.value
        d["train_frames"], d["val_frames"] = list(self.train_frames), list(self.val_frames)
        return d


_TRAIN_KEYS = {f.name for f in dataclasses.fields(TrainConfig)} - {"model", "scenes"}
_DATA_KEYS = {"kind": "data_kind", "path": "data_path", "train_frames": "train_frames", "val_frames": "val_frames",
              "record_sumocfg": "record_sumocfg", "record_duration_s": "record_duration_s",
              "record_seed": "record_seed", "branches_path": "branches_path", "branches_seed": "branches_seed"}


def apply_overrides(doc: dict, overrides: list[str]) -> dict:
    """Set ``section.key=value`` entries in a nested TOML dict (a new dict)."""
    doc = {k: dict(v) if isinstance(v, dict) else v for k, v in doc.items()}
    for item in overrides:
        key, sep, value = item.partition("=")
        section, dot, name = key.strip().partition(".")
        if not sep or not dot or not name:
            raise UserError(f"--set {item!r}: expected section.key=value (e.g. train.epochs=3)")
        doc.setdefault(section, {})[name] = parse_value(value.strip())
    return doc


def _beside(base_dir: str, value: str) -> str:
    """A path from the TOML file: absolute as given, relative to the file's folder otherwise."""
    return value if os.path.isabs(value) else os.path.normpath(os.path.join(base_dir, value))


def config_from_dict(doc: dict, base_dir: str = ".", where: str = "config") -> TrainConfig:
    """A parsed TOML document -> :class:`TrainConfig`; unknown sections or keys raise UserError."""
    unknown = set(doc) - {"data", "scenes", "model", "train"}
    if unknown:
        raise UserError(f"{where}: unknown section [{sorted(unknown)[0]}]")
    kw: dict = {}
    for key, value in doc.get("data", {}).items():
        if key not in _DATA_KEYS:
            raise UserError(f"{where}: unknown key data.{key}")
        kw[_DATA_KEYS[key]] = value
    for key, value in doc.get("train", {}).items():
        if key not in _TRAIN_KEYS or key in _DATA_KEYS.values():
            raise UserError(f"{where}: unknown key train.{key}")
        kw[key] = value
    try:
        for key, kind in (("host_plan", HostPlan), ("average", Average), ("select", Select)):
            if key in kw:
                if kw[key] not in [k.value for k in kind]:
                    raise ValueError(f"train.{key} = {kw[key]!r}: one of {', '.join(k.value for k in kind)}")
                kw[key] = kind(kw[key])
        for key in ("train_frames", "val_frames"):
            if key in kw:
                lo, hi = (int(v) for v in kw[key])
                kw[key] = (lo, hi)
        defaults = TrainConfig()
        for key, value in kw.items():
            want = type(getattr(defaults, key))
            if want is bool and not isinstance(value, bool):
                raise ValueError(f"{key} = {value!r} is not true/false")
            if want in (int, float) and (isinstance(value, bool) or not isinstance(value, (int, float))):
                raise ValueError(f"{key} = {value!r} is not a number")
            if want in (int, float):
                kw[key] = want(value)
    except (ValueError, TypeError) as exc:
        raise UserError(f"{where}: bad value ({exc})") from None
    beside_toml = partial(_beside, base_dir)
    path = str(kw.get("data_path", SHIPPED_NGSIM))
    if path != SHIPPED_NGSIM:
        kw["data_path"] = beside_toml(path)
    if kw.get("branches_path"):
        kw["branches_path"] = beside_toml(str(kw["branches_path"]))
    if kw.get("record_sumocfg"):
        kw["record_sumocfg"] = beside_toml(str(kw["record_sumocfg"]))
    kw["out_dir"] = beside_toml(str(kw.get("out_dir", TrainConfig.out_dir)))
    init = str(kw.get("init_from", ""))
    if init and ("/" in init or os.sep in init or init.endswith(".pt")):  # a file, not a shipped name
        kw["init_from"] = beside_toml(init)
    try:
        model = model_config_from_dict(doc.get("model", {}), f"{where} [model]")
    except TypeError as exc:
        raise UserError(f"{where} [model]: {exc}") from None
    try:
        return TrainConfig(model=model, scenes=dict(doc.get("scenes", {})), **kw)
    except ValueError as exc:
        raise UserError(f"{where}: {exc}") from None


def load_config(path: str | os.PathLike, overrides: list[str] = ()) -> TrainConfig:
    """Read a training TOML file and apply ``--set`` overrides."""
    doc = load_toml(path)
    return config_from_dict(apply_overrides(doc, list(overrides)), os.path.dirname(os.path.abspath(path)), str(path))
