"""``sumo-ai2 compare``: SSAM's t-test between two designs, and their conflict rates per vehicle-hour.

``sumo-ai2 compare --a RUN [--a RUN ...] --b RUN [--b RUN ...] [--level 0.95] [--out compare.json]`` reads
each run folder's ``conflicts.parquet`` and ``network.parquet`` (:mod:`sumo_ai2.report.compare`), prints two
Markdown tables and writes them as JSON (NaN as null, infinities as "inf").
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from sumo_ai2.errors import UserError

HELP = "compare two designs' run folders: SSAM's t-test per measure and conflict rates per vehicle-hour"


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--a", dest="runs_a", action="append", type=Path, required=True, metavar="RUN",
                   help="run folder of the base design (repeat for replications)")
    p.add_argument("--b", dest="runs_b", action="append", type=Path, required=True, metavar="RUN",
                   help="run folder of the alternative design (repeat for replications)")
    p.add_argument("--level", type=float, default=0.95, help="confidence level of the intervals (default 0.95)")
    p.add_argument("--max-ttc", type=float, default=None, metavar="S",
                   help="per-measure tests only over conflicts with TTC <= S (SSAM's conflict definition, e.g. 1.5)")
    p.add_argument("--crashes", choices=("hfttc", "ttc", "ttc2d", "pet"), default=None, metavar="MEASURE",
                   help="also expected crashes per design by extreme value theory (as `sumo-ai2 crashes` with "
                        "its defaults) and their ratio B / A")
    p.add_argument("--out", type=Path, default=None, metavar="FILE.json", help="also write the tables as JSON")


def _load_side(runs: list[Path]):
    import pandas as pd

    from sumo_ai2.report import CONFLICTS_PARQUET, NETWORK_PARQUET, SUMMARY_JSON
    from sumo_ai2.report.compare import run_totals
    from sumo_ai2.records.schema import CONFLICTS_FORMAT, NETWORK_FORMAT
    from sumo_ai2.report.summary import read_summary
    from sumo_ai2.report.tables import read_parquet

    conflicts, totals = [], []
    for run in runs:
        if not run.is_dir():
            raise UserError(f"{run}: not a folder")
        conflicts.append(read_parquet(run / CONFLICTS_PARQUET, CONFLICTS_FORMAT))
        totals.append(run_totals(read_parquet(run / NETWORK_PARQUET, NETWORK_FORMAT)))
        if (run / SUMMARY_JSON).is_file() and not read_summary(run / SUMMARY_JSON).complete:
            print(f"sumo-ai2 compare: warning: {run} did not complete; its tables are partial", file=sys.stderr)
    return pd.concat(conflicts, ignore_index=True), totals


def run(args: argparse.Namespace) -> int:
    from sumo_ai2.jsonio import check_out_path, write_json_out
    from sumo_ai2.markdown import interval, markdown_table
    from sumo_ai2.report.compare import measure_tests, rate_tests, records

    if not 0.5 <= args.level < 1.0:
        raise UserError(f"--level: {args.level} is not in [0.5, 1)")
    if args.max_ttc is not None and not args.max_ttc > 0:
        raise UserError(f"--max-ttc: {args.max_ttc} is not a positive time in seconds")
    if args.out is not None:
        check_out_path(args.out)
    conf_a, totals_a = _load_side(args.runs_a)
    conf_b, totals_b = _load_side(args.runs_b)
    measures = measure_tests(conf_a, conf_b, args.level, args.max_ttc)
    rates = rate_tests(totals_a, totals_b, args.level)
    pct = f"{100 * args.level:g} %"
    m_rows = [[name, int(r.n_a), r.mean_a, int(r.n_b), r.mean_b, r.difference, interval(r.low, r.high), r.t, r.p,
               "yes" if r.significant else "no"] for name, r in measures.iterrows()]
    r_rows = []
    for name, r in rates.iterrows():
        totals = (int(r.total_a), int(r.total_b)) if name.startswith("conflicts") else (r.total_a, r.total_b)
        r_rows.append([name, *totals, r.rate_a, r.rate_b, r.ratio, interval(r.low, r.high), r.p, r.p_runs])
    hours = f"A {sum(t['vehicle_hours'] for t in totals_a):.2f} veh-h in {len(totals_a)} run(s), " \
            f"B {sum(t['vehicle_hours'] for t in totals_b):.2f} veh-h in {len(totals_b)} run(s)"
    only = "" if args.max_ttc is None else f", conflicts with TTC <= {args.max_ttc:g} s"
    print(f"SSAM t-test per measure (Welch, difference = B - A, {pct} interval{only})\n")
    print(markdown_table(["Measure", "n A", "mean A", "n B", "mean B", "B - A", f"{pct} interval", "t", "p",
                          "significant"], m_rows))
    print(f"\nPer vehicle-hour ({hours}; ratio = B / A, exact Poisson test; p runs: Welch over runs)\n")
    print(markdown_table(["Quantity", "total A", "total B", "A per veh-h", "B per veh-h", "B / A",
                          f"{pct} interval", "p", "p runs"], r_rows))
    crashes = _crash_table(args) if args.crashes else None
    if args.out is not None:
        doc = {"level": args.level, "max_ttc_s": args.max_ttc,
               "runs_a": [str(p) for p in args.runs_a], "runs_b": [str(p) for p in args.runs_b],
               "vehicle_hours_a": [t["vehicle_hours"] for t in totals_a],
               "vehicle_hours_b": [t["vehicle_hours"] for t in totals_b],
               "measures": records(measures), "rates": records(rates)}
        if crashes is not None:
            doc["crashes"] = crashes
        write_json_out(args.out, doc)
        print(f"\n-> {args.out}", file=sys.stderr)
    return 0


def _crash_table(args: argparse.Namespace) -> dict:
    """Print the expected crashes of both designs and their ratio; return the row for the JSON."""
    from sumo_ai2.markdown import interval, markdown_table
    from sumo_ai2.report.compare import crash_ratio
    from sumo_ai2.report.crash_records import load
    from sumo_ai2.report.crashes import crashes_doc

    sides = []
    for seed, runs in ((0, args.runs_a), (1, args.runs_b)):  # independent bootstraps
        doc, details = crashes_doc(load(runs, args.crashes, "weighted"), len(runs), args.crashes, "pot", seed=seed)
        sides += [doc["network"], details["fits"]["network"]]
    r = crash_ratio(*sides, level=args.level)
    print(f"\nExpected crashes per million veh-h ({args.crashes}, peaks over an automatic threshold, 95 % bootstrap "
          "intervals; B / A with the interval of the bootstrap ratios; no crash record validates them)\n")
    print(markdown_table(["A", "A interval", "B", "B interval", "B / A", "interval"],
                         [[r["rate_a"] if r["verdict_a"] == "estimated" else r["verdict_a"],
                           interval(r["low_a"], r["high_a"]),
                           r["rate_b"] if r["verdict_b"] == "estimated" else r["verdict_b"],
                           interval(r["low_b"], r["high_b"]), r["ratio"], interval(r["low"], r["high"])]]))
    return {args.crashes: r}
