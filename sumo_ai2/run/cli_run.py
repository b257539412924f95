"""``sumo-ai2 run``: analyse a SUMO scenario into a run folder (the product's main job)."""

from __future__ import annotations

import argparse
from pathlib import Path

from sumo_ai2.run.live import add_gui_arguments


HELP = "run a scenario with the analyzer and write ssm.xml, tables, network statistics and report.html"


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--scenario", default=None, metavar="NAME|FILE",
                   help="shipped scenario name (default: default), a scenario .toml, or any SUMO .sumocfg")
    p.add_argument("--duration", type=float, default=None, metavar="S", help="simulated seconds to analyse")
    p.add_argument("--seed", type=int, default=None, metavar="N", help="SUMO random seed")
    p.add_argument("--out", type=Path, default=None, metavar="DIR",
                   help="output folder (default: a new folder under runs/)")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE",
                   help="override a scenario parameter, e.g. --set interval_s=1.0 (repeatable)")
    p.add_argument("--compare-sumo-ssm", action="store_true",
                   help="also run SUMO's SSM device and report how our TTC agrees with it")
    p.add_argument("--trj", action="store_true",
                   help="also write trajectories.trj for FHWA's SSAM (version 3.0 with z, metres, 0.1 s steps)")
    p.add_argument("--fcd", action="store_true",
                   help="also write SUMO's fcd-output of the run (fcd.xml.gz, from 5 s before the analysed "
                        "window) for `sumo-ai2 analyze`")
    p.add_argument("--overwrite", action="store_true",
                   help="replace a non-empty --out folder once the new run has finished (a failed rerun keeps it)")
    p.add_argument("--base", type=Path, default=None, metavar="RUN",
                   help="a finished run folder to compare with: summary.json and the report's findings give this "
                        "run's conflict rates per vehicle-hour against it")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    add_gui_arguments(p)


def run(args: argparse.Namespace) -> int:
    from sumo_ai2.analysis.scenario import load_scenario
    from sumo_ai2.interrupt import stop_with_parent

    stop_with_parent()  # a run started by `sumo-ai2 study` stops when its Dask worker does

    overrides = list(args.overrides)
    labels = {}  # the flag behind an override, for its error message
    if args.duration is not None:
        overrides.append(f"scenario.duration_s={args.duration}")
        labels[overrides[-1]] = f"--duration {args.duration:g}"
    if args.seed is not None:
        overrides.append(f"scenario.seed={args.seed}")
        labels[overrides[-1]] = f"--seed {args.seed}"
    if args.trj:
        overrides.append("write_trj=true")
    scenario = load_scenario(args.scenario, overrides, labels)
    from sumo_ai2.run.live import live_options

    live = live_options(args)
    from sumo_ai2.report.compare import load_base

    base = load_base(args.base) if args.base is not None else None  # checked before the run starts

    from sumo_ai2.analysis.analyzer import check_frames
    from sumo_ai2.run.progress import RunProgress
    from sumo_ai2.run.runner import run_scenario
    from sumo_ai2.predict.api import Predictor
    from sumo_ai2.report.run_dir import run_dir

    predictor = Predictor.load(scenario.analysis.predictor.checkpoint, num_threads=scenario.analysis.predictor.num_threads,
                                device=scenario.analysis.predictor.device)
    check_frames(predictor, scenario.analysis.predictor.checkpoint)  # before any output
    with run_dir(args.out, prefix=scenario.name, overwrite=args.overwrite) as work:
        progress = RunProgress(None if scenario.auto_warmup else scenario.analysis.runtime.warmup_s,
                               scenario.duration_s, disable=args.no_progress)
        try:
            state, _ = run_scenario(scenario, work, predictor, progress,
                                    sumo_ssm_file=work / "sumo_ssm.xml" if args.compare_sumo_ssm else None,
                                    fcd_file=work / "fcd.xml.gz" if args.fcd else None, base=base, live=live)
        finally:
            progress.close()
    out = args.out if args.out is not None else work  # --overwrite wrote into a sibling, now moved into place
    status = "complete" if state.interrupted is None else f"INCOMPLETE ({state.interrupted})"
    print(f"{scenario.name}: {state.simulated_s:.1f} s simulated, {len(state.vehicles)} vehicles, "
          f"{state.analysis_steps} analysis steps, {state.conflicts} conflicts; {status}")
    print(f"report: {out / 'report.html'}")
    return 0 if state.interrupted is None else 130
