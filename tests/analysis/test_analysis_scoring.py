"""Validation metrics on cases with a known answer."""

import numpy as np
import pytest

from sumo_ai2.analysis.scoring import brier, precision_at_recall, reliability, roc_auc, score_summary


def test_perfect_predictor_has_auc_1_and_no_calibration_error():
    y = np.array([0, 0, 1, 1, 0, 1], bool)
    p = y.astype(float)
    s = score_summary(p, y, probability=True)
    assert s["auc"] == 1.0 and s["brier"] == 0.0 and s["ece"] == 0.0 and s["precision_at_recall_0.8"] == 1.0
    assert s["precision_at_recall_0.5"] == 1.0


def test_random_scores_have_auc_one_half():
    rng = np.random.default_rng(1)
    y = rng.random(200_000) < 0.1
    assert roc_auc(rng.random(200_000), y) == pytest.approx(0.5, abs=0.01)


def test_auc_counts_ties_as_half_and_takes_infinite_scores():
    """Positives {3, 1}, negatives {1, -inf}: pairs (3>1) (3>-inf) (1=1: 1/2) (1>-inf) -> 3.5 / 4."""
    assert roc_auc([3.0, 1.0, 1.0, -np.inf], [1, 1, 0, 0]) == pytest.approx(3.5 / 4)
    assert roc_auc([1.0, 2.0], [0, 0]) is None


def test_reliability_bins_and_ece_by_hand():
    """p 0.05 x4 with one positive (obs 0.25), p 0.95 x4 with three (obs 0.75): ECE = 0.5 * 0.2 + 0.5 * 0.2."""
    p = np.array([0.05] * 4 + [0.95] * 4)
    y = np.array([1, 0, 0, 0, 1, 1, 1, 0], bool)
    rel = reliability(p, y, bins=10)
    assert rel["count"][0] == 4 and rel["count"][9] == 4 and sum(rel["count"]) == 8
    assert rel["observed"][0] == pytest.approx(0.25) and rel["observed"][9] == pytest.approx(0.75)
    assert rel["ece"] == pytest.approx(0.2)
    assert brier(p, y) == pytest.approx((0.95**2 + 3 * 0.05**2 + 3 * 0.05**2 + 0.95**2) / 8)


def test_precision_at_recall_takes_the_highest_scored_set():
    """Scores 5 4 3 2 1 with labels 1 0 1 0 1: recall 2/3 needs the top three (precision 2/3); all three
    positives need all five (precision 3/5)."""
    s, y = [5, 4, 3, 2, 1], np.array([1, 0, 1, 0, 1], bool)
    assert precision_at_recall(s, y, 0.6) == pytest.approx(2 / 3)
    assert precision_at_recall(s, y, 0.8) == pytest.approx(3 / 5)


def test_ece_over_p_ge_0_1_by_hand():
    """p 0.05 x4 (left out), p 0.15 x2 with one positive (|0.15 - 0.5| = 0.35), p 0.95 x2 with two (0.05):
    ece_p_ge_0.1 = 0.5 * 0.35 + 0.5 * 0.05 = 0.2; bins on [0.1, 1] are 0.09 wide."""
    p = np.array([0.05] * 4 + [0.15] * 2 + [0.95] * 2)
    y = np.array([1, 0, 0, 0, 1, 0, 1, 1], bool)
    s = score_summary(p, y, probability=True)
    assert s["ece_p_ge_0.1"] == pytest.approx(0.2)
    rel = reliability(p, y, lo=0.1)
    assert rel["count"] == [2, 0, 0, 0, 0, 0, 0, 0, 0, 2] and rel["edges"][1] == pytest.approx(0.19)
    assert score_summary(-p, y, probability=False)["ece_p_ge_0.1"] is None


def test_ece_over_p_ge_0_1_against_a_loop():
    """An independent per-pair loop over the 10 bins of [0.1, 1]."""
    rng = np.random.default_rng(3)
    p = rng.random(5000) ** 3
    y = rng.random(5000) < 0.7 * p
    total, keep = 0.0, p >= 0.1
    for b in range(10):
        lo, hi = 0.1 + 0.09 * b, 0.1 + 0.09 * (b + 1)
        inside = keep & (p >= lo) & ((p < hi) if b < 9 else (p <= 1.0))
        if inside.any():
            total += inside.sum() * abs(p[inside].mean() - y[inside].mean())
    assert score_summary(p, y, True)["ece_p_ge_0.1"] == pytest.approx(total / keep.sum(), rel=1e-9)


def test_ece_floor_is_what_calibrated_labels_show():
    """All n = 100 pairs at p = 0.5, one bin: ECE = |k / n - 1/2| with k ~ Binomial(n, 1/2), whose mean (the
    binomial's mean absolute deviation over n) is C(n, n/2) / 2^(n+1) for even n."""
    from math import comb

    from sumo_ai2.analysis.scoring import ece_floor

    want = comb(100, 50) / 2 ** 101
    assert ece_floor(np.full(100, 0.5), draws=4000) == pytest.approx(want, rel=0.05)
    assert np.isnan(ece_floor(np.full(10, 0.05)))
