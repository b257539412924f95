"""Priming: one analysis step of a synthetic scene before the analysed window.

The first analysis step of a process pays one-off costs: numba loads each compiled kernel from its cache and
starts its thread pool, torch sets up its kernels on their first call (about 0.6 s on the default scenario,
against about 0.4 s for a later step). :func:`prime` pays them when the analyzer is built, so that they fall in
the set-up rather than in the first analysed step, whose wall time is the run's reported analysis rate.
"""

from __future__ import annotations

import numpy as np

from sumo_ai2.analysis.live_scenes import build_live_scenes, frame_leaders
from sumo_ai2.analysis.step import analyse
from sumo_ai2.clock import DT_S
from sumo_ai2.dynamics.class_limits import class_limits
from sumo_ai2.dynamics.grade import GradeProfile
from sumo_ai2.dynamics.lane_extend import FramedLanes
from sumo_ai2.dynamics.lane_follow import LaneReference
from sumo_ai2.sim.history import HistoryField

# three cars in one lane of a straight flat road, along +x: (position [m], speed [m/s]); the second closes on
# the first within the horizon, the third only past it (the extension is run too)
_CARS = ((0.0, 20.0), (15.0, 15.0), (45.0, 15.0))
_LENGTH_M, _WIDTH_M, _LANE_M = 4.5, 1.8, 400.0


def prime(analyzer, history_steps: int) -> None:
    """Run the analysis step (:func:`~sumo_ai2.analysis.step.analyse`) once on the synthetic scene above with
    an :class:`~sumo_ai2.analysis.analyzer.Analyzer`'s configuration, predictor and choices (host lanes,
    ambient modes extended along lanes); nothing of the analyzer is changed and nothing is written. Its lane
    paths (with a network) get an empty query, which loads their kernel."""
    cfg, predictor = analyzer.cfg, analyzer.predictor
    max_ambient = cfg.selection.max_ambient
    v, t = len(_CARS), history_steps
    times = (np.arange(t) - (t - 1)) * DT_S
    states = np.zeros((v, t, len(HistoryField)))
    for k, (x0, speed) in enumerate(_CARS):
        states[k, :, HistoryField.X_M] = x0 + speed * times
        states[k, :, HistoryField.SPEED_MPS] = speed
    valid = np.ones((v, t), bool)
    length = np.full(v, _LENGTH_M)
    agents = np.full((v, 1 + max_ambient), -1, np.int64)
    for k in range(v):
        agents[k, :v] = [k] + [j for j in range(v) if j != k]
    lead = frame_leaders(states, valid, length, HistoryField.X_M, HistoryField.Y_M, HistoryField.Z_M,
                         HistoryField.HEADING_RAD, HistoryField.SPEED_MPS)
    scenes = build_live_scenes(states, valid, np.column_stack([length, np.full(v, _WIDTH_M)]),
                               tuple(f"prime{k}" for k in range(v)), agents, HistoryField.X_M, HistoryField.Y_M,
                               HistoryField.HEADING_RAD, HistoryField.SPEED_MPS, 0, lead_feat=lead)
    p = int(_LANE_M) + 1
    centre = np.zeros((v, p, 2))
    centre[..., 0] = states[:, -1, HistoryField.X_M][:, None] + np.arange(p)
    lane = LaneReference(1.0, centre, np.zeros(v), np.full(v, 3.2), np.ones(v, bool), np.zeros(v, bool),
                         np.ones(v, bool))
    batch = scenes.batch
    analyse(scenes, scenes.history[:, 0, :, HistoryField.SLOPE_RAD], predictor, cfg,
            grade=GradeProfile(1.0, np.zeros((v, p))), lane=lane if analyzer.follows_lane else None,
            oncoming=np.zeros(agents.shape, bool), accel_bounds=class_limits(["passenger"] * v),
            ambient_lanes=FramedLanes(lane, agents, np.asarray(batch.origin_xy, float),
                                      np.asarray(batch.origin_heading_rad, float))
            if analyzer.extends_along_lanes else None)
    if analyzer.lane_paths is not None:
        analyzer.lane_paths.reference([], np.zeros((0, 2)), [])
