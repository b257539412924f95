"""Driver populations: a model family, its hyperparameters, and the drivers drawn from them.

A population is heterogeneous: each replayed follower (or each shipped vType of a ``vTypeDistribution``) is one
driver drawn from the population's parameter distributions:

- ``tau`` (SUMO's desired time headway): lognormal, median ``tau_median_s``, log-sd ``tau_log_sd``, clipped to
  [0.3, 4] s;
- ``actionStepLength`` (the reaction interval: a driver decides only every so many seconds): uniform on
  ``[action_step_min_s, action_step_min_s + action_step_span_s]``, rounded to the 0.1 s step, at most
  :data:`ACTION_STEP_MAX_S`;
- the rest of a family's hyperparameters are shared by its drivers.

Families (SUMO's own models and device; the attribute names are SUMO's):

- ``krauss``: ``KraussPS`` (the shipped model, gradient-aware) with dawdling ``sigma``;
- ``idm``: ``IDM`` (delta 4);
- ``eidm``: ``EIDM`` (Salles, Kaufmann & Reuss 2020) with its reaction time ``treaction`` and estimation errors
  ``sigmaerror``, ``sigmagap``, ``sigmaleader``; its action step is the simulation step (EIDM models the delay
  itself);
- ``+driverstate`` (``krauss+driverstate``, ``idm+driverstate``): SUMO's driver-state device on every driver,
  perception errors of gap and speed difference from an Ornstein-Uhlenbeck process scaled by
  ``1 - initialAwareness`` (its ``errorNoiseIntensityCoefficient`` fitted, the other coefficients SUMO's
  defaults).

Accelerations are bounded so that the population stays a highway car's (SUMO clips nothing here).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from sumo_ai2.clock import DT_S
from sumo_ai2.sim.replay import Driver

ACTION_STEP_MAX_S = 0.6
"""Longest reaction interval a driver gets [s]. Measured on the shipped ``capacity`` scenario (the first 700 s,
SUMO's collision output): with every car deciding each 1.0 s, 14 pairs collided in the weave's stop-and-go;
0.8 s, 1 pair; 0.5 s, none. The pair replay has a real leader and no lane change, so it cannot show this string
and cut-in effect; the bound keeps the population collision-free on the network (and the calibration checks
each family's best there, :mod:`sumo_ai2.sim.collision_check`)."""
TAU_LIMITS_S = (0.3, 4.0)
"""Clip of a drawn driver's ``tau`` [s]."""
EMERGENCY_DECEL_MPS2 = 9.0
"""``emergencyDecel`` of every car driver [m/s^2] (as the trajectory fit)."""


@dataclass(frozen=True)
class Family:
    """A model family: SUMO model, its fitted hyperparameters with search bounds, and its fixed attributes.

    Attributes:
        name: family name (``krauss``, ``idm+driverstate``, ...).
        car_follow_model: SUMO ``carFollowModel``.
        bounds: hyperparameter -> ``(low, high)`` searched by the optimiser.
        fixed: vType attributes every driver of the family has.
        driverstate: whether every driver carries SUMO's driver-state device.
    """

    name: str
    car_follow_model: str
    bounds: Mapping[str, tuple[float, float]]
    fixed: Mapping[str, object]
    driverstate: bool = False


_HEADWAY = {"tau_median_s": (0.6, 2.5), "tau_log_sd": (0.0, 0.6), "min_gap_m": (0.5, 3.0)}
_REACTION = {"action_step_min_s": (0.1, ACTION_STEP_MAX_S), "action_step_span_s": (0.0, 0.4)}
_DRIVERSTATE = {"initial_awareness": (0.1, 1.0), "error_noise": (0.05, 0.6)}
_KRAUSS = {**_HEADWAY, **_REACTION, "accel_mps2": (1.0, 3.5), "decel_mps2": (2.0, 6.0), "sigma": (0.0, 0.8)}
_IDM = {**_HEADWAY, **_REACTION, "accel_mps2": (0.5, 3.0), "decel_mps2": (1.0, 4.0)}

FAMILIES: dict[str, Family] = {f.name: f for f in (
    Family("krauss", "KraussPS", _KRAUSS, {}),
    Family("krauss+driverstate", "KraussPS", {**_KRAUSS, **_DRIVERSTATE}, {}, driverstate=True),
    Family("idm", "IDM", _IDM, {"delta": 4}),
    Family("idm+driverstate", "IDM", {**_IDM, **_DRIVERSTATE}, {"delta": 4}, driverstate=True),
    Family("eidm", "EIDM", {**_HEADWAY, "accel_mps2": (0.5, 3.0), "decel_mps2": (1.0, 4.0),
                            "treaction_s": (0.2, 1.5), "sigmaerror": (0.0, 0.3), "sigmagap": (0.0, 0.3),
                            "sigmaleader": (0.0, 0.3)}, {"delta": 4, "tPersEstimate": 10}),
)}
"""The candidate families by name."""


def check_hyperparameters(family: Family, hyper: Mapping[str, float]) -> None:
    """Raise ``ValueError`` naming a missing or unknown hyperparameter of ``family``."""
    missing, unknown = set(family.bounds) - set(hyper), set(hyper) - set(family.bounds)
    if missing or unknown:
        raise ValueError(f"family {family.name}: missing {sorted(missing)}, unknown {sorted(unknown)}")


def draw_drivers(family: Family, hyper: Mapping[str, float], n: int, rng: np.random.Generator) -> list[Driver]:
    """``n`` drivers of the population ``(family, hyper)``, drawn with ``rng`` (see the module docstring)."""
    check_hyperparameters(family, hyper)
    taus = np.clip(hyper["tau_median_s"] * np.exp(hyper["tau_log_sd"] * rng.standard_normal(n)), *TAU_LIMITS_S)
    if "action_step_min_s" in hyper:
        low = hyper["action_step_min_s"]
        steps = np.clip(np.round(rng.uniform(low, low + hyper["action_step_span_s"], n) / DT_S),
                        1, round(ACTION_STEP_MAX_S / DT_S)) * DT_S
    else:
        steps = np.full(n, DT_S)
    drivers = []
    for tau, step in zip(taus, steps):
        attrib: dict[str, object] = {
            "carFollowModel": family.car_follow_model, "accel": hyper["accel_mps2"], "decel": hyper["decel_mps2"],
            "apparentDecel": hyper["decel_mps2"], "emergencyDecel": EMERGENCY_DECEL_MPS2, "tau": float(tau),
            "minGap": hyper["min_gap_m"], "actionStepLength": float(round(step, 1)),
            "sigma": hyper.get("sigma", 0.0), **family.fixed,
        }
        if "treaction_s" in hyper:
            attrib.update(treaction=hyper["treaction_s"], sigmaerror=hyper["sigmaerror"],
                          sigmagap=hyper["sigmagap"], sigmaleader=hyper["sigmaleader"])
        params: dict[str, object] = {}
        if family.driverstate:
            params = {"has.driverstate.device": "true",
                      "device.driverstate.initialAwareness": hyper["initial_awareness"],
                      "device.driverstate.minAwareness": min(0.1, hyper["initial_awareness"]),
                      "device.driverstate.errorNoiseIntensityCoefficient": hyper["error_noise"]}
        drivers.append(Driver.of(attrib, params))
    return drivers
