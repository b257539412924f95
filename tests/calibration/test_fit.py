"""The optimiser on the fixture pairs: it must beat SUMO's defaults, reproducibly."""

from __future__ import annotations

from pathlib import Path

import pytest

from sumo_ai2.calibration.trajectory import SUMO_DEFAULTS, FitSettings, evaluate, fit
from sumo_ai2.data.pairs import read_pairs

ROOT = Path(__file__).resolve().parents[2]
NET = ROOT / "networks" / "calibration" / "calibration.net.xml"
FIXTURE = ROOT / "tests" / "fixtures" / "ngsim_pairs_small.csv"


@pytest.fixture(scope="module")
def fitted():
    pairs = read_pairs(FIXTURE)
    return pairs, fit(pairs, NET, FitSettings(maxiter=4, popsize=3, seed=1))


def test_calibrated_parameters_beat_sumo_defaults_on_the_fixture(fitted):
    pairs, result = fitted
    default = evaluate(pairs, SUMO_DEFAULTS, NET)
    calibrated = evaluate(pairs, result.params, NET)
    assert calibrated.rmspe_spacing < 0.8 * default.rmspe_spacing
    assert calibrated.rmse_spacing_m < default.rmse_spacing_m


def test_reported_objective_is_reproduced_by_a_fresh_simulation(fitted):
    pairs, result = fitted
    assert evaluate(pairs, result.params, NET).rmspe_spacing == pytest.approx(result.objective, rel=1e-9)
    assert result.n_evaluations == (4 + 1) * 3 * 4  # (maxiter + 1) generations of popsize * 4 candidates


def test_parameters_stay_in_their_bounds(fitted):
    _, result = fitted
    bounds = FitSettings().bounds
    for name, value in vars(result.params).items():
        low, high = bounds[name]
        assert low <= value <= high
