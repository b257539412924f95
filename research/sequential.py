"""Group-sequential looks at accumulating seeds (the seed-gap verdicts of :mod:`research.seed_gap`).

- :func:`obrien_fleming`: the O'Brien-Fleming boundaries of a group-sequential test with K equally spaced looks
  at accumulating data, and :func:`final_look_level`, the two-sided interval level whose one-sided tail equals
  the last boundary's (the level at which the final look is judged).
"""

from __future__ import annotations

import numpy as np
from scipy import stats


def obrien_fleming(looks: int, alpha: float = 0.025) -> list[float]:
    """O'Brien-Fleming boundaries z_1 > ... > z_K of a one-sided group-sequential test at level ``alpha`` with
    ``looks`` = K equally spaced analyses of accumulating data (O'Brien & Fleming, Biometrics 1979).

    z_k = C sqrt(K / k), with C chosen so that P(Z_k >= z_k for some k) = alpha when the null holds; the
    standardised statistics Z_1..Z_K are jointly normal with corr(Z_i, Z_j) = sqrt(i / j) (i <= j), and the
    probability is scipy's multivariate normal CDF (Genz). K = 1 gives the fixed-sample z_{1-alpha}. Published
    constants for alpha = 0.025 (Jennison & Turnbull 2000, Table 2.3, two-sided 0.05): C = 1.977, 2.004, 2.024
    for K = 2, 3, 4. Raises ValueError for K < 1 or alpha outside (0, 0.5).
    """
    from scipy.optimize import brentq

    if int(looks) != looks or looks < 1:
        raise ValueError(f"looks must be a whole number >= 1, got {looks}")
    if not 0.0 < alpha < 0.5:
        raise ValueError(f"alpha must be in (0, 0.5), got {alpha}")
    k = int(looks)
    z = float(stats.norm.isf(alpha))
    if k == 1:
        return [z]
    i = np.arange(1, k + 1, dtype=float)
    cov = np.sqrt(np.minimum.outer(i, i) / np.maximum.outer(i, i))
    mvn = stats.multivariate_normal(mean=np.zeros(k), cov=cov, seed=0)
    scale = np.sqrt(k / i)

    def excess(c: float) -> float:
        return 1.0 - float(mvn.cdf(c * scale)) - alpha

    c = brentq(excess, z - 0.5, z + 2.0, xtol=1e-6)
    return [float(c * s) for s in scale]


def final_look_level(looks: int, alpha: float = 0.025) -> float:
    """Two-sided interval level for the last of ``looks`` O'Brien-Fleming looks: 1 - 2 (1 - Phi(z_K)), e.g.
    0.95 for one look and 0.952 for two (z_2 = 1.977). An interval at this level whose upper end is below a
    margin is the final look's one-sided test at the nominal level ``1 - Phi(z_K)``."""
    return 1.0 - 2.0 * float(stats.norm.sf(obrien_fleming(looks, alpha)[-1]))
