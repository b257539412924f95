"""``sumo-ai2 analyze TRAJECTORIES``: the analysis of ``sumo-ai2 run`` on a recorded trajectory file."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

HELP = ("analyse a recorded trajectory file (SUMO fcd-output, SSAM .trj, NGSIM, HighD, our recordings) into the "
        "same run folder as `run`")

from sumo_ai2.run.live import add_gui_arguments
from sumo_ai2.run.recording_kind import RecordingKind

KINDS = tuple(k.value for k in RecordingKind)


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("trajectories", type=Path, metavar="TRAJECTORIES",
                   help="the trajectory file (0.1 s steps): a SUMO fcd-output (.xml, .xml.gz), an SSAM .trj, an NGSIM "
                        "raw export (.csv), a HighD NN_tracks.csv, or a recording of ours (.parquet)")
    p.add_argument("--kind", choices=KINDS, default=None, help="the file's format (default: from its name)")
    p.add_argument("--scenario", default=None, metavar="NAME|FILE",
                   help="take the analysis parameters (and, unless --sumocfg/--network, the network and vehicle "
                        "types) from this shipped scenario, scenario .toml or .sumocfg")
    p.add_argument("--sumocfg", type=Path, default=None, metavar="CFG",
                   help="the .sumocfg the file was recorded with: its network and vehicle types")
    p.add_argument("--network", type=Path, default=None, metavar="NET", help="the network (.net.xml)")
    p.add_argument("--types", type=Path, action="append", default=[], metavar="FILE",
                   help="a route or additional file with vType definitions (vehicle sizes; repeatable)")
    p.add_argument("--begin", type=float, default=None, metavar="S",
                   help="analyse from this time [s] (earlier frames only fill the histories; default: the "
                        "file's first)")
    p.add_argument("--end", type=float, default=None, metavar="S",
                   help="analyse up to this time [s], excluded (default: after the file's last)")
    p.add_argument("--out", type=Path, default=None, metavar="DIR",
                   help="output folder (default: a new folder under runs/)")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE",
                   help="override an analysis parameter, e.g. --set interval_s=1.0 (repeatable)")
    p.add_argument("--trj", action="store_true", help="also write trajectories.trj for FHWA's SSAM")
    p.add_argument("--overwrite", action="store_true",
                   help="replace a non-empty --out folder once the new analysis has finished")
    p.add_argument("--base", type=Path, default=None, metavar="RUN",
                   help="a finished run folder to compare with: summary.json and the report's findings give this "
                        "run's conflict rates per vehicle-hour against it")
    p.add_argument("--windows", type=int, default=1, metavar="N",
                   help="cut the analysed span into N time windows analysed in parallel on Dask workers and merged "
                        "into one run folder (the same results as one window; default 1: no Dask)")
    p.add_argument("--workers", type=int, default=None, metavar="W",
                   help="with --windows: local worker processes (default: one per window, at most the cores)")
    p.add_argument("--scheduler", default=None, metavar="ADDRESS",
                   help="with --windows: a running Dask scheduler (its workers need the file and the network at "
                        "the same paths) instead of a local cluster")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    add_gui_arguments(p)


def _kind(path: Path, kind: str | None) -> RecordingKind:
    from sumo_ai2.errors import UserError

    if kind is not None:
        return RecordingKind(kind)
    name = path.name.lower()
    if name.endswith((".xml", ".xml.gz")):
        return RecordingKind.FCD
    by_suffix = {".trj": RecordingKind.TRJ, ".parquet": RecordingKind.SUMO,
                 ".csv": RecordingKind.HIGHD if name.endswith("_tracks.csv") else RecordingKind.NGSIM}
    if path.suffix.lower() in by_suffix:
        return by_suffix[path.suffix.lower()]
    raise UserError(f"{path}: cannot tell the file's format from its name; give --kind ({', '.join(KINDS)})")


def _checked(args: argparse.Namespace, kind: RecordingKind, base) -> tuple[Path | None, bool]:
    """(the .sumocfg to read the network and vehicle types from, or None; whether the span is cut into time
    windows) after checking that the arguments go together (a one-line UserError otherwise)."""
    from sumo_ai2.errors import UserError

    fcd = kind == RecordingKind.FCD
    if not fcd and (args.network is not None or args.sumocfg is not None or args.trj):
        raise UserError(f"{args.trajectories}: --network, --sumocfg and --trj go with an fcd-output only (a {kind} "
                        "file is analysed without a network)")
    if fcd and args.scenario is None and args.sumocfg is None and args.network is None:
        raise UserError(f"{args.trajectories}: an fcd-output needs its network: give --network NET.net.xml, "
                        "--sumocfg CFG or --scenario NAME")
    sumocfg = args.sumocfg if args.sumocfg is not None else (base.sumocfg if args.network is None else None)
    sharded = args.windows != 1 or args.scheduler is not None or args.workers is not None
    if sharded and (args.windows < 1 or (args.workers is not None and args.workers < 1)):
        raise UserError(f"--windows {args.windows} / --workers {args.workers}: expected positive numbers")
    if sharded and base.analysis.outputs.write_trj:
        raise UserError(f"{args.trajectories}: --trj (write_trj) is not merged over --windows; write the file's "
                        "SSAM trajectories with `sumo-ai2 export-trj` instead")
    return sumocfg, sharded


def run(args: argparse.Namespace) -> int:
    from sumo_ai2.analysis.scenario import load_scenario
    from sumo_ai2.errors import UserError
    from sumo_ai2.interrupt import stop_with_parent

    stop_with_parent()
    base = load_scenario(args.scenario, list(args.overrides) + (["write_trj=true"] if args.trj else []))
    kind = _kind(args.trajectories, args.kind)
    sumocfg, sharded = _checked(args, kind, base)

    from tqdm import tqdm

    from sumo_ai2.analysis.analyzer import check_frames
    from sumo_ai2.predict.api import Predictor
    from sumo_ai2.report.compare import load_base
    from sumo_ai2.report.run_dir import run_dir
    from sumo_ai2.run.analyze import analyze_recording, open_recording, recording_scenario
    from sumo_ai2.run.live import live_options

    rec = open_recording(args.trajectories, kind, sumocfg, args.network, args.types)
    begin = rec.first_s if args.begin is None else args.begin
    end = rec.last_s + 0.05 if args.end is None else args.end
    if not end > begin:
        raise UserError(f"--begin {begin:g} / --end {end:g}: nothing to analyse (the file spans "
                        f"{rec.first_s:g}-{rec.last_s:g} s)")
    scenario = recording_scenario(base, rec, begin, end)
    against = load_base(args.base) if args.base is not None else None  # checked before any output
    choice = scenario.analysis.predictor
    predictor = Predictor.load(choice.checkpoint, num_threads=choice.num_threads, device=choice.device)
    check_frames(predictor, choice.checkpoint)  # before any output (the windows' workers load it again)
    live = live_options(args)
    if live is not None and (rec.net_file is None or sharded):
        raise UserError(f"{args.trajectories}: --gui shows an fcd-output on its network, in one window (give "
                        "--network or --sumocfg, no --windows)")
    if sharded:
        return _run_windows(args, kind, sumocfg, rec, scenario, begin, end, against)
    with run_dir(args.out, prefix=scenario.name, overwrite=args.overwrite) as folder:
        bar = tqdm(total=min(end, rec.last_s) - rec.first_s, unit="s", disable=args.no_progress, file=sys.stderr,
                   bar_format="{l_bar}{bar}| {n:.1f}/{total:.0f} s [{elapsed}<{remaining}]")

        def progress(t: float) -> None:
            bar.update(t - rec.first_s - bar.n)

        try:
            state, _ = analyze_recording(rec, scenario, folder, predictor, begin, end, progress, against, live)
        finally:
            bar.close()
    return _done(args, rec, state, folder, begin, end)


def _done(args, rec, state, work, begin: float, end: float) -> int:
    from sumo_ai2.clock import DT_S

    out = args.out if args.out is not None else work
    status = "complete" if state.interrupted is None else f"INCOMPLETE ({state.interrupted})"
    print(f"{args.trajectories}: {begin:g}-{min(end, rec.last_s + DT_S, state.simulated_s + DT_S):g} s analysed, "
          f"{len(state.vehicles)} vehicles, {state.analysis_steps} analysis steps, {state.conflicts} conflicts; "
          f"{status}")
    print(f"report: {out / 'report.html'}")
    return 0 if state.interrupted is None else 130


def _run_windows(args, kind: str, sumocfg, rec, scenario, begin: float, end: float, against=None) -> int:
    """``--windows``: the span cut into time windows on Dask workers (sumo_ai2/run/windows.py)."""
    from sumo_ai2.report.run_dir import run_dir
    from sumo_ai2.run.windows import Source, analyze_windows

    source = Source(args.trajectories.resolve(), kind, sumocfg.resolve() if sumocfg is not None else None,
                    args.network.resolve() if args.network is not None else None,
                    tuple(t.resolve() for t in args.types), rec.scan)

    def on_done(finished: int, total: int) -> None:
        if not args.no_progress:
            print(f"windows: {finished}/{total} analysed", file=sys.stderr, flush=True)

    with run_dir(args.out, prefix=scenario.name, overwrite=args.overwrite) as work:
        state, _ = analyze_windows(source, rec, scenario, work, begin, end, args.windows, args.workers,
                                   args.scheduler, on_done, against)
    return _done(args, rec, state, work, begin, end)

