"""How real the shipped drivers are: the safety calibration's targets on the held-out (later) NGSIM pairs.

    python benchmarks/bench_calibration.py [--data shipped:ngsim-dev] [--seeds 10]

Replays the validation pairs of ``routes/calibration/safety.json`` (pairs starting at or after its split
frame) with the shipped car population and, as the baseline in the same run, with the trajectory fit
(``routes/calibration/calibrated.json``: one deterministic KraussPS driver), and prints one JSON object: each
one's evaluation record (real against simulated indicators, KS distances) and the targets of the safety
calibration (episode and TET ratios within 0.67-1.5, KS of time gap <= 0.10 and of minimum TTC <= 0.20,
spacing RMSPE at most 1.1 x the trajectory fit's 0.311, no collision), and the same two on the validation
platoons (a recorded leader and 2 simulated followers, where the data chains pairs; short-TTC episodes by
position in the string).
"""

from __future__ import annotations

import argparse
import json
import sys
import time

from sumo_ai2.calibration.cli import data_path
from sumo_ai2.calibration.cli_safety import RMSPE_TODAY, target_checks
from sumo_ai2.calibration.evaluation import evaluate_population, load_population
from sumo_ai2.calibration.platoon_eval import evaluate_platoons
from sumo_ai2.data.pairs import drop_overlapping, read_pairs, split_pairs
from sumo_ai2.data.platoons import extract_platoons
from sumo_ai2.jsonio import jsonable
from sumo_ai2.paths import repo_root
from sumo_ai2.sim.replay import track_network


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", default="shipped:ngsim-dev")
    ap.add_argument("--seeds", type=int, default=10)
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args()
    calib_dir = repo_root() / "routes" / "calibration"
    net = str(track_network(repo_root() / "networks" / "calibration"))
    safety, record = load_population(calib_dir / "safety.json")
    trajectory, _ = load_population(calib_dir / "calibrated.json")
    pairs, _ = drop_overlapping(read_pairs(data_path(args.data)))
    split = int(record["pairs"]["split_frame"])
    _, valid = split_pairs(pairs, split)
    platoons = [p for p in extract_platoons(pairs, 2) if p.first_frame >= split]
    out = {"data": args.data, "split_frame": record["pairs"]["split_frame"], "family": safety.family}
    for name, population in (("safety_population", safety), ("trajectory_fit", trajectory)):
        t0 = time.perf_counter()
        ev = evaluate_population(population, valid, net, args.seeds, args.seed)
        ev.pop("cdf")
        chains = evaluate_platoons(population, platoons, 2, net, args.seeds, args.seed)
        by_position = [{side: {k: b[side][k] for k in ("ttc3_episodes_per_veh_h", "tet3_s_per_veh_h", "collisions")}
                        for side in ("real", "simulated")} | {"position": b["position"]}
                       for b in chains.get("by_position", [])]
        out[name] = {"evaluation": ev, "targets": target_checks(ev, RMSPE_TODAY),
                     "platoons": {"platoons": chains["platoons"], "ks": chains.get("ks"), "by_position": by_position},
                     "wall_s": round(time.perf_counter() - t0, 2)}
    out["targets_met"] = all(t["met"] for t in out["safety_population"]["targets"].values())
    json.dump(jsonable(out), sys.stdout, indent=2)
    print()
    return 0


if __name__ == "__main__":
    sys.exit(main())
