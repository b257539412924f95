"""Evaluation of a calibration on recorded pairs: real against simulated safety indicators.

The record of an evaluation (``sumo-ai2 calibrate --evaluate``; also every subset of a safety calibration's
record) has this schema::

    {"pairs": int, "vehicle_hours": float, "seeds": int, "real": IND, "simulated": IND,
     "ks": {"time_gap_s": float, "min_ttc_s": float, "ttc_s": float}}

with ``IND`` as :func:`~sumo_ai2.calibration.indicators.indicators` (``rmspe_spacing`` on the simulated side
only), the simulated side pooled over ``seeds`` replicates, ``vehicle_hours`` the real followers'. ``cdf`` adds
21 quantiles (0, 5, ..., 100 %) of the time gap and of the minimum TTC per pair of both sides, for the report's
calibration card.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from sumo_ai2.calibration.indicators import Samples, indicators, ks_distances, quantile, samples
from sumo_ai2.calibration.population import FAMILIES, draw_drivers
from sumo_ai2.calibration.safety import GUARD_RATIO, objective, objective_terms, reference, replay_population
from sumo_ai2.calibration.traces import simulated_traces
from sumo_ai2.calibration.trajectory import CarFollowingParams
from sumo_ai2.clock import DT_S
from sumo_ai2.data.pairs import Pair
from sumo_ai2.errors import UserError
from sumo_ai2.sim.replay import Driver, simulate

TRAJECTORY_FORMAT = "sumo_ai2/calibration/1"
"""``format`` of a trajectory calibration record (``calibrated.json``)."""
SAFETY_FORMAT = "sumo_ai2/safety-calibration/1"
"""``format`` of a safety calibration record (``safety.json``)."""
CDF_LEVELS = np.linspace(0.0, 1.0, 21)
"""Quantile levels of the ``cdf`` block."""


@dataclass(frozen=True)
class Population:
    """What a calibration record ships: a family and its hyperparameters, or one trajectory-fit driver.

    Attributes:
        family: a key of :data:`~sumo_ai2.calibration.population.FAMILIES`, or ``"trajectory"``.
        hyper: the family's hyperparameters, or the fields of :class:`CarFollowingParams`.
    """

    family: str
    hyper: dict

    @property
    def replicates(self) -> bool:
        """Whether replays differ by replicate (a drawn population); the trajectory fit is one driver."""
        return self.family != "trajectory"

    def drivers(self, n: int, rng: np.random.Generator) -> list[Driver]:
        """``n`` drivers of the population (the trajectory fit's one driver ``n`` times)."""
        if not self.replicates:
            return [CarFollowingParams(**self.hyper).driver()] * n
        return draw_drivers(FAMILIES[self.family], self.hyper, n, rng)

    def replay(self, pairs: Sequence[Pair], net: str, seeds: int, seed: int) -> tuple[dict, Samples]:
        """Pooled simulated indicators and samples of ``pairs`` (one replicate for the deterministic fit)."""
        if self.family == "trajectory":
            driver = CarFollowingParams(**self.hyper).driver()
            traces = simulated_traces(pairs, simulate([(p, driver) for p in pairs], net))
            return indicators(traces), samples(traces)
        return replay_population(self.family, self.hyper, pairs, net, seeds, seed)


def load_population(path: Path) -> tuple[Population, dict]:
    """The population of a calibration record and the record itself.

    Raises:
        UserError: unreadable file, not JSON, or a format other than the two calibration formats.
    """
    try:
        doc = json.loads(Path(path).read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise UserError(f"{path}: cannot read a calibration record ({exc})") from None
    fmt = doc.get("format") if isinstance(doc, dict) else None
    try:
        if fmt == TRAJECTORY_FORMAT:
            hyper = {k: float(v) for k, v in doc["parameters"].items()}
            CarFollowingParams(**hyper)
            return Population("trajectory", hyper), doc
        if fmt == SAFETY_FORMAT:
            family, hyper = doc["family"], {k: float(v) for k, v in doc["hyperparameters"].items()}
            if family not in FAMILIES or set(hyper) != set(FAMILIES[family].bounds):
                raise KeyError("family")
            return Population(family, hyper), doc
    except (KeyError, TypeError, ValueError) as exc:
        raise UserError(f"{path}: field {exc} is missing or malformed in a {fmt} record") from None
    raise UserError(f"{path}: field 'format' is {fmt!r}, not {TRAJECTORY_FORMAT!r} or {SAFETY_FORMAT!r}")


def _cdf(values: np.ndarray) -> list[float] | None:
    if values.size == 0:
        return None
    return [round(quantile(values, q), 4) for q in CDF_LEVELS]


def evaluate_population(population: Population, pairs: Sequence[Pair], net: str, seeds: int, seed: int,
                        rmspe_reference: float | None = None, guard_ratio: float = GUARD_RATIO) -> dict:
    """The evaluation record (module docstring) of ``population`` on ``pairs``.

    With ``rmspe_reference`` (the trajectory fit's spacing RMSPE on the same pairs) the record also holds the
    safety objective of the replay (``objective``, ``terms``: :func:`~sumo_ai2.calibration.safety.objective`).
    """
    ref = reference(pairs, rmspe_reference or 1.0, guard_ratio)
    sim, sim_samples = population.replay(pairs, net, seeds, seed)
    doc = {
        "pairs": len(pairs),
        "vehicle_hours": sum(p.n_frames for p in pairs) * DT_S / 3600.0,
        "seeds": 1 if population.family == "trajectory" else seeds,
        "real": ref.indicators,
        "simulated": sim,
        "ks": ks_distances(ref.samples, sim_samples),
        "cdf": {"levels": [round(float(v), 2) for v in CDF_LEVELS],
                "time_gap_s": {"real": _cdf(ref.samples.time_gap_s), "simulated": _cdf(sim_samples.time_gap_s)},
                "min_ttc_s": {"real": _cdf(ref.samples.min_ttc_s), "simulated": _cdf(sim_samples.min_ttc_s)}},
    }
    if rmspe_reference is not None:
        terms = objective_terms(ref, sim, sim_samples, doc["seeds"])
        doc.update(objective=objective(terms), terms=terms)
    return doc
