"""``python -m research response``: does a model use its host plan? The host-plan and branch responses.

Host-plan response (:func:`research.plan_response.plan_response`): how far each model moves the host's followers
when its host plan brakes instead of keeping speed. On a counterfactual-branch table (``sumo-ai2 record
--branches``) also the branch response: the followers' true reaction to the host's braking against the predicted
one. The columns are those of ``sumo-ai2 tables`` (``--checkpoint``, ``--gnn``, ``--deterministic``,
``--kinematic``, each repeatable: a column is the mean over its checkpoints).
"""

from __future__ import annotations

import sys

from sumo_ai2.jsonio import write_json
from sumo_ai2.markdown import markdown_table
from sumo_ai2.predict.cli_tables import ABLATIONS, load_models, mean_metrics
from sumo_ai2.predict.cli_evaluate import add_data_arguments, load_scene_set

HELP = "host-plan response (and, on branch tables, branch response) of trained checkpoints"


def add_arguments(parser) -> None:
    add_data_arguments(parser)
    parser.add_argument("--checkpoint", action="append", help="full HGT: shipped name or file (default ngsim)")
    for label, key in ABLATIONS:
        parser.add_argument(f"--{key}", metavar="FILE", action="append", help=f"{label} checkpoint")
    parser.add_argument("--out", help="also write the numbers as JSON to this file")


def _response_table(models: dict, sset, doc: dict) -> list[str]:
    """The host-plan response of every column (mean over its checkpoints)."""
    from research.plan_response import plan_response

    response = {label: mean_metrics([plan_response(p, sset) for p in ps]) for label, ps in models.items()}
    doc["plan_response"] = response
    rows = [[label, r["host_change_m"], int(r["followers"]), r["follower_change_m"], r["other_change_m"]]
            for label, r in response.items()]
    return ["Host-plan response: the host brakes at 3 m/s^2 instead of keeping its speed; mean change of the "
            "most probable 5 s position along the host heading (m)", "",
            markdown_table(["Model", "Host plan", "Followers", "Followers' change", "Others' change"], rows), ""]


def _branch_table(models: dict, sset, doc: dict) -> list[str]:
    """On a counterfactual-branch data set: the followers' true reaction to the host braking against each
    model's (mean over its checkpoints); nothing on other data."""
    from research.plan_response import branch_pairs, branch_response

    if len(branch_pairs(sset)[0]) == 0:
        return []
    response = {label: mean_metrics([branch_response(p, sset) for p in ps]) for label, ps in models.items()}
    doc["branch_response"] = response
    rows = [[label, int(r["pairs"]), int(r["followers"]), r["host_change_m"], r["true_change_m"],
             r["predicted_change_m"], r["rmse_true_plan_m"], r["rmse_keep_plan_m"], r["others_true_change_m"],
             r["others_predicted_change_m"]] for label, r in response.items()]
    return ["Branch response: the same state with and without the host braking; followers' change of the 5 s "
            "position along the host heading (m), true and predicted (conditioned on the host's true future), and "
            "their most-probable RMSE at 50 frames in the braking arm conditioned on the true future and on a "
            "keep-speed plan; the other scored agents' true and predicted change", "",
            markdown_table(["Model", "Pairs", "Followers", "Host change", "True change", "Predicted change",
                 "RMSE, true plan", "RMSE, keep plan", "Others, true", "Others, predicted"], rows), ""]


def run(args) -> int:
    _names, models = load_models(args)
    sset = load_scene_set(args)
    doc: dict = {}
    out = _response_table(models, sset, doc) + _branch_table(models, sset, doc)
    if args.out:
        write_json(args.out, doc)
    sys.stdout.write("\n".join(out) + "\n")
    return 0
