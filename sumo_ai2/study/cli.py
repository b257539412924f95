"""``sumo-ai2 study FILE``: run a parameter study (:mod:`sumo_ai2.study.plan`) on Dask workers, resumably.

Writes ``OUT/runs/<run>/`` (each a normal run folder), ``OUT/plan.json``, ``OUT/study_runs.parquet/.csv`` and
``OUT/study_points.csv`` (:mod:`sumo_ai2.study.collect`), and prints the per-point table. Rerunning the same
command runs only what is missing. Exit status 1 when a run failed (each failure is one line on stderr).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from sumo_ai2.errors import UserError

HELP = "run a parameter study (a grid of scenario parameters x seeds) on Dask workers; resumable"


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("study", type=Path, help="study file (TOML, e.g. analyzer/study_demand.toml)")
    p.add_argument("--out", type=Path, default=None, metavar="DIR", help="study folder (default: runs/study-NAME)")
    p.add_argument("--workers", type=int, default=None, metavar="N",
                   help="local Dask worker processes (default: the study file's, else 2)")
    p.add_argument("--scheduler", default=None, metavar="ADDRESS",
                   help="use a running Dask scheduler (e.g. tcp://host:8786) instead of a local cluster")
    p.add_argument("--storage", choices=["shared", "return"], default=None,
                   help="where run folders are written: 'shared' (the workers write into --out, which they must "
                        "all see) or 'return' (each run comes back through Dask); default shared on a local "
                        "cluster, return with --scheduler")
    p.add_argument("--timeout", type=float, default=None, metavar="S", help="give up a run after S seconds")
    p.add_argument("--dry-run", action="store_true", help="list the runs and exit")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")


def _points_markdown(study, points) -> str:
    from sumo_ai2.markdown import markdown_table

    header = ["Point", *study.grid, "Runs", "Conflicts per veh-h (mean)", "sd", "Ratio to base", "p vs base",
              "TET per veh-h [s]"]
    rows = [[int(r["point"]), *(r[k] for k in study.grid), int(r["runs"]), r["conflicts_per_veh_h_mean"],
             r["conflicts_per_veh_h_sd"], r["conflicts_ratio_to_base"], r["p_vs_base"], r["tet_s_per_veh_h_mean"]]
            for _, r in points.iterrows()]
    return markdown_table(header, rows)


def run(args: argparse.Namespace) -> int:
    from sumo_ai2.study.plan import load_study

    if args.workers is not None and not 1 <= args.workers <= 256:
        raise UserError(f"--workers: {args.workers} is not in [1, 256]")
    if args.timeout is not None and not args.timeout > 0:
        raise UserError(f"--timeout: {args.timeout} is not a positive number of seconds")
    study = load_study(args.study)
    out = args.out if args.out is not None else Path("runs") / f"study-{study.name}"
    if out.exists() and not out.is_dir():
        raise UserError(f"{out}: exists and is not a folder")
    if args.dry_run:
        for r in study.runs:
            print(r.run_id, f"point {r.point}", " ".join(r.overrides))
        return 0

    from tqdm import tqdm

    from sumo_ai2.study.collect import run_complete
    from sumo_ai2.study.execute import run_study

    done = sum(run_complete(out / "runs" / r.run_id) for r in study.runs)
    print(f"study {study.name}: {len(study.runs)} runs ({done} finished earlier) -> {out}", file=sys.stderr)
    bar = tqdm(total=len(study.runs), initial=done, unit="run", disable=args.no_progress, file=sys.stderr)

    def on_done(spec, result) -> None:
        bar.update(1)
        if result["returncode"]:
            log = out / "runs" / f"{spec.run_id}.stderr.txt"
            tqdm.write(f"sumo-ai2 study: {spec.run_id} failed: {result['error']} (log: {log})", file=sys.stderr)

    try:
        outcome, points = run_study(study, out, workers=args.workers, scheduler=args.scheduler, storage=args.storage,
                                    timeout_s=args.timeout, on_done=on_done)
    finally:
        bar.close()
    if len(points):
        print(_points_markdown(study, points))
    print(f"{outcome.ran} run now, {outcome.earlier} earlier, {len(outcome.failed)} failed -> "
          f"{out / 'study_runs.parquet'}", file=sys.stderr)
    return 1 if outcome.failed else 0
