"""``sumo-ai2 gaps``: re-judge saved ``sumo-ai2 tables --out`` files without predicting again.

Reads the per-checkpoint metrics (``"checkpoints"``) of one or more tables JSON files and prints, for each, the
seed-gap table with its non-inferiority verdicts (:func:`sumo_ai2.predict.seed_gap.gap_table`) at ``--margin``,
then one overall line: is the full HGT at least as good as every ablation on every measure of every file?
``--out`` writes {"margin_m", "files": {FILE: seed_gaps}, "at_least_as_good": bool} as JSON.
"""

from __future__ import annotations

import json
import math
import sys
from pathlib import Path

from sumo_ai2.errors import UserError
from sumo_ai2.jsonio import write_json

HELP = "re-judge saved 'tables --out' files: seed gaps and 'at least as good' verdicts at a margin"


def add_arguments(parser) -> None:
    from sumo_ai2.predict.cli_tables import add_margin_argument

    parser.add_argument("results", nargs="+", metavar="TABLES.json", help="files written by 'sumo-ai2 tables --out'")
    add_margin_argument(parser)
    parser.add_argument("--out", help="also write the gaps and verdicts as JSON to this file")


def _per_checkpoint(path: str) -> tuple[int, dict[str, list[dict]]]:
    """(windows, {column: [metric documents]}) of a tables JSON file; a one-line UserError if it is not one."""
    from sumo_ai2.predict.seed_gap import MEASURES

    try:
        doc = json.loads(Path(path).read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise UserError(f"{path}: no such file") from None
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise UserError(f"{path}: not a JSON file ({exc})") from None
    columns = doc.get("checkpoints") if isinstance(doc, dict) else None
    if not isinstance(columns, dict) or not isinstance(columns.get("HGT"), dict) or len(columns["HGT"]) < 2:
        raise UserError(f"{path}: no 'checkpoints' with two or more full-HGT entries (write it with 'sumo-ai2 "
                        "tables --checkpoint A --checkpoint B ... --out FILE')")
    per = {}
    for label, by_name in columns.items():
        per[label] = list(by_name.values())
        for name, metrics in by_name.items():
            for _key, measure, value in MEASURES:
                try:
                    ok = isinstance(value(metrics), (int, float))
                except (KeyError, TypeError):
                    ok = False
                if not ok:
                    raise UserError(f"{path}: checkpoints.{label}.{name}: no {measure} value")
    return int(doc.get("windows", 0)), per


def run(args) -> int:
    from sumo_ai2.predict.seed_gap import gap_table, not_shown

    if not math.isfinite(args.margin):
        raise UserError(f"--margin {args.margin}: expected a finite number of metres")
    loaded = {path: _per_checkpoint(path) for path in args.results}  # every file checked before any output
    out, files, short = [], {}, []
    for path, (windows, per) in loaded.items():
        gaps, lines = gap_table(per, args.margin)
        files[path] = gaps
        short += not_shown(gaps)
        out += [f"## {path} ({windows} windows)", ""] + lines
    ok = not short
    out.append(f"All {len(loaded)} file(s), margin {args.margin:.3f} m: " +
               ("the full HGT is at least as good as every ablation on every measure." if ok else
                f"at least as good not shown on {len(short)} row(s)."))
    if args.out:
        write_json(args.out, {"margin_m": args.margin, "files": files, "at_least_as_good": ok})
    sys.stdout.write("\n".join(out) + "\n")
    return 0
