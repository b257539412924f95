"""How predictable is the simulated highway? The error floor of any 5 s predictor on the ``capacity`` scenario.

``python networks/highway/noise_floor.py [--seed 7] [--starts 450 480 510 540]`` runs the scenario to each start
time, saves the full simulation state, and continues it three times from that state with different random
streams (Krauss driver noise, lane-change and insertion draws). Two continuations are independent draws from
the future given the *complete* traffic state, so for every vehicle present at the start

    floor RMSE(h) = sqrt(E ||x_a(h) - x_b(h)||^2 / 2)

is the RMSE of the best possible predictor that knows the whole state (conditional mean), at horizon h. It
prints JSON: per start time and horizon (1..5 s) the floor and the constant-velocity RMSE on the same vehicles.
Predictors see far less than the whole state (a 40 m scene, 3 s of history), so this is a lower bound only.

SUMO cannot reload a state whose vehicles come from ``from``/``to`` flows (it fails with "no valid route"), so
the demand is first expanded into explicit routes with ``duarouter`` (same flows, same seed;
``sumo_ai2.sim.branches.expand_routes``).
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
from pathlib import Path

os.environ.setdefault("LIBSUMO_AS_TRACI", "quiet")
import libsumo  # noqa: E402
import numpy as np  # noqa: E402

from sumo_ai2.sim.branches import expand_routes  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
NET = ROOT / "networks" / "highway" / "highway.net.xml"
VTYPES = ROOT / "routes" / "vtypes.add.xml"
CFG = ROOT / "routes" / "capacity.sumocfg"
BRANCHES = 3


def _sumo_bin(name: str) -> str:
    import sumo

    return str(Path(sumo.SUMO_HOME) / "bin" / name)


def _positions(ids) -> dict:
    live = set(libsumo.vehicle.getIDList())
    return {v: np.array(libsumo.vehicle.getPosition(v)) for v in ids if v in live}


def branch(state: Path, ids, steps: int, every: int) -> dict:
    """Continue from ``state``; positions of ``ids`` every ``every`` steps: {(id, k): xy}."""
    libsumo.simulation.loadState(str(state))
    out = {}
    for k in range(1, steps + 1):
        libsumo.simulationStep()
        if k % every == 0:
            for v, p in _positions(ids).items():
                out[(v, k // every)] = p
    return out


def measure(seed: int, starts: list[float], horizon_s: int = 5) -> list[dict]:
    tmp = Path(tempfile.mkdtemp(prefix="noise_floor_"))
    _net, routes, _additional = expand_routes(CFG, tmp, seed)
    libsumo.start([_sumo_bin("sumo"), "-n", str(NET), "-a", str(VTYPES), "-r", str(routes), "--step-length", "0.1",
                   "--seed", str(seed), "--lanechange.duration", "3", "--collision.action", "warn",
                   "--time-to-teleport", "300", "--max-depart-delay", "300", "--no-warnings", "true", "--no-step-log", "true"])
    rows = []
    try:
        for t0 in starts:
            while libsumo.simulation.getTime() < t0 - 1e-6:
                libsumo.simulationStep()
            state = tmp / f"state_{t0:g}.xml"
            libsumo.simulation.saveState(str(state))
            ids = list(libsumo.vehicle.getIDList())
            p0 = _positions(ids)
            v0 = {v: libsumo.vehicle.getSpeed(v) for v in ids}
            psi = {v: np.radians(90.0 - libsumo.vehicle.getAngle(v)) for v in ids}
            runs = [branch(state, ids, 10 * horizon_s, 10) for _ in range(BRANCHES)]
            libsumo.simulation.loadState(str(state))
            for h in range(1, horizon_s + 1):
                both = [v for v in ids if all((v, h) in r for r in runs)]
                d2 = [((runs[i][(v, h)] - runs[j][(v, h)]) ** 2).sum()
                      for v in both for i in range(BRANCHES) for j in range(i + 1, BRANCHES)]
                cv = [((runs[0][(v, h)] - p0[v] - v0[v] * h * np.array([np.cos(psi[v]), np.sin(psi[v])])) ** 2).sum()
                      for v in both]
                rows.append({"start_s": t0, "horizon_s": h, "vehicles": len(both),
                             "floor_rmse_m": float(np.sqrt(np.mean(d2) / 2.0)),
                             "constant_velocity_rmse_m": float(np.sqrt(np.mean(cv)))})
                print(json.dumps(rows[-1]), file=sys.stderr)
    finally:
        libsumo.close()
    return rows


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seed", type=int, default=7)
    ap.add_argument("--starts", type=float, nargs="+", default=[450.0, 480.0, 510.0, 540.0])
    args = ap.parse_args()
    print(json.dumps({"seed": args.seed, "rows": measure(args.seed, args.starts)}, indent=1))


if __name__ == "__main__":
    main()
