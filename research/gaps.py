"""``python -m research gaps``: seed gaps and verdicts of saved ``sumo-ai2 tables --out`` files.

Reads the per-checkpoint metrics (``"checkpoints"``) of one or more tables JSON files and prints, for each, the
mean and spread over seeds of every column at 50 frames and the seed-gap table with its non-inferiority verdicts
(:func:`research.seed_gap.gap_table`) at ``--margin``, then one overall line: is the full HGT at least as
good as every ablation on every measure of every file? ``--looks K`` judges each file as the last of K
O'Brien-Fleming looks (seeds added after an earlier verdict).

``--pool`` treats the files as one seed set scored on the same windows (new seeds evaluated in a separate
``tables`` run): each column's checkpoints are merged, a checkpoint named in several files is counted once and
must have the same scores in each (within 1e-9 m, a check that the files scored the same windows), and the files
must agree on the window count and, where both record it, on ``"scored_on"`` (data, frames, scene options).

``--out`` writes {"margin_m", "looks", "files": {FILE (pooled: "A + B"): seed_gaps}, "at_least_as_good": bool}.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

from sumo_ai2.errors import UserError
from sumo_ai2.jsonio import write_json

HELP = "judge saved 'sumo-ai2 tables --out' files: seed gaps and 'at least as good' verdicts at a margin"


def add_margin_argument(parser) -> None:
    """``--margin`` and ``--looks``."""
    from research.seed_gap import MARGIN_M

    parser.add_argument("--margin", type=float, default=MARGIN_M, metavar="M",
                        help="non-inferiority margin [m]: the full HGT is at least as good as an ablation when the "
                             f"upper end of the 95 %% interval of their gap is below M (default {MARGIN_M})")
    parser.add_argument("--looks", type=int, default=1, metavar="K",
                        help="judge the seeds as the last of K equally spaced looks at accumulating seeds (seeds "
                             "added after an earlier verdict): the interval widens to the O'Brien-Fleming final "
                             "boundary, 95.2 %% for K = 2 (default 1: a plain 95 %% interval)")


def check_judging(args) -> None:
    """One-line UserError for a non-finite ``--margin`` or a ``--looks`` below 1."""
    import math

    if not math.isfinite(args.margin):
        raise UserError(f"--margin {args.margin}: expected a finite number of metres")
    if args.looks < 1:
        raise UserError(f"--looks {args.looks}: expected a whole number of looks >= 1")


def add_arguments(parser) -> None:
    parser.add_argument("results", nargs="+", metavar="TABLES.json", help="files written by 'sumo-ai2 tables --out'")
    add_margin_argument(parser)
    parser.add_argument("--pool", action="store_true",
                        help="treat the files as one seed set scored on the same windows (seeds evaluated in "
                             "separate 'tables' runs)")
    parser.add_argument("--out", help="also write the gaps and verdicts as JSON to this file")


def _per_checkpoint(path: str, min_full: int = 2) -> tuple[dict, dict[str, dict[str, dict]]]:
    """(file header {"windows", "scored_on"}, {column: {checkpoint: metric document}}) of a tables JSON file with
    at least ``min_full`` full-HGT checkpoints; a one-line UserError if it is not one."""
    from research.seed_gap import MEASURES

    try:
        doc = json.loads(Path(path).read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise UserError(f"{path}: no such file") from None
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise UserError(f"{path}: not a JSON file ({exc})") from None
    columns = doc.get("checkpoints") if isinstance(doc, dict) else None
    if not isinstance(columns, dict) or not isinstance(columns.get("HGT"), dict) or len(columns["HGT"]) < min_full:
        raise UserError(f"{path}: no 'checkpoints' with {'two or more' if min_full > 1 else 'any'} full-HGT entries "
                        "(write it with 'sumo-ai2 tables --checkpoint A --checkpoint B ... --out FILE')")
    for label, by_name in columns.items():
        for name, metrics in by_name.items():
            for _key, measure, value in MEASURES:
                try:
                    ok = isinstance(value(metrics), (int, float))
                except (KeyError, TypeError):
                    ok = False
                if not ok:
                    raise UserError(f"{path}: checkpoints.{label}.{name}: no {measure} value")
    return {"windows": int(doc.get("windows", 0)), "scored_on": doc.get("scored_on")}, columns


def _pool(loaded: dict) -> tuple[dict, dict[str, dict[str, dict]]]:
    """Merge the files of :func:`_per_checkpoint` into one seed set (see the module docstring)."""
    from research.seed_gap import MEASURES

    first = next(iter(loaded))
    head, merged = loaded[first][0], {}
    for path, (other, columns) in loaded.items():
        if other["windows"] != head["windows"]:
            raise UserError(f"{path}: {other['windows']} windows, {first} has {head['windows']}: --pool needs "
                            "tables scored on the same windows")
        if None not in (other["scored_on"], head["scored_on"]) and other["scored_on"] != head["scored_on"]:
            raise UserError(f"{path}: scored_on {other['scored_on']} differs from {first}'s {head['scored_on']}")
        for label, by_name in columns.items():
            into = merged.setdefault(label, {})
            for name, metrics in by_name.items():
                if name in into and any(abs(value(into[name]) - value(metrics)) > 1e-9 for *_k, value in MEASURES):
                    raise UserError(f"{path}: checkpoints.{label}.{name} scores differently in another file: "
                                    "--pool needs tables scored on the same windows")
                into[name] = metrics
    if len(merged["HGT"]) < 2:
        raise UserError(f"{' + '.join(loaded)}: fewer than two full-HGT checkpoints in all")
    return head, merged


def _means(per: dict[str, list[dict]]) -> list[str]:
    """Markdown lines: every column's seed count and mean +- sample sd of each measure at 50 frames."""
    import numpy as np

    from sumo_ai2.markdown import markdown_table
    from research.seed_gap import MEASURES

    def spread(values: list[float]) -> str:
        sd = f" ± {np.std(values, ddof=1):.3f}" if len(values) > 1 else ""
        return f"{np.mean(values):.3f}{sd}"

    rows = [[label, len(docs)] + [spread([value(m) for m in docs]) for _key, _name, value in MEASURES]
            for label, docs in per.items()]
    return ["Mean ± sd over seeds at 50 frames (m)", "",
            markdown_table(["Model", "Seeds"] + [name for _key, name, _value in MEASURES], rows), ""]


def run(args) -> int:
    from research.seed_gap import design, gap_table, not_shown

    check_judging(args)
    loaded = {path: _per_checkpoint(path, 1 if args.pool else 2) for path in args.results}  # all checked first
    if args.pool:
        loaded = {" + ".join(loaded): _pool(loaded)}
    out, files, short = [], {}, []
    for path, (head, columns) in loaded.items():
        per = {label: list(by_name.values()) for label, by_name in columns.items()}
        gaps, lines = gap_table(per, args.margin, args.looks)
        files[path] = gaps
        short += not_shown(gaps)
        out += [f"## {path} ({head['windows']} windows)", ""] + _means(per) + lines
    ok = not short
    phrase = design(args.looks)
    judged = f"margin {args.margin:.3f} m" + (f", {phrase}" if phrase else "")
    pooled = " pooled" if args.pool else ""
    out.append(f"All {len(args.results)} file(s){pooled}, {judged}: " +
               ("the full HGT is at least as good as every ablation on every measure." if ok else
                f"at least as good not shown on {len(short)} row(s)."))
    if args.out:
        write_json(args.out, {"margin_m": args.margin, "looks": args.looks, "files": files, "at_least_as_good": ok})
    sys.stdout.write("\n".join(out) + "\n")
    return 0
