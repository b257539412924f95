"""Welch's interval over training seeds against the Welch-Satterthwaite formula written out by hand."""

import math

import pytest
from scipy import stats

from sumo_ai2.predict.seed_gap import seed_gap


def test_seed_gap_matches_welch_formula():
    full, abl = [2.734, 2.769, 2.734], [2.724, 2.760, 2.739, 2.751]
    n, m = len(full), len(abl)
    mean = lambda x: sum(x) / len(x)  # noqa: E731
    var = lambda x: sum((v - mean(x)) ** 2 for v in x) / (len(x) - 1)  # noqa: E731
    se2 = var(full) / n + var(abl) / m
    df = se2**2 / ((var(full) / n) ** 2 / (n - 1) + (var(abl) / m) ** 2 / (m - 1))
    gap = mean(full) - mean(abl)
    half = stats.t.ppf(0.975, df) * math.sqrt(se2)
    p = 2 * stats.t.sf(abs(gap) / math.sqrt(se2), df)
    got = seed_gap(full, abl)
    assert got["gap_m"] == pytest.approx(gap, abs=1e-12)
    assert got["low_m"] == pytest.approx(gap - half, rel=1e-9) and got["high_m"] == pytest.approx(gap + half, rel=1e-9)
    assert got["p"] == pytest.approx(p, rel=1e-9)


def test_seed_gap_needs_two_seeds_per_side():
    got = seed_gap([2.7], [2.8, 2.9])
    assert got["gap_m"] == pytest.approx(-0.15) and math.isnan(got["low_m"]) and math.isnan(got["p"])
    assert math.isnan(seed_gap([1.0, 1.0], [2.0, 2.0])["p"])  # no spread on either side: no interval
