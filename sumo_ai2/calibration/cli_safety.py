"""The safety target and the evaluation of ``sumo-ai2 calibrate`` (see :mod:`sumo_ai2.calibration.cli`)."""

from __future__ import annotations

import argparse
from dataclasses import dataclass
from pathlib import Path

from tqdm import tqdm

from sumo_ai2.calibration.evaluation import SAFETY_FORMAT, Population, evaluate_population, load_population
from sumo_ai2.calibration.population import FAMILIES
from sumo_ai2.calibration.safety import WEIGHTS, reference
from sumo_ai2.calibration.trade_off import front
from sumo_ai2.errors import UserError
from sumo_ai2.jsonio import write_json
from sumo_ai2.paths import repo_root

TARGETS = {"episodes_ratio": (0.67, 1.5), "tet_ratio": (0.67, 1.5), "ks_time_gap_max": 0.10,
           "ks_min_ttc_max": 0.20, "rmspe_vs_trajectory_max": 1.10}
"""The issue's targets on the validation pairs."""
RMSPE_TODAY = 0.311
"""Validation spacing RMSPE of the trajectory fit (routes/calibration/calibrated.json) the guard target uses."""


RECORD = "routes/calibration/safety.json"
"""Where the shipped record lives (repository-relative; each drawn vType names it)."""
CHOICE = ("among the families whose best search trial has no collision on the network check, the one with the "
          "lowest objective on the validation (later) pairs ({seeds} replicates); without such a family, the "
          "fewest colliding pairs, then the objective")


def _relative(path: Path) -> str:
    """``path`` relative to the repository when inside it (records are read on other machines)."""
    try:
        return Path(path).resolve().relative_to(repo_root().resolve()).as_posix()
    except ValueError:
        return str(path)


def choose(results: dict) -> str:
    """The family :data:`CHOICE` describes."""
    return min(results, key=lambda f: (results[f]["network_check"]["colliding_pairs"],
                                       results[f]["objective_validation"]))


def _families(spec: str) -> list[str]:
    names = [n.strip() for n in spec.split(",") if n.strip()]
    unknown = [n for n in names if n not in FAMILIES]
    if not names or unknown:
        raise UserError(f"--families {spec}: unknown {unknown or 'empty'}; choose from {', '.join(FAMILIES)}")
    return names


def _split(pairs, data: Path, split: int):
    from sumo_ai2.data.pairs import drop_overlapping, split_pairs

    kept, dropped = drop_overlapping(pairs)
    calib, valid = split_pairs(kept, split)
    if not calib or not valid:
        raise UserError(f"{data}: --split-frame {split} leaves {len(calib)} calibration and {len(valid)} "
                        "validation pairs; both need at least one")
    return kept, dropped, calib, valid


def _trajectory_rmspe(subsets, net: Path) -> tuple[list[float], dict]:
    """RMSPE of the shipped trajectory fit on each of ``subsets`` (the guard's references) and its parameters."""
    from sumo_ai2.calibration.trajectory import CarFollowingParams, evaluate

    record = repo_root() / "routes" / "calibration" / "calibrated.json"
    population, _ = load_population(record)
    params = CarFollowingParams(**population.hyper)
    return [evaluate(pairs, params, net).rmspe_spacing for pairs in subsets], population.hyper


def platoon_evaluations(population: Population, pairs, split: int | None, args: argparse.Namespace, net: Path,
                        subsets: tuple[str, ...]) -> dict:
    """:func:`~sumo_ai2.calibration.platoon_eval.evaluate_platoons` of each named subset (``all``,
    ``calibration``, ``validation``: platoons split by their first frame, as pairs are) of ``pairs``'s chains."""
    from sumo_ai2.calibration.platoon_eval import evaluate_platoons
    from sumo_ai2.data.pairs import split_pairs
    from sumo_ai2.data.platoons import extract_platoons

    k = args.platoon_followers
    platoons = extract_platoons(pairs, k)
    chosen = {"all": platoons}
    if split is not None:
        chosen["calibration"], chosen["validation"] = split_pairs(platoons, split)  # by first frame, as pairs
    return {name: evaluate_platoons(population, chosen[name], k, str(net), args.validation_seeds, args.seed + 1)
            for name in subsets}


def target_checks(evaluation: dict, rmspe_reference: float) -> dict:
    """Each target of :data:`TARGETS` on an evaluation record: the value and whether it is met."""
    real, sim, ks = evaluation["real"], evaluation["simulated"], evaluation["ks"]

    def ratio(key):
        return sim[key] / real[key] if real[key] else None

    ep, tet = ratio("ttc3_episodes_per_veh_h"), ratio("tet3_s_per_veh_h")
    rm = sim["rmspe_spacing"] / rmspe_reference
    lo, hi = TARGETS["episodes_ratio"]
    return {
        "episodes_ratio": {"value": ep, "met": ep is not None and lo <= ep <= hi},
        "tet_ratio": {"value": tet, "met": tet is not None and lo <= tet <= hi},
        "ks_time_gap": {"value": ks["time_gap_s"], "met": ks["time_gap_s"] <= TARGETS["ks_time_gap_max"]},
        "ks_min_ttc": {"value": ks["min_ttc_s"], "met": ks["min_ttc_s"] <= TARGETS["ks_min_ttc_max"]},
        "rmspe_vs_trajectory": {"value": rm, "reference": rmspe_reference,
                                "met": rm <= TARGETS["rmspe_vs_trajectory_max"]},
        "collisions": {"value": sim["collisions"], "met": sim["collisions"] <= real["collisions"]},
    }


@dataclass(frozen=True)
class _Pairs:
    """The pairs of a safety calibration: kept (no overlap), dropped, split by time, and the guard references."""

    all: list
    kept: list
    dropped: list
    calib: list
    valid: list
    split: int
    rmspe_calib: float
    rmspe_valid: float


def _search(args: argparse.Namespace, client, families: list[str], sets: _Pairs, net: Path, ref, out: Path) -> dict:
    """Each family's Optuna study (resumable journal in ``out``): its best trial and its trade-off front."""
    from sumo_ai2.calibration.search import completed, search_family

    results = {}
    with tqdm(total=args.trials * len(families), desc="calibrate safety (trials)", unit="trial") as bar:
        for family in families:
            bar.set_postfix_str(family)
            study = search_family(client, family, sets.calib, str(net), ref, trials=args.trials, seeds=args.seeds,
                                  seed=args.seed, journal=out / "safety.journal", progress=bar.update)
            best = min(completed(study), key=lambda t: t.value)
            results[family] = {"trials": len(completed(study)), "best_trial": best.number,
                               "objective_calibration_search": best.value, "hyperparameters": dict(best.params),
                               "trade_off": front(completed(study), ref.indicators["ttc3_episodes_per_veh_h"],
                                                  sets.rmspe_calib)}
    return results


def _evaluate_families(args: argparse.Namespace, client, results: dict, sets: _Pairs, net: Path) -> None:
    """Each family's best: replayed on both sets (``validation_seeds`` replicates) and driven through the
    network check (in parallel on the cluster); added to ``results``."""
    from sumo_ai2.calibration.ship import population_element, shipped_text
    from sumo_ai2.sim.collision_check import network_collisions

    vtypes = repo_root() / "routes" / "vtypes.add.xml"
    checks = {family: client.submit(network_collisions, args.network_check, shipped_text(
        vtypes, population_element(family, res["hyperparameters"], args.vtypes, args.seed, RECORD)),
        args.network_check_s, args.seed, pure=False) for family, res in results.items()}
    for family, res in tqdm(results.items(), desc="evaluate families (held-out pairs)", unit="family"):
        population = Population(family, res["hyperparameters"])
        for name, subset, rm in (("calibration", sets.calib, sets.rmspe_calib),
                                 ("validation", sets.valid, sets.rmspe_valid)):
            res[name] = evaluate_population(population, subset, str(net), args.validation_seeds, args.seed + 1, rm,
                                            args.guard_ratio)
            res[f"objective_{name}"] = res[name]["objective"]
        res["network_check"] = checks[family].result()
        res["network_check"]["sumocfg"] = _relative(args.network_check)


def _record(args: argparse.Namespace, results: dict, sets: _Pairs, net: Path, trajectory_params: dict) -> dict:
    """The safety record (without its provenance) of the chosen family (:data:`CHOICE`)."""
    chosen = choose(results)
    hyper = results[chosen]["hyperparameters"]
    population = Population(chosen, hyper)
    rm_all = (sets.rmspe_calib * len(sets.calib) + sets.rmspe_valid * len(sets.valid)) / len(sets.kept)
    everything = evaluate_population(population, sets.kept, str(net), args.validation_seeds, args.seed + 1, rm_all,
                                     args.guard_ratio)
    k = args.platoon_followers
    chains = {"platoons": platoon_evaluations(population, sets.kept, sets.split, args, net,
                                              ("validation", "all"))} if k else {}
    return {
        "format": SAFETY_FORMAT, "family": chosen, "car_follow_model": FAMILIES[chosen].car_follow_model,
        "hyperparameters": hyper,
        "population": {"vtypes": args.vtypes, "seed": args.seed, "vtype_distribution": "car",
                       "file": "car_population.add.xml"},
        "choice": CHOICE.format(seeds=args.validation_seeds),
        "objective": {"weights": WEIGHTS, "guard_ratio": args.guard_ratio,
                      "rmspe_reference": {"calibration": sets.rmspe_calib, "validation": sets.rmspe_valid},
                      "trajectory_fit": trajectory_params, "definition": "see sumo_ai2/calibration/safety.py"},
        "families": results,
        "evaluation": {"calibration": results[chosen]["calibration"], "validation": results[chosen]["validation"],
                       "all": everything, **chains},
        "targets": target_checks(results[chosen]["validation"], RMSPE_TODAY),
        "pairs": {"total": len(sets.all), "dropped_overlapping": len(sets.dropped), "calibration": len(sets.calib),
                  "validation": len(sets.valid), "split_frame": sets.split, "min_duration_s": 30.0,
                  "follower_class": "car (NGSIM v_Class 2)",
                  "platoons": (f"chains of a recorded leader and {k} simulated followers, evaluated, not fitted "
                               "(evaluation.platoons)" if k else "not replayed (pairs only)")},
        "optimiser": {"method": "optuna TPESampler (multivariate)", "optuna": _optuna_version(),
                      "trials_per_family": args.trials, "seeds_per_trial": args.seeds,
                      "validation_seeds": args.validation_seeds, "seed": args.seed,
                      "common_random_numbers": True, "journal": "safety.journal"},
    }


def run_safety(args: argparse.Namespace, data: Path, pairs, net: Path, started: float) -> int:
    from sumo_ai2.atomic import atomic_write_bytes
    from sumo_ai2.calibration.cli import SPLIT_FRAMES, provenance
    from sumo_ai2.calibration.ship import population_element, population_file_text, ship
    from sumo_ai2.cluster import dask_client

    families = _families(args.families)
    split = args.split_frame if args.split_frame is not None else SPLIT_FRAMES["safety"]
    kept, dropped, calib, valid = _split(pairs, data, split)
    out = args.out or repo_root() / "routes" / "calibration"
    out.mkdir(parents=True, exist_ok=True)
    (rmspe_calib, rmspe_valid), trajectory_params = _trajectory_rmspe((calib, valid), net)
    sets = _Pairs(list(pairs), kept, dropped, calib, valid, split, rmspe_calib, rmspe_valid)
    ref = reference(calib, rmspe_calib, args.guard_ratio)
    with dask_client(args.workers, args.scheduler) as client:
        results = _search(args, client, families, sets, net, ref, out)
        _evaluate_families(args, client, results, sets, net)
    record = _record(args, results, sets, net, trajectory_params)
    record.update(provenance(data, started))
    chosen = record["family"]
    dist = population_element(chosen, record["hyperparameters"], args.vtypes, args.seed, RECORD)
    note = (f"sumo-ai2 calibrate, target safety, on {data.name}: family {chosen}, {args.vtypes} drivers drawn "
            f"with seed {args.seed}; record: safety.json")
    atomic_write_bytes(out / "car_population.add.xml", population_file_text(dist, note))
    write_json(out / "safety.json", record)
    if args.ship:
        ship(repo_root() / "routes" / "vtypes.add.xml", dist)
    return 0


def _optuna_version() -> str:
    import importlib.metadata

    return importlib.metadata.version("optuna")


def run_evaluate(args: argparse.Namespace, data: Path, pairs, net: Path, started: float) -> int:
    from sumo_ai2.data.pairs import drop_overlapping, split_pairs

    if args.out is None:
        raise UserError("--evaluate needs --out FILE.json")
    population, record = load_population(args.evaluate)
    chains, _ = drop_overlapping(pairs)
    kept = chains
    split = record.get("pairs", {}).get("split_frame")
    if args.split != "all":
        if split is None:
            raise UserError(f"{args.evaluate}: no pairs.split_frame in the record; use --split all")
        kept = split_pairs(kept, int(split))[0 if args.split == "calibration" else 1]
        if not kept:
            raise UserError(f"{data}: no {args.split} pair by the record's split frame {split}")
    doc = evaluate_population(population, kept, str(net), args.validation_seeds, args.seed + 1)
    if args.platoon_followers:
        doc["platoons"] = platoon_evaluations(population, chains, None if split is None else int(split), args,
                                              net, (args.split,))[args.split]
    doc["calibration"] = {"file": str(args.evaluate), "format": record["format"], "family": population.family}
    write_json(args.out, doc)
    return 0
