"""Trajectory calibration (``--target trajectory``): one deterministic KraussPS driver fitted to the recorded
spacing of NGSIM car-following pairs.

Goodness of fit over the pooled frames k of all pairs, with spacing ``s = x_leader_front - x_follower_front``
(NGSIM's ``Space_Headway``) and ``N`` samples (RMSPE as in Punzo, Ciuffo & Montanino 2012)::

    RMSPE_s = sqrt( 1/N * sum_k ((s_sim[k] - s_obs[k]) / s_obs[k])^2 )
    RMSE_s  = sqrt( 1/N * sum_k (s_sim[k] - s_obs[k])^2 )          [m]
    RMSE_v  = sqrt( 1/N * sum_k (v_sim[k] - v_obs[k])^2 )          [m/s]

The objective is ``RMSPE_s``; it is minimised with :func:`scipy.optimize.differential_evolution` over accel,
decel, tau and minGap (bounded). ``sigma`` is fixed to 0 so every evaluation is deterministic; the model is
``KraussPS`` (gradient-aware; on the flat track it equals Krauss). It reproduces the mean spacing and none of
its spread: the population of :mod:`sumo_ai2.calibration.safety` is the one that conflicts like real drivers.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, fields

import numpy as np
from lxml import etree
from scipy.optimize import differential_evolution

from sumo_ai2.data.pairs import Pair
from sumo_ai2.sim.replay import Driver, Replay, simulate

VTYPE_ID = "car_calibrated"
"""Id of the calibrated vType in ``car_following.add.xml``."""


@dataclass(frozen=True)
class CarFollowingParams:
    """Parameters of SUMO's Krauss/KraussPS model that the calibration fits (sigma is always 0).

    Attributes:
        accel_mps2: maximum acceleration ``accel`` [m/s^2].
        decel_mps2: comfortable deceleration ``decel`` (also ``apparentDecel``) [m/s^2].
        tau_s: desired time headway ``tau`` [s].
        min_gap_m: standstill gap ``minGap`` [m].
    """

    accel_mps2: float = 2.6
    decel_mps2: float = 4.5
    tau_s: float = 1.0
    min_gap_m: float = 2.5

    def as_array(self) -> np.ndarray:
        """The parameters in field order, shape ``(4,)``."""
        return np.array([getattr(self, f.name) for f in fields(self)], dtype=np.float64)

    @classmethod
    def from_array(cls, values: Sequence[float]) -> CarFollowingParams:
        """Inverse of :meth:`as_array`."""
        return cls(*(float(v) for v in values))

    def driver(self) -> Driver:
        """The KraussPS driver, sigma 0, emergencyDecel 9, apparentDecel = decel."""
        return Driver.of({
            "carFollowModel": "KraussPS", "accel": self.accel_mps2, "decel": self.decel_mps2,
            "apparentDecel": self.decel_mps2, "emergencyDecel": "9.0", "tau": self.tau_s,
            "minGap": self.min_gap_m, "sigma": "0",
        })


SUMO_DEFAULTS = CarFollowingParams()
"""SUMO's passenger-car Krauss defaults (accel 2.6, decel 4.5, tau 1.0, minGap 2.5), compared with sigma 0."""

DEFAULT_BOUNDS: dict[str, tuple[float, float]] = {
    "accel_mps2": (0.5, 4.0), "decel_mps2": (1.0, 6.0), "tau_s": (0.3, 3.0), "min_gap_m": (0.5, 5.0),
}
"""Search box of the calibration: field of :class:`CarFollowingParams` -> ``(low, high)``; emergencyDecel stays 9."""


@dataclass(frozen=True)
class GoodnessOfFit:
    """Pooled errors of simulated followers against the record (see the module docstring).

    Attributes:
        rmspe_spacing: RMSPE of spacing [-] (0.1 = 10 %).
        rmse_spacing_m: RMSE of spacing [m].
        rmse_speed_mps: RMSE of follower speed [m/s].
        n_pairs: pairs pooled.
        n_samples: frames pooled.
        n_collisions: pairs whose simulated follower collided with its leader.
    """

    rmspe_spacing: float
    rmse_spacing_m: float
    rmse_speed_mps: float
    n_pairs: int
    n_samples: int
    n_collisions: int


def rmspe(simulated: np.ndarray, observed: np.ndarray) -> float:
    """Root mean square percentage error ``sqrt(mean(((sim - obs) / obs)^2))`` over all elements (any shape)."""
    return float(np.sqrt(np.mean(((simulated - observed) / observed) ** 2)))


def goodness_of_fit(pairs: Sequence[Pair], replays: Sequence[Replay]) -> GoodnessOfFit:
    """Pool the frames of all pairs and compute :class:`GoodnessOfFit`."""
    s_obs = np.concatenate([p.spacing_m for p in pairs])
    s_sim = np.concatenate([r.spacing_m for r in replays])
    v_obs = np.concatenate([p.follower_speed_mps for p in pairs])
    v_sim = np.concatenate([r.follower_speed_mps for r in replays])
    return GoodnessOfFit(
        rmspe_spacing=rmspe(s_sim, s_obs),
        rmse_spacing_m=float(np.sqrt(np.mean((s_sim - s_obs) ** 2))),
        rmse_speed_mps=float(np.sqrt(np.mean((v_sim - v_obs) ** 2))),
        n_pairs=len(pairs), n_samples=int(s_obs.size), n_collisions=sum(r.collided for r in replays),
    )


def evaluate(pairs: Sequence[Pair], params: CarFollowingParams, net: str | os.PathLike) -> GoodnessOfFit:
    """Simulate every pair with ``params`` and return the pooled goodness of fit."""
    driver = params.driver()
    return goodness_of_fit(pairs, simulate([(p, driver) for p in pairs], net))


@dataclass(frozen=True)
class FitSettings:
    """Settings of the differential-evolution fit.

    Attributes:
        maxiter: generations after the initial population.
        popsize: population multiplier (``popsize * 4`` candidates per generation).
        seed: seed of the optimiser and of the pair subsample.
        tol: relative convergence tolerance of the population's objective spread.
        bounds: parameter name -> ``(low, high)`` (fields of :class:`CarFollowingParams`).
    """

    maxiter: int = 25
    popsize: int = 6
    seed: int = 0
    tol: float = 0.001
    bounds: dict[str, tuple[float, float]] = field(default_factory=lambda: dict(DEFAULT_BOUNDS))


@dataclass(frozen=True)
class FitResult:
    """Outcome of :func:`fit`.

    Attributes:
        params: best parameters found.
        objective: their RMSPE of spacing on the fitted pairs [-].
        n_evaluations: parameter sets simulated.
        message: the optimiser's stop message.
    """

    params: CarFollowingParams
    objective: float
    n_evaluations: int
    message: str


def fit(pairs: Sequence[Pair], net: str | os.PathLike, settings: FitSettings = FitSettings(),
        progress: Callable[[int], None] | None = None) -> FitResult:
    """Minimise the pooled RMSPE of spacing over ``pairs`` with bounded differential evolution.

    SUMO's defaults seed the initial population (``x0``), the whole population is simulated together
    (``vectorized``, ``updating="deferred"``) and there is no gradient polish (the objective is not smooth).
    """
    names = [f.name for f in fields(CarFollowingParams)]
    bounds = [settings.bounds[n] for n in names]

    evaluated = [0]

    def objective(x: np.ndarray) -> np.ndarray:  # x: (4, S) -> (S,)
        candidates = [CarFollowingParams.from_array(col) for col in np.atleast_2d(x.T)]
        evaluated[0] += len(candidates)
        replays = simulate([(p, c.driver()) for c in candidates for p in pairs], net, progress=progress)
        n = len(pairs)
        return np.array([goodness_of_fit(pairs, replays[i * n:(i + 1) * n]).rmspe_spacing
                         for i in range(len(candidates))])

    x0 = np.clip(SUMO_DEFAULTS.as_array(), [b[0] for b in bounds], [b[1] for b in bounds])
    result = differential_evolution(
        objective, bounds, maxiter=settings.maxiter, popsize=settings.popsize, tol=settings.tol,
        seed=settings.seed, x0=x0, polish=False, updating="deferred", vectorized=True,
    )
    best = CarFollowingParams.from_array(np.round(result.x, 4))  # the precision the vType file writes
    return FitResult(best, float(result.fun), evaluated[0], str(result.message))


def calibrated_vtype(params: CarFollowingParams) -> etree._Element:
    """The vType :data:`VTYPE_ID` as shipped (speedFactor, speedDev and maxSpeed left to SUMO)."""
    return etree.Element("vType", {"id": VTYPE_ID, "vClass": "passenger", **dict(params.driver().attributes)})


def sumo_attributes(params: CarFollowingParams) -> dict[str, str]:
    """The car-following attributes of the calibrated vType, as written (``accel``, ``decel``, ``tau``, ...)."""
    return {k: v for k, v in calibrated_vtype(params).attrib.items() if k not in ("id", "vClass")}


def vtype_file_text(params: CarFollowingParams, note: str) -> bytes:
    """``car_following.add.xml``: one ``<additional>`` with the vType :data:`VTYPE_ID`."""
    root = etree.Element("additional")
    root.append(etree.Comment(f" {note} "))
    root.append(calibrated_vtype(params))
    return etree.tostring(root, pretty_print=True, xml_declaration=True, encoding="UTF-8")
