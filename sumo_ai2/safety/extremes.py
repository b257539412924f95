"""Crash probability from the tail of a surrogate measure: extreme value fits.

Every encounter ``e`` gives one or more weighted observations ``(x, w)`` of the *negated* measure
``X = -measure`` (so a larger ``X`` is more critical and ``X >= 0`` is a crash: TTC, PET or HF-TTC of 0); the
weights of one encounter sum to 1 (one observation of weight 1 for a classic measure, the probability of each
predicted (behaviour, mode) for HF-TTC). Units are those of the measure (s); ``-inf`` = never critical.

- **Peaks over threshold** (:func:`pot_estimate`): the excesses ``y = x - u`` over a threshold ``u < 0`` follow
  a generalized Pareto distribution GPD(xi, sigma) (Pickands 1975), fitted by maximum likelihood with
  ``scipy.stats.genpareto`` (``floc=0``; weighted observations maximise the weighted log-likelihood of scipy's
  ``genpareto.logpdf``, started from scipy's unweighted fit). Then
  ``P(crash per encounter) = zeta_u * GPD_sf(-u)``, ``zeta_u = sum w [x > u] / n_encounters``.
- **Block maxima** (:func:`block_estimate`): the maximum of ``X`` over the encounters of a block of time
  follows a GEV(mu, sigma, xi) (``scipy.stats.genextreme``, whose ``c`` is ``-xi``);
  ``P(no crash in a block) = G(0) = exp(-Lambda)``, so ``Lambda = -log G(0)`` is the expected number of crashes
  per block (the Poisson limit).
- **Interval**: the percentile bootstrap over encounters (POT) or blocks (block maxima), the threshold held
  fixed. Chosen over profile likelihood because the estimate is a product of a binomial rate and a GPD tail
  and, for HF-TTC, a weighted (pseudo-)likelihood, for which the profile's chi-square calibration does not hold.
- **Refusals**: fewer than :data:`MIN_EXTREMES` (effective) exceedances or blocks is ``"too few extremes"``;
  a fitted shape outside :data:`SHAPE_RANGE` is ``"shape out of range"``; both give no number.
"""

from __future__ import annotations

import math
import warnings

import numpy as np
from scipy import optimize, stats

#: Smallest (effective) number of exceedances or blocks a tail is fitted to.
MIN_EXTREMES = 20
#: Shapes xi accepted: above -1 the GPD/GEV likelihood is bounded (below, the MLE sits on the sample endpoint);
#: from 1 on the tail has no mean and one sample dominates the fit.
SHAPE_RANGE = (-1.0, 1.0)
ESTIMATED, TOO_FEW, SHAPE_OUT = "estimated", "too few extremes", "shape out of range"


def fit_gpd(excess, weight=None) -> tuple[float, float]:
    """Excesses (n,) > 0 [measure unit] with optional weights (n,) -> MLE ``(xi, sigma)`` of the GPD.

    Unweighted (or equal weights): scipy's ``genpareto.fit(floc=0)``. Weighted: the maximum of
    ``sum w log f(y; xi, sigma)`` (Nelder-Mead over ``(xi, log sigma)``, scipy's logpdf), from the unweighted fit.
    """
    y = np.asarray(excess, dtype=float)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        xi, _, sigma = stats.genpareto.fit(y, floc=0)
        if weight is None or np.ptp(np.asarray(weight, dtype=float)) == 0:
            return float(xi), float(sigma)
        w = np.asarray(weight, dtype=float)

        def nll(theta):
            ll = stats.genpareto.logpdf(y, theta[0], 0.0, math.exp(theta[1]))
            return math.inf if not np.all(np.isfinite(ll)) else -float(np.dot(w, ll))

        res = optimize.minimize(nll, [xi, math.log(sigma)], method="Nelder-Mead",
                                options={"xatol": 1e-6, "fatol": 1e-9, "maxiter": 2000})
    return float(res.x[0]), float(math.exp(res.x[1]))


def _in_range(xi: float) -> bool:
    return SHAPE_RANGE[0] < xi < SHAPE_RANGE[1]


def pot_point(x, w, n_encounters: float, threshold: float) -> dict:
    """Weighted observations x (n,), w (n,) of ``n_encounters`` encounters, threshold u < 0 -> the POT fit.

    Returns {"exceedances" (effective: sum of the weights above u), "xi", "sigma", "p_exceed" (zeta_u),
    "p_tail" (GPD P(X >= 0 | X > u)), "p_crash" (per encounter), "verdict"}; NaN where not estimated.
    """
    x, w = np.asarray(x, dtype=float), np.asarray(w, dtype=float)
    above = x > threshold
    k = float(w[above].sum())
    out = {"exceedances": k, "xi": math.nan, "sigma": math.nan, "p_exceed": math.nan, "p_tail": math.nan,
           "p_crash": math.nan, "verdict": TOO_FEW}
    if k < MIN_EXTREMES - 1e-9 or np.unique(x[above]).size < 3:
        return out
    xi, sigma = fit_gpd(x[above] - threshold, w[above])
    out.update(xi=xi, sigma=sigma)
    if not _in_range(xi):
        return {**out, "verdict": SHAPE_OUT}
    zeta = k / n_encounters
    tail = float(stats.genpareto.sf(-threshold, xi, 0.0, sigma))
    return {**out, "p_exceed": zeta, "p_tail": tail, "p_crash": zeta * tail, "verdict": ESTIMATED}


def percentile_interval(values, level: float) -> tuple[float, float]:
    """The ``level`` percentile interval of the finite ``values`` (NaN, NaN with fewer than two)."""
    v = np.asarray([x for x in values if math.isfinite(x)])
    if v.size < 2:
        return math.nan, math.nan
    a = (1.0 - level) / 2.0
    return float(np.quantile(v, a)), float(np.quantile(v, 1.0 - a))


def pot_estimate(x, w, encounter, n_encounters: int, threshold: float, *, n_boot: int = 200, seed: int = 0,
                 level: float = 0.95) -> dict:
    """:func:`pot_point` plus the percentile bootstrap interval of ``p_crash`` ("low", "high") and the bootstrap
    values themselves ("draws" (n_boot,), NaN where a sample was refused).

    ``encounter`` (n,) int labels each observation's encounter (0 .. n_encounters-1); a bootstrap sample draws
    ``n_encounters`` encounters with replacement (an encounter never observed above -inf carries no rows), so
    the exceedance rate and the tail vary together. The threshold is held at ``threshold``.
    """
    x, w, enc = np.asarray(x, dtype=float), np.asarray(w, dtype=float), np.asarray(encounter, dtype=np.int64)
    out = pot_point(x, w, n_encounters, threshold)
    out.update(low=math.nan, high=math.nan)
    if out["verdict"] != ESTIMATED:
        return out
    keep = x > threshold  # only exceedances matter to the fit; the others count through n_encounters
    x, w, enc = x[keep], w[keep], enc[keep]
    order = np.argsort(enc, kind="stable")
    x, w, enc = x[order], w[order], enc[order]
    ids, start, count = np.unique(enc, return_index=True, return_counts=True)
    rng = np.random.default_rng(seed)
    draws = []
    for _ in range(n_boot):
        times = np.bincount(rng.integers(0, n_encounters, n_encounters), minlength=n_encounters)[ids]
        rows = np.repeat(start, times * count) + _ranks(times, count)
        est = pot_point(x[rows], w[rows], n_encounters, threshold)
        draws.append(est["p_crash"] if est["verdict"] == ESTIMATED else math.nan)  # refused samples drop out
    out["low"], out["high"] = percentile_interval(draws, level)
    out["draws"] = np.asarray(draws)
    return out


def _ranks(times: np.ndarray, count: np.ndarray) -> np.ndarray:
    """Offsets 0..count-1 within each encounter, repeated ``times`` times (rows of a resampled encounter)."""
    per = np.repeat(count, times)
    if per.size == 0:
        return np.zeros(0, dtype=np.int64)
    first = np.repeat(np.cumsum(per) - per, per)
    return np.arange(per.sum()) - first


def block_point(maxima) -> dict:
    """Block maxima (n,) of X -> {"blocks", "xi", "mu", "sigma", "crashes_per_block" (Lambda), "verdict"}."""
    m = np.asarray(maxima, dtype=float)
    m = m[np.isfinite(m)]
    out = {"blocks": int(m.size), "xi": math.nan, "mu": math.nan, "sigma": math.nan,
           "crashes_per_block": math.nan, "verdict": TOO_FEW}
    if m.size < MIN_EXTREMES or np.unique(m).size < 3:
        return out
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        c, mu, sigma = stats.genextreme.fit(m)
    out.update(xi=float(-c), mu=float(mu), sigma=float(sigma))
    if not _in_range(-c):
        return {**out, "verdict": SHAPE_OUT}
    g0 = float(stats.genextreme.cdf(0.0, c, mu, sigma))
    lam = math.inf if g0 <= 0 else -math.log(g0)
    return {**out, "crashes_per_block": lam, "verdict": ESTIMATED}


def block_estimate(maxima, *, n_boot: int = 200, seed: int = 0, level: float = 0.95) -> dict:
    """:func:`block_point` plus the percentile bootstrap interval ("low", "high") of ``crashes_per_block`` and
    its bootstrap values ("draws" (n_boot,))."""
    m = np.asarray(maxima, dtype=float)
    m = m[np.isfinite(m)]
    out = {**block_point(m), "low": math.nan, "high": math.nan}
    if out["verdict"] != ESTIMATED:
        return out
    rng = np.random.default_rng(seed)
    draws = []
    for _ in range(n_boot):
        est = block_point(m[rng.integers(0, m.size, m.size)])
        draws.append(est["crashes_per_block"] if est["verdict"] == ESTIMATED else math.nan)
    out["low"], out["high"] = percentile_interval(draws, level)
    out["draws"] = np.asarray(draws)
    return out


def gpd_return_level(threshold: float, xi: float, sigma: float, p_exceed: float, periods) -> np.ndarray:
    """Level of X exceeded once in ``m`` encounters (periods (k,) of m) [measure unit]:
    ``u + sigma / xi ((m zeta)^xi - 1)`` (``u + sigma log(m zeta)`` at xi = 0); NaN for m zeta < 1."""
    mz = np.asarray(periods, dtype=float) * p_exceed
    with np.errstate(divide="ignore", invalid="ignore"):
        lvl = threshold + (sigma * np.log(mz) if abs(xi) < 1e-9 else sigma / xi * (mz ** xi - 1.0))
    return np.where(mz >= 1.0, lvl, np.nan)


def gev_return_level(mu: float, sigma: float, xi: float, periods) -> np.ndarray:
    """Level of the block maximum exceeded once in ``m`` blocks (periods (k,) of m > 1): G^-1(1 - 1/m)."""
    m = np.asarray(periods, dtype=float)
    return stats.genextreme.ppf(1.0 - 1.0 / m, -xi, mu, sigma)
