"""``sumo-ai2 crashes``: expected crashes from the extremes of pooled run folders.

``sumo-ai2 crashes RUN [RUN ...] [--measure hfttc|ttc|ttc2d|pet] [--modes weighted|most-probable]
[--method pot|block] [--threshold auto|S] [--block auto|S] [--exposure-veh-h-per-year X | --aadt N
--hours-per-year H] [--by network|edge] [--bootstrap N] [--seed K] --out crashes.json`` pools the runs (seeds of
one design, as ``compare`` pools them), prints one line per area and writes ``crashes.json`` atomically
(:mod:`sumo_ai2.report.crashes`). ``--threshold S`` and ``--block S`` are in seconds of the measure / of time;
the threshold is on the negated measure (``-1.5`` = TTC 1.5 s).
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

from sumo_ai2.errors import UserError

HELP = "expected crashes by extreme value theory (GPD over a threshold or GEV of block maxima) from run folders"


def add_arguments(p: argparse.ArgumentParser) -> None:
    from sumo_ai2.report.crash_records import MEASURES, MODES

    p.add_argument("runs", nargs="+", type=Path, metavar="RUN", help="run folders of one design (pooled)")
    p.add_argument("--measure", choices=MEASURES, default="hfttc", help="surrogate measure (default hfttc)")
    p.add_argument("--modes", choices=MODES, default=None,
                   help="HF-TTC modes: probability-weighted tail (default for pot) or the most probable mode "
                        "(default and only choice for block)")
    p.add_argument("--method", choices=("pot", "block"), default="pot",
                   help="peaks over threshold (GPD, default) or block maxima (GEV)")
    p.add_argument("--threshold", default="auto", metavar="auto|S",
                   help="POT threshold on the negated measure (< 0, e.g. -1.5 for TTC 1.5 s); default auto")
    p.add_argument("--block", default="auto", metavar="auto|S", help="block length [s] for --method block")
    ex = p.add_mutually_exclusive_group()
    ex.add_argument("--exposure-veh-h-per-year", type=float, default=None, metavar="X",
                    help="yearly exposure [veh-h] for crashes per year")
    ex.add_argument("--aadt", type=float, default=None, metavar="N",
                    help="annual average daily traffic [veh/day] (with --hours-per-year)")
    p.add_argument("--hours-per-year", type=float, default=None, metavar="H",
                   help="hours a year the analysed traffic stands for (with --aadt)")
    p.add_argument("--by", choices=("network", "edge"), default="network", help="network only, or also per edge")
    p.add_argument("--bootstrap", type=int, default=200, metavar="N", help="bootstrap samples (default 200)")
    p.add_argument("--seed", type=int, default=0, help="bootstrap seed (default 0)")
    p.add_argument("--out", type=Path, required=True, metavar="FILE.json", help="crashes.json to write")


def _number_or_auto(flag: str, text: str, check, what: str) -> str | float:
    if text == "auto":
        return text
    try:
        v = float(text)
    except ValueError:
        raise UserError(f"{flag}: {text!r} is neither 'auto' nor a number") from None
    if not (math.isfinite(v) and check(v)):
        raise UserError(f"{flag}: {text} is not {what}")
    return v


def _options(args: argparse.Namespace) -> tuple[str, str | float, str | float]:
    """Validated (modes, threshold, block); UserError naming the flag otherwise."""
    from sumo_ai2.jsonio import check_out_path

    modes = args.modes or ("most-probable" if args.method == "block" else "weighted")
    if args.method == "block" and modes == "weighted":
        raise UserError("--modes weighted: block maxima need one value per encounter; use --modes most-probable")
    threshold = _number_or_auto("--threshold", args.threshold, lambda v: v < 0, "a negative number (below the "
                                "crash level 0 of the negated measure)")
    block = _number_or_auto("--block", args.block, lambda v: v > 0, "a positive time in seconds")
    if (args.aadt is None) != (args.hours_per_year is None):
        raise UserError("--aadt and --hours-per-year go together")
    for flag, v in (("--exposure-veh-h-per-year", args.exposure_veh_h_per_year), ("--aadt", args.aadt),
                    ("--hours-per-year", args.hours_per_year)):
        if v is not None and not (math.isfinite(v) and v > 0):
            raise UserError(f"{flag}: {v:g} is not a positive number")
    if args.hours_per_year is not None and args.hours_per_year > 8784:
        raise UserError(f"--hours-per-year: {args.hours_per_year:g} is more than a year's 8784 hours")
    if not args.bootstrap >= 20:
        raise UserError(f"--bootstrap: {args.bootstrap} is fewer than 20 samples")
    check_out_path(args.out)
    return modes, threshold, block


def _line(name: str, est: dict, method: str) -> str:
    """One area's line: its estimate and interval, or its verdict."""
    seen = (f"{est['exceedances']} of {est['encounters']} encounters above the threshold" if method == "pot"
            else f"{est['exceedances']} blocks, {est['encounters']} encounters")
    if est["verdict"] != "estimated":
        return f"{name}: {est['verdict']} ({seen}); no estimate"
    ci = est["ci95"]
    interval = f" [{ci[0] + 0.0:.3g}, {ci[1] + 0.0:.3g}]" if ci else ""  # + 0.0: no "-0"
    return (f"{name}: {est['crashes_per_million_veh_h']:.3g}{interval} crashes per million veh-h, "
            f"P(crash per encounter) {est['p_crash_per_encounter']:.3g} ({seen}){_scale(est)}")


def _scale(est: dict) -> str:
    """The estimate per million veh-km and against the US average of all roads (empty without a distance)."""
    from sumo_ai2.report.crashes import times_text

    if est.get("times_us_average") is None:
        return ""
    return (f"; {est['crashes_per_million_veh_km']:.3g} per million veh-km, "
            f"{times_text(est['times_us_average'])} the US all-roads average")


def run(args: argparse.Namespace) -> int:
    from sumo_ai2.jsonio import write_json_out
    from sumo_ai2.report.crash_records import load
    from sumo_ai2.report.crashes import crashes_doc, yearly_exposure

    modes, threshold, block = _options(args)
    enc = load(args.runs, args.measure, modes)
    if threshold != "auto" and threshold < enc.floor:
        raise UserError(f"--threshold: {threshold:g} is below {enc.floor:g}, under which the runs do not record "
                        f"{args.measure} (their threshold {-enc.floor:g} s): excesses there are unobserved")
    exposure = yearly_exposure(enc, args.exposure_veh_h_per_year, args.aadt, args.hours_per_year)
    doc, details = crashes_doc(enc, len(args.runs), args.measure, args.method, threshold, block, args.by,
                               n_boot=args.bootstrap, seed=args.seed, exposure_veh_h_per_year=exposure)
    choice = details["choice"]
    value = choice["threshold"] if args.method == "pot" else choice["block_s"]
    how = ("no threshold or block (too few values)" if not math.isfinite(value) else
           f"threshold {value:.3g}" if args.method == "pot" else f"blocks of {value:g} s")
    what = f"{args.measure} ({modes} modes)" if args.measure == "hfttc" else args.measure
    print(f"{what}, {args.method}, {how}, {len(args.runs)} run(s), "
          f"{enc.vehicle_hours:.2f} veh-h; 95 % percentile bootstrap intervals")
    print(_line("network", doc["network"], args.method))
    for edge, est in doc["edges"].items():
        print(_line(edge, est, args.method))
    if "per_year" in doc and doc["per_year"]["network"] is not None:
        y = doc["per_year"]["network"]
        print(f"network per year ({exposure:.4g} veh-h): {y[0]:.3g} crashes"
              + (f" [{y[1]:.3g}, {y[2]:.3g}]" if y[1] is not None else ""))
    write_json_out(args.out, doc)
    print(f"-> {args.out}", file=sys.stderr)
    return 0
