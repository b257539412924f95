"""Two-sample tests shared by the comparison of two designs, the study tables and the research seed gaps.

- :func:`welch`: Welch's unequal-variance t-test of the difference of two means, with its t-interval
  (Welch-Satterthwaite degrees of freedom); scipy's ``ttest_ind(equal_var=False)``.
- :func:`poisson_rates`: the exact conditional test of two Poisson rates (counts over exposures): given
  n = c_a + c_b events, c_b is binomial with p0 = E_b / (E_a + E_b) when the rates are equal; the interval of
  the rate ratio comes from the Clopper-Pearson interval of that binomial proportion (scipy ``binomtest``),
  and the p-value is the matching central one, min(1, 2 min(P(X <= c_b), P(X >= c_b))), so that p < 0.05
  exactly when the 95 % interval excludes a ratio of 1 (scipy's default "minlike" p can disagree).
Undefined results are NaN, never an exception, so a table can show "n/a".
"""

from __future__ import annotations

import math
import warnings

import numpy as np
from scipy import stats

_NAN = float("nan")


def welch(a, b, level: float = 0.95) -> dict[str, float]:
    """Samples a (n,), b (m,) -> {"diff", "low", "high", "t", "dof", "p"} for mean(a) - mean(b).

    ``low``/``high`` bound the ``level`` t-interval of the difference and ``p`` is two-sided. Non-finite values
    are dropped first. Everything but ``diff`` is NaN when a side has fewer than two values or both sides are
    constant (max = min: no spread to test against); ``diff`` is NaN when a side is empty.
    """
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    a, b = a[np.isfinite(a)], b[np.isfinite(b)]
    diff = float(a.mean() - b.mean()) if a.size and b.size else _NAN
    out = {"diff": diff, "low": _NAN, "high": _NAN, "t": _NAN, "dof": _NAN, "p": _NAN}
    if a.size < 2 or b.size < 2 or (np.ptp(a) == 0 and np.ptp(b) == 0):
        return out
    with warnings.catch_warnings():  # nearly identical samples: scipy warns of precision loss, the result stands
        warnings.simplefilter("ignore", RuntimeWarning)
        res = stats.ttest_ind(a, b, equal_var=False)
        ci = res.confidence_interval(level)
    out.update(low=float(ci.low), high=float(ci.high), t=float(res.statistic), dof=float(res.df),
               p=float(res.pvalue))
    return out


def poisson_rates(count_a: int, exposure_a: float, count_b: int, exposure_b: float,
                  level: float = 0.95) -> dict[str, float]:
    """Event counts over exposures (any unit, the same on both sides) -> rates, ratio b/a, interval, p.

    Returns {"rate_a", "rate_b", "ratio", "low", "high", "p"}: rates are count / exposure; ``ratio`` =
    rate_b / rate_a with its ``level`` interval; ``p`` is the two-sided exact p-value of equal rates (1 when
    there are no events). With no events in A the ratio is inf, with none in B it is 0 (NaN with none at all).
    A side without exposure has a NaN rate, and then ratio, interval and p are NaN.
    """
    rate_a = count_a / exposure_a if exposure_a > 0 else _NAN
    rate_b = count_b / exposure_b if exposure_b > 0 else _NAN
    out = {"rate_a": rate_a, "rate_b": rate_b}
    if not (exposure_a > 0 and exposure_b > 0):
        return {**out, "ratio": _NAN, "low": _NAN, "high": _NAN, "p": _NAN}
    n = int(count_a) + int(count_b)
    if n == 0:
        return {**out, "ratio": _NAN, "low": _NAN, "high": _NAN, "p": 1.0}
    p0 = exposure_b / (exposure_a + exposure_b)
    test = stats.binomtest(int(count_b), n, p0)
    ci = test.proportion_ci(level, method="exact")
    k = int(count_b)
    p_central = min(1.0, 2.0 * min(stats.binom.cdf(k, n, p0), stats.binom.sf(k - 1, n, p0)))
    scale = exposure_a / exposure_b

    def odds(p: float) -> float:
        return math.inf if p >= 1.0 else p / (1.0 - p) * scale

    ratio = rate_b / rate_a if count_a else math.inf
    return {**out, "ratio": ratio, "low": odds(ci.low), "high": odds(ci.high), "p": float(p_central)}


def ratio(num: float, den: float) -> float:
    """num / den with the conventions of :func:`poisson_rates`: x / 0 = inf for x > 0, 0 / 0 = NaN."""
    if math.isnan(num) or math.isnan(den):
        return _NAN
    if den == 0:
        return math.inf if num > 0 else _NAN
    return num / den


def poisson_rate(count: int, exposure: float, level: float = 0.95) -> tuple[float, float, float]:
    """``(rate, low, high)`` of ``count`` events over ``exposure`` with the exact (Garwood) interval:
    ``low = chi2.ppf(a/2, 2k) / 2``, ``high = chi2.ppf(1 - a/2, 2k + 2) / 2``, each over the exposure
    (``low = 0`` for ``k = 0``); NaN for no exposure."""
    if not exposure > 0:
        return math.nan, math.nan, math.nan
    alpha = 1.0 - level
    low = 0.0 if count == 0 else stats.chi2.ppf(alpha / 2, 2 * count) / 2
    high = stats.chi2.ppf(1 - alpha / 2, 2 * count + 2) / 2
    return count / exposure, float(low) / exposure, float(high) / exposure
