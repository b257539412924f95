"""The HF-TTC conflict rule: one probability of conflict per pair from the behaviour hypotheses.

    P(conflict) = (1 / B) sum_b P_b(HF-TTC <= hf_ttc_threshold_s)          (B analysed behaviours)

an equal-weight mixture over the host behaviour hypotheses; a pair is in conflict while P(conflict) >
``p_conflict_level``. Chosen by ``sumo-ai2 validate`` (README, *Validation*): against the realized near-misses of
NGSIM and two held-out SUMO recordings the mixture ranks pairs as well as the maximum over behaviours (the
earlier rule: the same ROC AUC to 0.001) and is better calibrated and more precise (Brier 0.0047 against
0.0089 on NGSIM; precision at recall 0.8 0.95 against 0.60 on the default demand), since the maximum lets the
worst hypothesis decide. The classic measures are not part of it: evaluated every simulation step, they make
their own, SUMO-device-comparable conflict set (:mod:`~sumo_ai2.analysis.encounters`,
``ConflictEvent.criterion``).

Recalibrated (:mod:`~sumo_ai2.predict.recalibration`): the raw mean is over-confident (pairs at 0.5 became
near-misses about a quarter of the time), so with ``[rule] recalibrate = true`` (default) and a checkpoint whose
validation card holds a ``calibration`` block, P(conflict) is that monotone map of the mean, applied before the
``p_conflict_level`` comparison: a pair is in conflict when the recalibrated P exceeds the level.
"""

from __future__ import annotations

import numpy as np


def rule_probability(p_threshold: np.ndarray, axis: int = -1, calibration=None) -> np.ndarray:
    """P(conflict) from P(HF-TTC <= threshold) per behaviour along ``axis`` (module docstring): the shape of
    ``p_threshold`` without ``axis``; mapped by ``calibration`` (a
    :class:`~sumo_ai2.predict.recalibration.Recalibration`) when one is given."""
    p = np.asarray(p_threshold, dtype=float)
    raw = p.mean(axis=axis) if p.shape[axis] else np.zeros(np.delete(p.shape, axis))
    return raw if calibration is None else calibration(raw)


def calibration_in_use(predictor, config):
    """The recalibration the analysis applies: the predictor's (loaded with its checkpoint's card) unless
    ``config.rule.recalibrate`` is off; None for a predictor without one (the physics-only modes)."""
    return getattr(predictor, "recalibration", None) if config.rule.recalibrate else None
