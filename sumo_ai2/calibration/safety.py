"""Safety calibration: fit a driver population so that its replayed followers conflict like the real ones.

Stimulus-matched (Essa & Sayed 2015, in the spirit of their second step): every recorded pair is replayed with
its recorded leader and a simulated follower drawn from the candidate population
(:func:`~sumo_ai2.calibration.population.draw_drivers`), for ``seeds`` replicates (new drivers and a new SUMO
seed each); the replicates are pooled and their indicators (:mod:`~sumo_ai2.calibration.indicators`) compared
with the real followers' on the same pairs.

The objective (minimised; every term is 0 for a perfect match) and its weights:

    J = 1.0 KS(time gap per frame) + 1.0 KS(minimum TTC per pair) + 0.5 KS(TTC per frame)
      + 1.0 |ln((E_sim + 1) / (E_real + 1))| + 0.5 |ln((TET_sim + 1) / (TET_real + 1))|
      + 0.25 |ln((D_sim + 10) / (D_real + 10))|
      + 5.0 max(0, RMSPE_sim / RMSPE_ref - 1.2) + 2.0 collisions per replicate

with E the TTC <= 3 s episodes per vehicle-hour, TET the seconds exposed per vehicle-hour, D the frames with
DRAC > 3 m/s^2 per vehicle-hour (+1 keeps the logs finite; +10 for D, a rare count that real car following
here never reaches: ten frames, one second of hard closing per vehicle-hour, is noise, not a miss), RMSPE the
spacing error of the simulated followers against the recorded ones and RMSPE_ref that of the deterministic
trajectory fit on the same pairs. A drawn driver is not the recorded one, so a population reproduces each
pair's spacing less closely than a fit to the mean; the guard lets it be 20 % worse before it costs (on the
dev data's later pairs the trajectory fit has 0.290, and 1.2 x 0.290 = 0.348 is the target's 1.1 x 0.311 =
0.342 within 2 %). Collisions cost most: the target is none.
The KS terms carry the distributions (the issue's targets are on them); the rate terms carry the counts a
safety study reports; TTC per frame has half weight because its frames are also counted by TET.

The search is Optuna's TPE sampler (seeded), one study per family, its trials stored in a journal file beside
the record so that an interrupted calibration resumes where it stopped; each trial's replay is one Dask task
(:func:`evaluate_task`) on a local cluster or a running scheduler. A trial whose worker dies is run again by
Dask; trials left running by a killed calibration are marked failed on resume and their candidates asked again.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from sumo_ai2.calibration.indicators import Samples, indicators, ks_distances, samples
from sumo_ai2.calibration.population import FAMILIES, draw_drivers
from sumo_ai2.calibration.traces import recorded_trace, simulated_traces
from sumo_ai2.data.pairs import Pair
from sumo_ai2.sim.replay import simulate

WEIGHTS: dict[str, float] = {
    "ks_time_gap": 1.0, "ks_min_ttc": 1.0, "ks_ttc": 0.5, "episodes": 1.0, "tet": 0.5, "drac": 0.25,
    "spacing_guard": 5.0, "collisions": 2.0,
}
"""Weights of the objective's terms (see the module docstring)."""
GUARD_RATIO = 1.2
"""Spacing RMSPE relative to the trajectory fit's from which the guard term costs (``--guard-ratio``). The
search's trials show what it trades (:mod:`~sumo_ai2.calibration.trade_off`): on the dev data the KS distance of
time gaps falls to 0.07 only at 1.54x the trajectory fit's RMSPE (idm+driverstate), and is 0.24-0.27 at 1.2x."""


@dataclass(frozen=True)
class Reference:
    """What every candidate is compared with: the real side of the same pairs.

    Attributes:
        indicators: the real followers' indicator record.
        samples: their pooled samples (for the KS distances).
        rmspe_reference: spacing RMSPE of the trajectory fit on these pairs [-].
        guard_ratio: RMSPE relative to ``rmspe_reference`` from which the guard term costs [-].
    """

    indicators: dict
    samples: Samples
    rmspe_reference: float
    guard_ratio: float = GUARD_RATIO


def reference(pairs: Sequence[Pair], rmspe_reference: float, guard_ratio: float = GUARD_RATIO) -> Reference:
    """The real side of ``pairs``; recorded collisions are 0 by definition (NGSIM records none)."""
    traces = [recorded_trace(p) for p in pairs]
    ind = indicators(traces)
    ind["collisions"] = 0
    return Reference(ind, samples(traces), rmspe_reference, guard_ratio)


def replay_population(family: str, hyper: Mapping[str, float], pairs: Sequence[Pair], net: str, seeds: int,
                      seed: int) -> tuple[dict, Samples]:
    """Replay ``pairs`` ``seeds`` times with drivers of the population: (pooled indicators, pooled samples).

    Replicate ``r`` draws its drivers with ``numpy.random.default_rng([seed, r])``; all replicates run in one
    :func:`~sumo_ai2.sim.replay.simulate` call with SUMO seed ``seed``.
    """
    fam = FAMILIES[family]
    jobs = []
    for r in range(seeds):
        drivers = draw_drivers(fam, hyper, len(pairs), np.random.default_rng([seed, r]))
        jobs.extend(zip(pairs, drivers))
    traces = simulated_traces(pairs, simulate(jobs, net, seed=seed))
    return indicators(traces), samples(traces)


def _log_ratio(sim: float | None, real: float | None, smooth: float = 1.0) -> float:
    return abs(math.log((sim or 0.0) + smooth) - math.log((real or 0.0) + smooth))


def objective_terms(ref: Reference, sim: dict, sim_samples: Samples, seeds: int) -> dict[str, float]:
    """The objective's unweighted terms (keys of :data:`WEIGHTS`) of one candidate."""
    k = ks_distances(ref.samples, sim_samples)
    return {
        "ks_time_gap": 1.0 if k["time_gap_s"] is None else k["time_gap_s"],
        "ks_min_ttc": 1.0 if k["min_ttc_s"] is None else k["min_ttc_s"],
        "ks_ttc": 1.0 if k["ttc_s"] is None else k["ttc_s"],
        "episodes": _log_ratio(sim["ttc3_episodes_per_veh_h"], ref.indicators["ttc3_episodes_per_veh_h"]),
        "tet": _log_ratio(sim["tet3_s_per_veh_h"], ref.indicators["tet3_s_per_veh_h"]),
        "drac": _log_ratio(sim["drac_gt_3_frames_per_veh_h"], ref.indicators["drac_gt_3_frames_per_veh_h"], 10.0),
        "spacing_guard": max(0.0, sim["rmspe_spacing"] / ref.rmspe_reference - ref.guard_ratio),
        "collisions": sim["collisions"] / seeds,
    }


def objective(terms: Mapping[str, float]) -> float:
    """The weighted sum of :func:`objective_terms`."""
    return float(sum(WEIGHTS[k] * v for k, v in terms.items()))


def evaluate_task(family: str, hyper: dict, pairs: Sequence[Pair], net: str, ref: Reference, seeds: int,
                  seed: int) -> dict:
    """One trial, as a Dask task: ``{"objective", "terms", "indicators", "ks"}`` of the candidate."""
    sim, sim_samples = replay_population(family, hyper, pairs, net, seeds, seed)
    terms = objective_terms(ref, sim, sim_samples, seeds)
    return {"objective": objective(terms), "terms": terms, "indicators": sim,
            "ks": ks_distances(ref.samples, sim_samples)}
