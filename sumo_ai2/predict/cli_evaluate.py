"""``sumo-ai2 evaluate --data KIND:PATH --checkpoint NAME|FILE ... --out metrics.json``."""

from __future__ import annotations

import sys
from pathlib import Path

from sumo_ai2.errors import UserError
from sumo_ai2.jsonio import write_json

HELP = "score predictor checkpoints and baselines on a trajectory data set (metrics.json)"


def add_data_arguments(parser) -> None:
    """Arguments shared with ``sumo-ai2 tables``."""
    parser.add_argument("--data", required=True, metavar="KIND:PATH",
                        help="trajectories: ngsim:FILE.csv, highd:NN_tracks.csv or sumo:FILE.parquet "
                             "(ngsim:shipped:ngsim-dev = the packaged NGSIM dev data)")
    parser.add_argument("--frames", metavar="FIRST:END", help="use only frames FIRST <= frame < END "
                        "(e.g. 3300:3900, the held-out slice of the NGSIM dev data)")
    parser.add_argument("--stride", type=int, default=5, metavar="FRAMES",
                        help="one scene per host every FRAMES frames (default 5)")
    parser.add_argument("--radius", type=float, default=40.0, metavar="M",
                        help="scene radius: neighbours within M metres of the host (default 40)")
    parser.add_argument("--max-agents", type=int, default=9, metavar="N",
                        help="agents per scene including the host, nearest first (default 9)")
    parser.add_argument("--num-threads", type=int, default=1, help="torch CPU threads (default 1)")


def parse_frames(text: str | None):
    if text is None:
        return None
    lo, sep, hi = text.partition(":")
    try:
        return int(lo), int(hi)
    except ValueError:
        raise UserError(f"--frames {text!r}: expected FIRST:END, two integers") from None


def load_scene_set(args):
    from sumo_ai2.data.trajectories import parse_data_spec
    from sumo_ai2.predict.dataset import SHIPPED_NGSIM, load_scenes

    if args.data.endswith(SHIPPED_NGSIM):
        kind, path = "ngsim", SHIPPED_NGSIM
    else:
        kind, path = parse_data_spec(args.data)
    if args.stride < 1:
        raise UserError(f"--stride {args.stride}: must be >= 1")
    scenes = {"stride_frames": args.stride, "radius_m": args.radius, "max_agents": args.max_agents}
    return load_scenes(kind, path, parse_frames(args.frames), scenes, where=args.data)


def add_arguments(parser) -> None:
    add_data_arguments(parser)
    parser.add_argument("--checkpoint", action="append", default=[], metavar="NAME|FILE",
                        help="a shipped checkpoint (highway, ngsim) or a file; repeatable")
    parser.add_argument("--behaviour", choices=["last_step", "average", "self_prediction", "traditional"],
                        help="host behaviour for every checkpoint (default: average; traditional for "
                             "kinematic checkpoints)")
    parser.add_argument("--out", required=True, help="metrics JSON file to write")


def checkpoint_label(spec: str, taken: set) -> str:
    path = Path(spec)
    label = spec if spec in ("highway", "ngsim") else path.parent.name if path.stem in ("best", "last") \
        else path.stem
    base, k = label, 2
    while label in taken:
        label, k = f"{base}_{k}", k + 1
    taken.add(label)
    return label


def run(args) -> int:
    from sumo_ai2.predict.api import Predictor
    from sumo_ai2.predict.evaluate import evaluate

    if not args.checkpoint:
        raise UserError("--checkpoint: give at least one (highway, ngsim or a file)")
    taken: set = set()
    predictors = {checkpoint_label(c, taken): Predictor.load(c, args.num_threads) for c in args.checkpoint}
    sset = load_scene_set(args)
    doc = evaluate(sset, predictors, args.behaviour)
    write_json(args.out, doc)
    for name, m in doc["models"].items():
        print(f"{name:>28}: RMSE@50 most probable {m['most_probable']['rmse_m']['50']:.2f} m, "
              f"best-of-M {m['best_of_m']['rmse_m']['50']:.2f} m", file=sys.stderr)
    print(f"{doc['windows']} windows -> {args.out}", file=sys.stderr)
    return 0
