"""Checkpoint files: a ``torch.save`` dict of plain tensors, numbers and one JSON string, nothing pickled.

Layout (loaded with ``torch.load(path, weights_only=True)``, so no arbitrary object is ever unpickled)::

    {"format": "sumo_ai2.hgt/1", "config_json": "<json>", "model": state_dict,
     "optimizer": state_dict (training checkpoints only), "epoch": int}

``config_json`` holds ``{"model": HGTConfig fields, "host_plan": HostPlan value, "train": {...},
"history": [...]}``. Writes go to a temporary file in the same folder and are moved into place.
"""

from __future__ import annotations

import dataclasses
import enum
import json
import os
from pathlib import Path

import torch

from sumo_ai2.dynamics import Behaviour
from sumo_ai2.errors import UserError
from sumo_ai2.atomic import atomic_path
from sumo_ai2.predict.model import HGT, HGTConfig, Interaction

FORMAT = "sumo_ai2.hgt/1"
SHIPPED_DIR = Path(__file__).resolve().parent.parent / "checkpoints"
SHIPPED = ("highway", "ngsim")


class HostPlan(str, enum.Enum):
    """Which host plan conditions the predictor.

    BICYCLE: the true host future in training (a ``true_plan_fraction`` of the scenes, and every branch scene),
        the RK4 bicycle-model plan of a behaviour in the other training scenes and in evaluation.
    KINEMATIC: the HGT-Kinematic ablation as the paper defines it: trained like BICYCLE on the true host future,
        with the constant-velocity-and-heading plan wherever BICYCLE uses the bicycle model (the other training
        scenes and evaluation). Only the plan generator differs from the full HGT.
    KINEMATIC_ONLY: the constant-velocity plan everywhere, the true host future never, branch scenes included
        (the HGT-Kinematic recipe before 2026-12-14: a model that cannot learn to follow a plan, a plan-free
        control).
    """

    BICYCLE = "bicycle"
    KINEMATIC = "kinematic"
    KINEMATIC_ONLY = "kinematic_only"

    @property
    def constant_velocity(self) -> bool:
        """Whether the evaluation-time plan is the constant-velocity one (the Traditional behaviour)."""
        return self is not HostPlan.BICYCLE

    @property
    def behaviour(self) -> Behaviour:
        """The host behaviour a checkpoint is validated and evaluated with."""
        return Behaviour.TRADITIONAL if self.constant_velocity else Behaviour.AVERAGE


def model_config_to_dict(cfg: HGTConfig) -> dict:
    return {k: (v.value if isinstance(v, enum.Enum) else v) for k, v in dataclasses.asdict(cfg).items()}


def model_config_from_dict(d: dict, where: str = "model") -> HGTConfig:
    names = {f.name for f in dataclasses.fields(HGTConfig)}
    unknown = set(d) - names
    if unknown:
        raise UserError(f"{where}: unknown model setting {sorted(unknown)[0]!r}")
    d = dict(d)
    defaults = HGTConfig()
    for key, value in d.items():
        want = type(getattr(defaults, key))
        if want in (int, float) and (isinstance(value, bool) or not isinstance(value, (int, float))):
            raise UserError(f"{where}: {key} = {value!r} is not a number")
        if want is int and value != int(value):
            raise UserError(f"{where}: {key} = {value!r} is not a whole number")
        if want is bool and not isinstance(value, bool):
            raise UserError(f"{where}: {key} = {value!r} is not true/false")
        if want in (int, float):
            d[key] = want(value)
    if "interaction" in d:
        try:
            d["interaction"] = Interaction(d["interaction"])
        except ValueError:
            raise UserError(f"{where}: interaction must be one of {[i.value for i in Interaction]}, "
                            f"not {d['interaction']!r}") from None
    try:
        return HGTConfig(**d)
    except ValueError as exc:
        raise UserError(f"{where}: {exc}") from None


def resolve(name_or_path: str | os.PathLike) -> Path:
    """A shipped checkpoint name (``highway``, ``ngsim``) or a file path -> the file (the NGSIM ablations of the
    paper's table are research files: ``research/checkpoints/``)."""
    if str(name_or_path) in SHIPPED:
        path = SHIPPED_DIR / f"{name_or_path}.pt"
        if not path.exists():
            raise UserError(f"checkpoint {name_or_path!r}: not shipped in this installation ({path})")
        return path
    path = Path(name_or_path)
    if not path.is_file():
        raise UserError(f"checkpoint {str(name_or_path)!r}: no such file (shipped names: {', '.join(SHIPPED)})")
    return path


def save(path: str | os.PathLike, model: HGT, config: dict, optimizer=None, epoch: int = 0) -> None:
    """Write a checkpoint atomically; ``config`` is the JSON-able dict described in the module docstring."""
    blob = {"format": FORMAT, "config_json": json.dumps(config, sort_keys=True), "model": model.state_dict(),
            "epoch": int(epoch)}
    if optimizer is not None:
        blob["optimizer"] = optimizer.state_dict()
    with atomic_path(path) as tmp:
        torch.save(blob, tmp)


def load(name_or_path: str | os.PathLike) -> tuple[HGT, dict, dict]:
    """-> (model in eval mode, config dict, raw blob). Raises UserError for a missing or corrupt file."""
    path = resolve(name_or_path)
    try:
        blob = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as exc:  # torch raises many types for a damaged file
        raise UserError(f"checkpoint {path}: not a readable checkpoint ({type(exc).__name__})") from None
    if not isinstance(blob, dict) or blob.get("format") != FORMAT:
        raise UserError(f"checkpoint {path}: not a {FORMAT} checkpoint")
    try:
        config = json.loads(blob["config_json"])
        model = HGT(model_config_from_dict(config["model"], f"checkpoint {path}"))
        model.load_state_dict(blob["model"])
        HostPlan(config.get("host_plan", HostPlan.BICYCLE.value))
    except UserError:
        raise
    except Exception as exc:
        raise UserError(f"checkpoint {path}: inconsistent contents ({type(exc).__name__}: "
                        f"{str(exc).splitlines()[0][:120]})") from None
    model.eval()
    return model, config, blob
