"""Evaluation of a calibration on recorded platoons: string effects, real against simulated.

Each platoon (:mod:`sumo_ai2.data.platoons`: a recorded leader and ``k`` cars behind it) is replayed with the
leader by its record and all ``k`` followers drawn from the population and simulated, each behind the simulated
car ahead (:func:`~sumo_ai2.sim.replay.simulate_platoons`), ``seeds`` times. The record::

    {"platoons": int, "followers": int, "vehicle_hours": float, "seeds": int,
     "real": IND, "simulated": IND, "ks": {...},
     "by_position": [{"position": i, "real": IND, "simulated": IND}, ...]}

uses the indicators of the pair evaluation (:mod:`~sumo_ai2.calibration.evaluation`; ``vehicle_hours`` are the
real followers' of all positions). ``by_position`` is the string effect: follower 1 reacts to the recorded
leader, follower ``k`` to ``k - 1`` simulated drivers' reactions; a population whose short-TTC episodes grow
(or fade) down the string as the recorded ones do has the string effect in. With no platoon in the data the
record is ``{"platoons": 0, "followers": k, "verdict": "..."}``.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from sumo_ai2.calibration.evaluation import Population
from sumo_ai2.calibration.indicators import indicators, ks_distances, samples
from sumo_ai2.calibration.traces import platoon_traces
from sumo_ai2.clock import DT_S
from sumo_ai2.data.platoons import Platoon
from sumo_ai2.sim.replay import simulate_platoons

PLATOON_STREAM = 7
"""Third key of the drivers' random stream ``default_rng([seed, replicate, PLATOON_STREAM])``, so that a platoon
replay's drivers are not the pair replay's of the same seed and replicate."""


def evaluate_platoons(population: Population, platoons: Sequence[Platoon], followers: int, net: str, seeds: int,
                      seed: int) -> dict:
    """The platoon evaluation record (module docstring) of ``population`` on ``platoons`` of ``followers``."""
    if not platoons:
        return {"platoons": 0, "followers": followers,
                "verdict": f"the data has no chain of {followers} cars following one leader for 30 s"}
    n, reps = len(platoons), seeds if population.replicates else 1
    jobs = []
    for r in range(reps):
        drivers = population.drivers(n * followers, np.random.default_rng([seed, r, PLATOON_STREAM]))
        jobs.extend((p, drivers[i * followers:(i + 1) * followers]) for i, p in enumerate(platoons))
    replays = simulate_platoons(jobs, net, seed=seed)
    real = [platoon_traces(p) for p in platoons]
    sim = [platoon_traces(platoons[i % n], replay) for i, replay in enumerate(replays)]

    def flat(traces, position=None):
        return [t for per in traces for i, t in enumerate(per, start=1) if position in (None, i)]

    return {
        "platoons": n, "followers": followers,
        "vehicle_hours": sum(p.n_frames for p in platoons) * followers * DT_S / 3600.0, "seeds": reps,
        "real": indicators(flat(real)), "simulated": indicators(flat(sim)),
        "ks": ks_distances(samples(flat(real)), samples(flat(sim))),
        "by_position": [{"position": i, "real": indicators(flat(real, i)), "simulated": indicators(flat(sim, i))}
                        for i in range(1, followers + 1)],
    }
