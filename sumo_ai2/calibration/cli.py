"""``sumo-ai2 calibrate``: fit SUMO's drivers to recorded car following, or evaluate a calibration.

- ``--target trajectory`` (default): one deterministic KraussPS driver fitted to the recorded spacing
  (:mod:`~sumo_ai2.calibration.trajectory`), written as ``calibrated.json`` and ``car_following.add.xml``.
- ``--target safety``: a stochastic, heterogeneous driver population fitted to the recorded safety indicators
  (:mod:`~sumo_ai2.calibration.safety`), each candidate family searched on Dask, the family chosen by its
  objective on the held-out (later) pairs; written as ``safety.json`` and ``car_population.add.xml`` (and, with
  ``--ship``, into the shipped ``routes/vtypes.add.xml``).
- ``--evaluate RECORD``: the evaluation record (:mod:`~sumo_ai2.calibration.evaluation`) of either kind of
  record on any NGSIM file's pairs.
"""

from __future__ import annotations

import argparse
import datetime
import hashlib
import importlib.metadata
import time
from dataclasses import asdict
from pathlib import Path

import scipy
from tqdm import tqdm

from sumo_ai2.calibration.safety import GUARD_RATIO
from sumo_ai2.data.resources import SHIPPED_NGSIM, ngsim_dev_path
from sumo_ai2.errors import UserError
from sumo_ai2.jsonio import write_json
from sumo_ai2.paths import repo_root

HELP = "fit SUMO's drivers to NGSIM car-following pairs (trajectory or safety target), or evaluate a calibration"

SPLIT_FRAMES = {"trajectory": 3300, "safety": 3000}
"""Default split frame per target: pairs starting before it calibrate, the others validate. The safety target
holds out more (22 of 101 dev pairs against 13): its KS distances need more held-out pairs to mean anything."""


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--data", default=SHIPPED_NGSIM,
                        help="NGSIM raw-export CSV with car-following pairs: PATH, ngsim:PATH, or shipped:ngsim-dev "
                             "(the packaged NGSIM I-80 dev data; the default)")
    parser.add_argument("--target", choices=("trajectory", "safety"), default="trajectory",
                        help="trajectory: one driver fitted to the spacing (today's fit); safety: a driver "
                             "population fitted to the real safety indicators (default: %(default)s)")
    parser.add_argument("--evaluate", type=Path, metavar="RECORD",
                        help="evaluate this calibration record (calibrated.json or safety.json) on --data; "
                             "--out names the evaluation JSON")
    parser.add_argument("--out", type=Path, default=None,
                        help="output folder (default: <repo>/routes/calibration); with --evaluate, the JSON file")
    parser.add_argument("--seed", type=int, default=0, help="seed (default: %(default)s)")
    parser.add_argument("--split-frame", type=int, default=None,
                        help="pairs starting before this Frame_ID calibrate, the rest validate "
                             "(default: 3300 for trajectory, 3000 for safety)")
    parser.add_argument("--network", type=Path, default=None,
                        help="calibration net folder (default: <repo>/networks/calibration, built if missing)")
    traj = parser.add_argument_group("trajectory target")
    traj.add_argument("--max-pairs", type=int, default=None,
                      help="calibration pairs the optimiser uses, a seeded subsample (default: all)")
    traj.add_argument("--maxiter", type=int, default=25, help="differential-evolution generations (default: 25)")
    traj.add_argument("--popsize", type=int, default=6, help="population multiplier, popsize*4 (default: 6)")
    safety = parser.add_argument_group("safety target and --evaluate")
    safety.add_argument("--families", default="krauss,krauss+driverstate,idm+driverstate,eidm",
                        help="candidate model families, comma-separated (default: %(default)s)")
    safety.add_argument("--trials", type=int, default=150, help="Optuna trials per family (default: 150)")
    safety.add_argument("--seeds", type=int, default=3,
                        help="replicates per trial: new drivers and SUMO seed each (default: 3)")
    safety.add_argument("--validation-seeds", type=int, default=10,
                        help="replicates of the final evaluations and of --evaluate (default: 10)")
    safety.add_argument("--vtypes", type=int, default=100,
                        help="drivers drawn into the shipped vTypeDistribution 'car' (default: 100)")
    safety.add_argument("--network-check", type=Path, default=repo_root() / "routes" / "capacity.sumocfg",
                        metavar="SUMOCFG", help="scenario each family's best population drives through, counting "
                                                "SUMO's collisions (default: routes/capacity.sumocfg)")
    safety.add_argument("--network-check-s", type=float, default=700.0, metavar="S",
                        help="simulated seconds of the network check (default: 700, past the weave's breakdown)")
    safety.add_argument("--ship", action="store_true",
                        help="also write the population into routes/vtypes.add.xml (the shipped car)")
    safety.add_argument("--split", choices=("all", "calibration", "validation"), default="all",
                        help="--evaluate: the pairs evaluated, by the record's split frame (default: all)")
    safety.add_argument("--guard-ratio", type=float, default=GUARD_RATIO, metavar="R",
                        help="spacing RMSPE relative to the trajectory fit's from which the objective's guard "
                             "costs; higher lets the drivers differ more, for a wider spread of time gaps "
                             "(default: %(default)s; see the record's families.*.trade_off)")
    safety.add_argument("--platoon-followers", type=int, default=2, metavar="K",
                        help="also replay platoons of a recorded leader and K simulated followers, where the data "
                             "chains pairs (evaluated, not fitted; 0: none; default: %(default)s)")
    safety.add_argument("--workers", type=int, default=2, help="local Dask workers (default: 2)")
    safety.add_argument("--scheduler", default=None, help="address of a running Dask scheduler instead")


def _check(args: argparse.Namespace) -> None:
    for name in ("max_pairs", "maxiter", "popsize", "trials", "seeds", "validation_seeds", "vtypes", "workers"):
        value = getattr(args, name)
        if value is not None and value < 1:
            raise UserError(f"--{name.replace('_', '-')} must be >= 1, got {value}")
    if not args.guard_ratio >= 1.0:
        raise UserError(f"--guard-ratio must be >= 1 (the trajectory fit's own error), got {args.guard_ratio}")
    if args.platoon_followers < 0:
        raise UserError(f"--platoon-followers must be >= 0, got {args.platoon_followers}")


DATA_KINDS = ("ngsim", "highd")
"""Recordings whose car-following pairs are read (``KIND:PATH``)."""


def data_source(spec: str) -> tuple[str, Path]:
    """``PATH`` (NGSIM), ``ngsim:PATH``, ``highd:PATH/NN_tracks.csv`` or ``shipped:ngsim-dev`` (the packaged
    NGSIM I-80 dev data) -> (kind, file). Pairs need a leader column: NGSIM's ``Preceding``, HighD's
    ``precedingId``."""
    if spec.removeprefix("ngsim:") == SHIPPED_NGSIM:
        return "ngsim", ngsim_dev_path()
    kind, sep, rest = spec.partition(":")
    if sep and kind and "/" not in kind and len(kind) > 1:
        if kind.lower() not in DATA_KINDS:
            raise UserError(f"--data {spec}: car-following pairs are read from NGSIM (ngsim:PATH) or HighD "
                            f"(highd:PATH/NN_tracks.csv) files; {kind!r} is not one of them")
        kind, spec = kind.lower(), rest
    else:
        kind = "ngsim"
    path = Path(spec)
    if not path.is_file():
        raise UserError(f"{path}: file not found")
    return kind, path


def read_data_pairs(kind: str, path: Path):
    """(pairs, track speed limit [m/s]) of a recording of ``kind`` (:data:`DATA_KINDS`)."""
    from sumo_ai2.sim.replay import TRACK_SPEED_MPS

    if kind == "highd":
        from sumo_ai2.data.highd_pairs import read_highd_pairs, track_speed_mps

        pairs = read_highd_pairs(path)
        return pairs, track_speed_mps(path, pairs)
    from sumo_ai2.data.pairs import read_pairs

    return read_pairs(path), TRACK_SPEED_MPS


def sha256(path: Path) -> str:
    digest = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def provenance(path: Path, started: float) -> dict:
    """The record's common tail: data file, SUMO version, creation time, wall time."""
    return {"data": {"file": path.name, "sha256": sha256(path)},
            "sumo_version": importlib.metadata.version("eclipse-sumo"),
            "created_utc": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
            "wall_s": round(time.monotonic() - started, 1)}


def run(args: argparse.Namespace) -> int:
    import tempfile

    from sumo_ai2.sim.replay import TRACK_SPEED_MPS, track_network

    _check(args)
    started = time.monotonic()
    kind, data = data_source(args.data)
    pairs, speed_mps = read_data_pairs(kind, data)
    if not pairs:
        raise UserError(f"{data}: no car-following pair (a car with the same recorded leader for >= 30 s)")
    if kind != "ngsim" and args.evaluate is not None and args.split != "all":
        raise UserError(f"--split {args.split}: the record's split frame is of its own data; use --split all on "
                        f"{kind} data")
    with tempfile.TemporaryDirectory(prefix="sumo_ai2_tracks_") as tracks:
        default_dir = repo_root() / "networks" / "calibration" if speed_mps == TRACK_SPEED_MPS else tracks
        net = track_network(args.network or default_dir, speed_mps=speed_mps)
        return _dispatch(args, data, pairs, net, started)


def _dispatch(args: argparse.Namespace, data: Path, pairs, net: Path, started: float) -> int:
    if args.evaluate is not None:
        from sumo_ai2.calibration.cli_safety import run_evaluate

        return run_evaluate(args, data, pairs, net, started)
    if args.target == "safety":
        from sumo_ai2.calibration.cli_safety import run_safety

        return run_safety(args, data, pairs, net, started)
    return _run_trajectory(args, data, pairs, net, started)


def _run_trajectory(args, data: Path, pairs, net: Path, started: float) -> int:
    from sumo_ai2.atomic import atomic_write_bytes
    from sumo_ai2.calibration.trajectory import (
        DEFAULT_BOUNDS, SUMO_DEFAULTS, VTYPE_ID, FitSettings, evaluate, fit, sumo_attributes, vtype_file_text,
    )
    from sumo_ai2.data.pairs import split_pairs, subsample
    from sumo_ai2.sim.replay import TRACK_SPEED_MPS

    split = args.split_frame if args.split_frame is not None else SPLIT_FRAMES["trajectory"]
    calib, valid = split_pairs(pairs, split)
    if not calib:
        raise UserError(f"{data}: no car-following pair starts before frame {split}")
    used = subsample(calib, args.max_pairs, args.seed)
    settings = FitSettings(maxiter=args.maxiter, popsize=args.popsize, seed=args.seed)
    total = (settings.maxiter + 1) * settings.popsize * 4 * len(used)
    with tqdm(total=total, desc="calibrate (pair runs)", unit="run") as bar:
        result = fit(used, net, settings, progress=bar.update)
    scores = {}
    for name, subset in (("calibration", calib), ("validation", valid)):
        if subset:
            scores[name] = {label: asdict(evaluate(subset, params, net)) for label, params in
                            (("calibrated", result.params), ("sumo_defaults", SUMO_DEFAULTS))}
    gof = scores["calibration"]["calibrated"]
    note = (f"sumo-ai2 calibrate on {data.name}: RMSPE spacing {gof['rmspe_spacing']:.4f} "
            f"(SUMO defaults {scores['calibration']['sumo_defaults']['rmspe_spacing']:.4f}), sigma fixed to 0")
    report = {
        "format": "sumo_ai2/calibration/1",
        "vtype_id": VTYPE_ID,
        "car_follow_model": "KraussPS",
        "fixed": {"sigma": 0.0, "speedFactor": 1.0, "speedDev": 0.0, "emergencyDecel_mps2": 9.0,
                  "apparentDecel": "= decel", "track_speed_mps": TRACK_SPEED_MPS, "step_s": 0.1},
        "parameters": asdict(result.params),
        "sumo_attributes": sumo_attributes(result.params),
        "sumo_defaults": asdict(SUMO_DEFAULTS),
        "bounds": {k: list(v) for k, v in DEFAULT_BOUNDS.items()},
        "objective": "RMSPE of spacing, pooled over pairs: sqrt(mean(((s_sim - s_obs) / s_obs)^2))",
        "goodness_of_fit": scores,
        "pairs": {"total": len(pairs), "calibration": len(calib), "validation": len(valid),
                  "fitted": len(used), "split_frame": split, "min_duration_s": 30.0,
                  "follower_class": "car (NGSIM v_Class 2)"},
        "optimiser": {"method": "scipy.optimize.differential_evolution", "scipy": scipy.__version__,
                      "maxiter": settings.maxiter, "popsize": settings.popsize, "seed": settings.seed,
                      "tol": settings.tol, "x0": "sumo_defaults", "polish": False, "updating": "deferred",
                      "n_evaluations": result.n_evaluations, "fit_objective": result.objective,
                      "message": result.message},
    }
    report.update(provenance(data, started))
    out = args.out or repo_root() / "routes" / "calibration"
    out.mkdir(parents=True, exist_ok=True)
    atomic_write_bytes(out / "car_following.add.xml", vtype_file_text(result.params, note))
    write_json(out / "calibrated.json", report)
    return 0
