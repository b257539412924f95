"""``sumo-ai2 record``: run a SUMO scenario and write its trajectories as a trajectory table (Parquet)."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from sumo_ai2.errors import UserError
from sumo_ai2.sim.record import record_scenario
from sumo_ai2.clock import DT_S

HELP = "run a SUMO scenario and record 10 Hz trajectories (trajectories/1 Parquet) for training"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--sumocfg", type=Path, required=True, help="SUMO configuration (.sumocfg)")
    parser.add_argument("--duration", type=float, required=True, metavar="S",
                        help="simulated seconds to record (stops earlier when no vehicles remain)")
    parser.add_argument("--seed", type=int, default=42, help="SUMO random seed (default 42)")
    parser.add_argument("--out", type=Path, required=True, metavar="FILE.parquet", help="output table")
    parser.add_argument("--step-length", type=float, default=DT_S, metavar="S",
                        help="SUMO step [s]; must divide 0.1 (default 0.1)")
    parser.add_argument("--branches", action="store_true",
                        help="record counterfactual branches instead: every 6 s, hosts brake in one arm and drive on "
                             "in the other, from the same saved state (sumo_ai2/sim/branches.py; step 0.1 s)")


def _check(args: argparse.Namespace) -> None:
    if not args.duration > 0:
        raise UserError(f"--duration {args.duration!r}: must be > 0")
    ratio = DT_S / args.step_length if args.step_length > 0 else 0.0
    if not (args.step_length > 0 and abs(ratio - round(ratio)) < 1e-9 and round(ratio) >= 1):
        raise UserError(f"--step-length {args.step_length!r}: must be 0.1 s divided by a whole number")
    if not args.out.parent.is_dir():
        raise UserError(f"--out {args.out}: folder {args.out.parent} does not exist")


def run(args: argparse.Namespace) -> int:
    _check(args)
    if args.branches:
        from sumo_ai2.sim.branches import record_branches

        if abs(args.step_length - DT_S) > 1e-9:
            raise UserError(f"--step-length {args.step_length!r}: --branches records at 0.1 s steps")
        hosts = record_branches(args.sumocfg, args.duration, args.seed, args.out)
        print(f"wrote {hosts} branch hosts (two arms each) to {args.out}", file=sys.stderr)
        return 0
    rows = record_scenario(args.sumocfg, args.duration, args.seed, args.out, args.step_length)
    print(f"wrote {rows} rows to {args.out}", file=sys.stderr)
    return 0
