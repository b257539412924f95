"""``sumo-ai2 tables``: the paper's host-behaviour table and ablation table, as Markdown.

Host-behaviour table (paper Table "prediction_metrics"): one checkpoint, conditioned in turn on the Last-Step,
Average and Self-Prediction plans and on the Traditional (constant velocity and heading) plan; ADE, FDE, MAE
and overall RMSE over all 50 frames of the best-of-M mode (the paper's "single best mode"), and the same for
the most probable mode.

Ablation table (paper Table "abalation_test"): RMSE at 10..50 frames of HGT and of the HGT-GNN,
HGT-Deterministic and HGT-Kinematic checkpoints, each with its default host plan, best-of-M and most probable.
``--known-plan`` conditions the bicycle-plan checkpoints on the host's true future instead (an ego vehicle
knows the plan it will drive; on counterfactual branches that is the braking the history cannot show), while
HGT-Kinematic keeps its constant-velocity plan.

Seeds: every model option may be repeated (``--checkpoint A --checkpoint B --kinematic C --kinematic D``, e.g. the
same recipe trained with ``--set train.seed=0,1,2``). A column is then the mean over its checkpoints of each
RMSE, a "seed spread" table lists every checkpoint's RMSE at 50 frames, and the JSON keeps each checkpoint's
metrics under ``"checkpoints"``. The seed-to-seed spread on our data is 0.01-0.05 m at 50 frames, as large as
some ablation gaps, so comparisons between single checkpoints can mislead; the seed-gap verdicts over such a
file and the host-plan response probes are research tools (``research/`` in the repository, not installed).
The host-behaviour table uses the first ``--checkpoint``.
"""

from __future__ import annotations

import sys

import numpy as np

from sumo_ai2.markdown import markdown_table
from sumo_ai2.jsonio import write_json
from sumo_ai2.predict.cli_evaluate import add_data_arguments, load_scene_set

HELP = "print the host-behaviour and ablation tables (Markdown) for trained checkpoints"

BEHAVIOURS = (("Last-Step", "last_step"), ("Average", "average"), ("Self-Prediction", "self_prediction"),
              ("Traditional", "traditional"))
ABLATIONS = (("HGT-GNN", "gnn"), ("HGT-Deterministic", "deterministic"), ("HGT-Kinematic", "kinematic"))


def add_arguments(parser) -> None:
    add_data_arguments(parser)
    parser.add_argument("--checkpoint", action="append",
                        help="full HGT: shipped name or file (default ngsim); repeat for several seeds")
    for label, key in ABLATIONS:
        parser.add_argument(f"--{key}", metavar="FILE", action="append",
                            help=f"{label} checkpoint (omit to skip its column); repeat for several seeds")
    parser.add_argument("--known-plan", action="store_true",
                        help="ablation table: condition the bicycle-plan checkpoints on the host's true future (the "
                             "plan an ego vehicle knows; HGT-Kinematic keeps its constant-velocity plan) instead of "
                             "the Average behaviour's RK4 plan; the behaviour table gains a 'Known plan' row")
    parser.add_argument("--out", help="also write the numbers as JSON to this file")


def scored_on(args) -> dict:
    """What a table was scored on (``"scored_on"`` in its JSON: files to pool must agree on it)."""
    return {"data": args.data, "frames": args.frames, "stride": args.stride, "radius": args.radius,
            "max_agents": args.max_agents, "known_plan": args.known_plan}


def _overall(traj, prob, fut, choose: str) -> dict:
    """ADE, FDE, MAE, overall RMSE of the chosen mode (traj (K, M, T, 2), prob (K, M), fut (K, T, 2))."""
    k = np.arange(traj.shape[0])
    dist = np.linalg.norm(traj - fut[:, None], axis=-1)  # (K, M, T)
    m = dist.mean(-1).argmin(-1) if choose == "best_of_m" else prob.argmax(-1)
    d, diff = dist[k, m], traj[k, m] - fut
    return {"ade_m": float(d.mean()), "fde_m": float(d[:, -1].mean()), "mae_m": float(np.abs(diff).sum(-1).mean()),
            "rmse_m": float(np.sqrt((d**2).mean()))}


def mean_metrics(docs: list[dict]) -> dict:
    """Element-wise mean of metric documents of the same shape (nested dicts of floats)."""
    first = docs[0]
    if isinstance(first, dict):
        return {k: mean_metrics([d[k] for d in docs]) for k in first}
    return float(np.mean(docs))


def _behaviour_tables(hgt, sset, fut, doc: dict, known_plan: bool = False) -> list[str]:
    """The host-behaviour table of one checkpoint, both selections; fills ``doc["behaviours"]``."""
    from sumo_ai2.predict.evaluate import model_forecasts

    out = []
    rows_of = list(BEHAVIOURS) + ([("Known plan", None)] if known_plan else [])
    for choose in ("best_of_m", "most_probable"):
        rows = []
        for label, value in rows_of:
            res = _overall(*model_forecasts(hgt, sset, value, known_plan=value is None), fut, choose)
            doc["behaviours"].setdefault(label, {})[choose] = res
            rows.append([label, res["ade_m"], res["fde_m"], res["mae_m"], res["rmse_m"]])
        out += [f"Host behaviour ({choose.replace('_', '-')} mode, metres)", "",
                markdown_table(["Behaviour", "ADE", "FDE", "MAE", "RMSE"], rows), ""]
    return out


def _ablation_tables(models: dict, names: dict, sset, fut, doc: dict, known_plan: bool = False) -> list[str]:
    """RMSE by horizon per column (mean over its checkpoints) and, with several, the seed spread."""
    from sumo_ai2.predict.evaluate import model_forecasts
    from sumo_ai2.predict.metrics import HORIZONS, forecast_metrics

    per = {label: [forecast_metrics(*model_forecasts(p, sset, known_plan=known_plan), fut) for p in ps]
           for label, ps in models.items()}
    scores = {label: mean_metrics(docs) for label, docs in per.items()}
    doc["ablations"] = scores
    seeds = " (mean over checkpoints)" if any(len(ps) > 1 for ps in models.values()) else ""
    seeds += ", known host plan" if known_plan else ""
    out = []
    for choose in ("best_of_m", "most_probable"):
        rows = [[h] + [scores[label][choose]["rmse_m"][str(h)] for label in models] for h in HORIZONS]
        out += [f"Ablation: RMSE (m) by horizon ({choose.replace('_', '-')} mode){seeds}", "",
                markdown_table(["Horizon (frame)"] + list(models), rows), ""]
    if seeds:
        rows = [[label, str(n), m["most_probable"]["rmse_m"]["50"], m["best_of_m"]["rmse_m"]["50"]]
                for label in models for n, m in zip(names[label], per[label])]
        out += ["Seed spread: RMSE (m) at 50 frames of every checkpoint", "",
                markdown_table(["Model", "Checkpoint", "Most probable", "Best-of-M"], rows), ""]
        doc["checkpoints"] = {label: dict(zip(map(str, names[label]), per[label])) for label in models}
    return out


def load_models(args) -> tuple[dict, dict]:
    """``(names, models)``: every column's checkpoint names and loaded predictors (ablations first, full last)."""
    from sumo_ai2.predict.api import Predictor

    names = {label: getattr(args, key) for label, key in ABLATIONS if getattr(args, key)}
    names["HGT"] = args.checkpoint or ["ngsim"]
    return names, {label: [Predictor.load(n, args.num_threads) for n in files] for label, files in names.items()}


def run(args) -> int:
    from sumo_ai2.predict.evaluate import truth

    names, models = load_models(args)
    sset = load_scene_set(args)
    fut = truth(sset)
    doc = {"windows": int(fut.shape[0]), "scored_on": scored_on(args), "behaviours": {}, "ablations": {}}
    out = [f"Scored windows: {fut.shape[0]} ({args.data}, frames {args.frames or 'all'})", ""]
    out += _behaviour_tables(models["HGT"][0], sset, fut, doc, args.known_plan)
    out += _ablation_tables(models, names, sset, fut, doc, args.known_plan)
    if args.out:
        write_json(args.out, doc)
    sys.stdout.write("\n".join(out) + "\n")
    return 0
