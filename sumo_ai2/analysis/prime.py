"""Priming: one analysis step of a synthetic scene before the analysed window.

The first analysis step of a process pays one-off costs: numba loads each compiled kernel from its cache and
starts its thread pool, torch sets up its kernels on their first call (about 0.6 s on the default scenario,
against about 0.4 s for a later step). :func:`prime` pays them when the analyzer is built, so that they fall in
the set-up rather than in the first analysed step, whose wall time is the run's reported analysis rate.
"""

from __future__ import annotations

import numpy as np

from sumo_ai2.analysis.live_scenes import scenes_from_history
from sumo_ai2.analysis.step import analyse
from sumo_ai2.clock import DT_S, HISTORY_STEPS
from sumo_ai2.dynamics.class_limits import class_limits
from sumo_ai2.dynamics.lane_follow import LaneReference
from sumo_ai2.records.road_context import AHEAD_M, STEP_M, RoadContext
from sumo_ai2.sim.history import HistoryField

# three cars in one lane of a straight flat road, along +x: (position [m], speed [m/s]); the second closes on
# the first within the horizon, the third only past it (the extension is run too)
_CARS = ((0.0, 20.0), (15.0, 15.0), (45.0, 15.0))
_LENGTH_M, _WIDTH_M, _LANE_WIDTH_M = 4.5, 1.8, 3.2


def _history(history_steps: int) -> np.ndarray:
    """(V, T_h, F) the cars' histories: constant speeds along +x, t0 last."""
    times = (np.arange(history_steps) - (history_steps - 1)) * DT_S
    states = np.zeros((len(_CARS), history_steps, len(HistoryField)))
    for k, (x0, speed) in enumerate(_CARS):
        states[k, :, HistoryField.X_M] = x0 + speed * times
        states[k, :, HistoryField.SPEED_MPS] = speed
    return states


def _roads(x_m: np.ndarray) -> RoadContext:
    """The flat road context of the cars at ``x_m`` (V,): every car a host, all in one straight lane."""
    v = len(x_m)
    centre = np.zeros((v, int(AHEAD_M / STEP_M) + 1, 2))
    centre[..., 0] = x_m[:, None] + np.arange(centre.shape[1]) * STEP_M
    lane = LaneReference(STEP_M, centre, np.zeros(v), np.full(v, _LANE_WIDTH_M), np.ones(v, bool),
                         np.zeros(v, bool), np.ones(v, bool))
    return RoadContext.flat(np.arange(v), accel_bounds=class_limits(["passenger"] * v), host_lanes=lane,
                            vehicle_lanes=lane, lane_ids=np.full(v, "prime", dtype=object), heading_rad=np.zeros(v))


def prime(cfg, predictor, roads, history_steps: int = HISTORY_STEPS) -> None:
    """Run the analysis step (:func:`~sumo_ai2.analysis.step.analyse`) once on the synthetic scene above with a
    run's configuration and predictor; nothing is written. The road reader ``roads`` loads its own kernels
    (``roads.prime()``)."""
    states = _history(history_steps)
    v = len(_CARS)
    agents = np.full((v, 1 + cfg.selection.max_ambient), -1, np.int64)
    for k in range(v):
        agents[k, :v] = [k] + [j for j in range(v) if j != k]
    scenes = scenes_from_history(states, np.ones(states.shape[:2], bool), np.full(v, _LENGTH_M),
                                 np.full(v, _WIDTH_M), tuple(f"prime{k}" for k in range(v)), agents, 0)
    analyse(scenes, _roads(states[:, -1, HistoryField.X_M]), predictor, cfg)
    roads.prime()
