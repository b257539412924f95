"""Extreme value fits against closed forms: samples from known GPD / GEV tails (issue 36)."""

import math

import numpy as np
import pytest
from scipy import stats

from sumo_ai2.safety import extremes, threshold as thr


def _gpd_sample(n_enc, zeta, u, xi, sigma, seed):
    """n_enc encounters; a share zeta of them exceeds u by a GPD(xi, sigma) excess, the rest lie below u."""
    rng = np.random.default_rng(seed)
    k = rng.binomial(n_enc, zeta)
    x = np.concatenate([u + stats.genpareto.rvs(xi, 0, sigma, size=k, random_state=rng),
                        u - rng.uniform(0.1, 3.0, n_enc - k)])
    return x, np.ones(n_enc), np.arange(n_enc)


def test_gpd_fit_recovers_shape_scale_and_crash_probability():
    u, xi, sigma, zeta = -2.0, -0.2, 1.0, 0.1
    x, w, enc = _gpd_sample(20000, zeta, u, xi, sigma, seed=1)
    fit = extremes.pot_point(x, w, x.size, u)
    truth = zeta * (1 + xi * (-u) / sigma) ** (-1 / xi)  # zeta * GPD survival at 2 (closed form)
    assert fit["verdict"] == "estimated"
    assert fit["xi"] == pytest.approx(xi, abs=0.03)
    assert fit["sigma"] == pytest.approx(sigma, rel=0.04)
    assert fit["p_crash"] == pytest.approx(truth, rel=0.1)


def test_weighted_fit_equals_the_replicated_sample():
    """Weights 1/2 on each of two copies = one copy; integer weight 2 = the sample written twice."""
    rng = np.random.default_rng(3)
    y = stats.genpareto.rvs(0.1, 0, 1.0, size=300, random_state=rng)
    w = np.where(np.arange(300) < 150, 2.0, 1.0)
    xi_w, s_w = extremes.fit_gpd(y, w)
    xi_r, s_r = extremes.fit_gpd(np.concatenate([y, y[:150]]))
    assert xi_w == pytest.approx(xi_r, abs=2e-3) and s_w == pytest.approx(s_r, rel=2e-3)


def test_bootstrap_interval_covers_the_truth():
    u, xi, sigma, zeta = -2.0, -0.1, 0.8, 0.05
    x, w, enc = _gpd_sample(4000, zeta, u, xi, sigma, seed=7)
    fit = extremes.pot_estimate(x, w, enc, x.size, u, n_boot=150, seed=0)
    truth = zeta * (1 + xi * (-u) / sigma) ** (-1 / xi)
    assert fit["low"] < fit["p_crash"] < fit["high"]
    assert fit["low"] <= truth <= fit["high"]


def test_too_few_exceedances_and_shape_out_of_range_give_no_number():
    x = np.concatenate([-1.0 + 0.01 * np.arange(1, extremes.MIN_EXTREMES), np.full(500, -5.0)])
    few = extremes.pot_estimate(x, np.ones_like(x), np.arange(x.size), x.size, -1.0)
    assert few["verdict"] == "too few extremes" and math.isnan(few["p_crash"]) and math.isnan(few["low"])
    # a point mass at the top of the excesses: the GPD likelihood runs off to xi <= -1
    x = np.concatenate([np.full(30, -0.2), -1.0 + 0.8 * np.random.default_rng(0).uniform(size=10), np.full(100, -3.0)])
    odd = extremes.pot_point(x, np.ones_like(x), x.size, -1.0)
    assert odd["xi"] <= -1 and odd["verdict"] == "shape out of range" and math.isnan(odd["p_crash"])


def test_gev_block_maxima_recover_crashes_per_block():
    c, mu, sigma = 0.2, -1.0, 0.4  # scipy's c = -xi; truth (1 - 0.2 * 2.5) ** 5 = 1 / 32
    m = stats.genextreme.rvs(c, mu, sigma, size=3000, random_state=np.random.default_rng(5))
    fit = extremes.block_estimate(m, n_boot=60, seed=0)
    truth = -math.log(stats.genextreme.cdf(0.0, c, mu, sigma))
    assert fit["xi"] == pytest.approx(-c, abs=0.04)
    assert truth == pytest.approx(1 / 32) and fit["crashes_per_block"] == pytest.approx(truth, rel=0.15)
    assert fit["low"] <= truth <= fit["high"]
    assert extremes.block_point(m[:extremes.MIN_EXTREMES - 1])["verdict"] == "too few extremes"


def test_threshold_rule_on_a_hand_computed_case():
    """Shapes 0.5, 0.1, 0.12, 0.08 with intervals +-0.1: index 0 is outside index 1's [0, 0.2]; index 1 lies in
    [0.02, 0.22] and [-0.02, 0.18]: chosen 1."""
    xi = np.array([0.5, 0.1, 0.12, 0.08])
    assert thr.choose_threshold(xi, xi - 0.1, xi + 0.1) == 1
    assert thr.choose_threshold(np.array([0.1, 0.5]), np.array([0.0, 0.45]), np.array([0.2, 0.55])) == 1
    assert thr.choose_threshold(np.zeros(0), np.zeros(0), np.zeros(0)) == -1
    # degenerate top fits (xi <= -1) take no part: index 1 is checked against index 2 only
    xi = np.array([0.5, -0.3, -0.35, -2.0, -2.1])
    assert thr.choose_threshold(xi, xi - 0.1, xi + 0.1) == 1
    assert thr.choose_threshold(np.array([-2.0, -3.0]), np.array([-2.1, -3.1]), np.array([-1.9, -2.9])) == 0


def test_auto_threshold_lands_where_the_tail_turns_gpd():
    """Below -2 the values are uniform (a light, bounded tail: xi = -1), above -2 a GPD(0.2): the rule picks a
    threshold near -2 (within a candidate step of it, not the highest candidate) and its estimate covers the true
    P(X >= 0) = 0.2 * 1.8 ** -5."""
    rng = np.random.default_rng(11)
    x = np.concatenate([-2.0 + stats.genpareto.rvs(0.2, 0, 0.5, size=400, random_state=rng),
                        rng.uniform(-5.0, -2.0, 1600)])
    w = np.ones_like(x)
    cand = thr.candidate_thresholds(x, w)
    st = thr.stability(x, w, cand)
    u = cand[thr.choose_threshold(st["xi"], st["xi_low"], st["xi_high"])]
    step = np.diff(cand).max()
    assert -2.0 - step <= u < cand[-2]
    fit = extremes.pot_estimate(x, w, np.arange(x.size), x.size, u, n_boot=100, seed=0)
    assert fit["low"] <= 0.2 * 1.8 ** -5 <= fit["high"]
    mrl = thr.mean_residual_life(x, w, [u])
    assert mrl["mean_excess"][0] == pytest.approx(x[x > u].mean() - u)


def test_candidates_respect_the_recording_floor_and_zero():
    x = np.array([-3.5, *np.linspace(-2.9, -0.1, 60), 0.0, 0.0])
    cand = thr.candidate_thresholds(x, np.ones_like(x), floor=-3.0)
    assert cand.min() >= -3.0 and cand.max() < 0.0
    assert all((x > u).sum() >= extremes.MIN_EXTREMES for u in cand)


def test_block_maxima_and_block_choice_by_hand():
    """Values at t = 0, 1, ..., 99 s (x = t / 100 - 1) in one run: 10 s blocks have maxima -0.91, -0.81, ...;
    the longest candidate leaving >= 20 blocks is 5 s (100 s / 5 s = 20 blocks)."""
    t = np.arange(100.0)
    x = t / 100 - 1
    run = np.zeros(100, dtype=int)
    np.testing.assert_allclose(thr.block_maxima(x, t, 10.0, 0.0, run), np.arange(9, 100, 10) / 100 - 1)
    assert thr.choose_block(x, t, 0.0, run) == 5.0
    two = thr.block_maxima(np.r_[x, x], np.r_[t, t], 10.0, 0.0, np.r_[run, run + 1])
    assert two.size == 20  # blocks are per run


def test_return_levels_invert_the_tails():
    """A level exceeded once in m encounters has P(X > level) = 1 / m under the fitted tail."""
    u, xi, sigma, zeta = -2.0, -0.2, 0.9, 0.1
    m = np.array([20.0, 100.0, 1000.0])
    lvl = extremes.gpd_return_level(u, xi, sigma, zeta, m)
    np.testing.assert_allclose(zeta * stats.genpareto.sf(lvl - u, xi, 0, sigma), 1 / m)
    assert math.isnan(extremes.gpd_return_level(u, xi, sigma, zeta, [5.0])[0])  # below the threshold
    z = extremes.gev_return_level(-1.0, 0.4, -0.2, m)
    np.testing.assert_allclose(stats.genextreme.sf(z, 0.2, -1.0, 0.4), 1 / m)
