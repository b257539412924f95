"""``sumo-ai2 train CONFIG.toml [--set section.key=value ...]``: train an HGT checkpoint.

A config that records its SUMO data (``[data] record_sumocfg``) gets its trajectory and branch tables recorded
first when they are missing (:func:`sumo_ai2.sim.record.record_training_tables`); training itself
(:mod:`sumo_ai2.predict.train`) only reads tables.
"""

from __future__ import annotations

import shutil
import sys
from pathlib import Path

from sumo_ai2.atomic import atomic_path

HELP = "train the HGT trajectory predictor from a TOML config (resumable)"


def add_arguments(parser) -> None:
    parser.add_argument("config", help="training config, e.g. analyzer/train_ngsim.toml")
    parser.add_argument("--set", dest="overrides", action="append", default=[], metavar="SECTION.KEY=VALUE",
                        help="override a config value, e.g. --set train.epochs=3 --set model.n_modes=1")
    parser.add_argument("--no-resume", action="store_true", help="start over even if out_dir/last.pt exists")
    parser.add_argument("--export", metavar="FILE", help="copy the best checkpoint to FILE when done")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")


def run(args) -> int:
    from sumo_ai2.predict.train import train
    from sumo_ai2.predict.train_config import load_config

    cfg = load_config(args.config, args.overrides)
    if cfg.record_sumocfg and cfg.data_kind == "sumo":
        from sumo_ai2.sim.record import record_training_tables  # libsumo only when a recording is asked for

        record_training_tables(cfg.data_path, cfg.record_sumocfg, cfg.record_duration_s, cfg.record_seed,
                               cfg.branches_path, cfg.branches_seed, progress=not args.no_progress)
    best = train(cfg, resume=not args.no_resume, progress=not args.no_progress)
    if args.export:
        with atomic_path(args.export) as tmp:
            shutil.copyfile(best, tmp)
        best = Path(args.export)
    print(f"best checkpoint: {best}", file=sys.stderr)
    return 0
