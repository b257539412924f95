"""Threshold and block-length choice for the extreme value fits of :mod:`sumo_ai2.safety.extremes`.

Diagnostics over candidate thresholds u_1 < ... < u_J of the negated measure X (its unit, s):

- **mean residual life** (:func:`mean_residual_life`): the mean excess ``e(u) = E[X - u | X > u]``, linear in
  u above a threshold where the GPD holds (slope ``xi / (1 - xi)``), with its 95 % normal interval;
- **parameter stability** (:func:`stability`): the GPD shape ``xi_j`` and modified scale
  ``sigma*_j = sigma_j - xi_j u_j`` fitted at each candidate, both constant above a valid threshold, with Wald
  intervals from the GPD's asymptotic variances ``var(xi) = (1 + xi)^2 / k`` and ``var(sigma) =
  2 sigma^2 (1 + xi) / k`` for k exceedances (Smith 1985; Coles 2001, section 4.3), which hold for
  xi > -0.5 (a smaller fitted xi uses -0.5 there: a floor on the spread, not a claim of regularity).

**Automatic threshold** (:func:`choose_threshold`): the lowest candidate whose shape lies inside the 95 % Wald
interval of the shape at *every* higher candidate (among those whose fitted shape is in range), i.e. the lowest threshold above which the shape is stable
within its sampling error (the parameter stability plot read by rule). Lower thresholds use more data (a
narrower interval); the rule stops where the bias of a too-low threshold shows as a shape outside the spread.
The candidates (:func:`candidate_thresholds`) are weighted quantiles of the observations at
:data:`N_CANDIDATES` exceedance counts from all observations above the recording floor down to
:data:`~sumo_ai2.safety.extremes.MIN_EXTREMES`, strictly below 0 (the crash level).

**Automatic block length** (:func:`choose_block`): the longest of :data:`BLOCK_CANDIDATES_S` that still leaves
at least ``MIN_EXTREMES`` blocks with an observation (longer blocks: closer to the GEV limit; at least that many
for a fit).
"""

from __future__ import annotations

import math

import numpy as np

from sumo_ai2.safety.extremes import MIN_EXTREMES, SHAPE_RANGE, fit_gpd

N_CANDIDATES = 15
#: Block lengths tried by :func:`choose_block` [s].
BLOCK_CANDIDATES_S = (1.0, 2.0, 5.0, 10.0, 15.0, 30.0, 60.0, 120.0, 300.0, 600.0, 900.0, 1800.0, 3600.0)
_Z = 1.959963984540054


def weighted_upper(x, w, k: float) -> float:
    """The threshold leaving at least ``k`` weight above it: x (n,), w (n,) -> the first observation below the
    largest values that reach a cumulative weight ``k`` (ties aside; just below the smallest when all are)."""
    order = np.argsort(-np.asarray(x, dtype=float), kind="stable")
    xs, cw = np.asarray(x, dtype=float)[order], np.cumsum(np.asarray(w, dtype=float)[order])
    i = int(np.searchsorted(cw, k - 1e-9))
    return float(xs[i + 1]) if i + 1 < xs.size else float(xs[-1]) - 1e-9


def candidate_thresholds(x, w, floor: float = -math.inf) -> np.ndarray:
    """Candidate thresholds (J,), ascending, each < 0 and >= ``floor``, each leaving >= MIN_EXTREMES weight above.

    x (n,), w (n,): observations and weights; ``floor``: the level below which values were not recorded (the
    run's TTC threshold, negated), so that every excess over a candidate is observed.
    """
    x, w = np.asarray(x, dtype=float), np.asarray(w, dtype=float)
    ok = np.isfinite(x) & (x >= floor)
    x, w = x[ok], w[ok]
    total = float(w.sum())
    if total < MIN_EXTREMES:
        return np.zeros(0)
    ks = np.linspace(total, MIN_EXTREMES, N_CANDIDATES)
    us = {min(weighted_upper(x, w, k), np.nextafter(0.0, -1.0)) for k in ks}
    us = np.array(sorted(u for u in us if u >= floor or np.isclose(u, floor)))
    return np.array([u for u in us if float(w[x > u].sum()) >= MIN_EXTREMES - 1e-9])


def mean_residual_life(x, w, thresholds) -> dict[str, np.ndarray]:
    """Weighted mean excess over each threshold: {"threshold", "mean_excess", "low", "high", "k"} (J,) each."""
    x, w = np.asarray(x, dtype=float), np.asarray(w, dtype=float)
    rows = []
    for u in np.asarray(thresholds, dtype=float):
        a = x > u
        k = float(w[a].sum())
        e = float(np.dot(w[a], x[a] - u) / k) if k > 0 else math.nan
        sd = math.sqrt(float(np.dot(w[a], (x[a] - u - e) ** 2) / k)) if k > 0 else math.nan
        half = _Z * sd / math.sqrt(k) if k > 0 else math.nan
        rows.append((u, e, e - half, e + half, k))
    return _columns(("threshold", "mean_excess", "low", "high", "k"), rows)


def stability(x, w, thresholds) -> dict[str, np.ndarray]:
    """GPD fits per threshold: {"threshold", "k", "xi", "xi_low", "xi_high", "sigma_star", "sigma_star_low",
    "sigma_star_high"} (J,) each, Wald 95 % intervals from the asymptotic variances (module docstring)."""
    x, w = np.asarray(x, dtype=float), np.asarray(w, dtype=float)
    rows = []
    for u in np.asarray(thresholds, dtype=float):
        a = x > u
        k = float(w[a].sum())
        xi, sigma = fit_gpd(x[a] - u, w[a])
        lead = 1.0 + max(xi, -0.5)  # the variances hold for xi > -0.5; below, xi = -0.5 floors the spread
        se_xi = lead / math.sqrt(k)
        se_sigma = sigma * math.sqrt(2.0 * lead / k)
        star, se_star = sigma - xi * u, math.hypot(se_sigma, abs(u) * se_xi)
        rows.append((u, k, xi, xi - _Z * se_xi, xi + _Z * se_xi, star, star - _Z * se_star, star + _Z * se_star))
    return _columns(("threshold", "k", "xi", "xi_low", "xi_high", "sigma_star", "sigma_star_low",
                     "sigma_star_high"), rows)


def choose_threshold(xi, xi_low, xi_high) -> int:
    """Shapes (J,) at ascending candidate thresholds with their interval bounds (J,) -> the index chosen.

    Only candidates whose shape lies in :data:`~sumo_ai2.safety.extremes.SHAPE_RANGE` take part (a fit outside
    it is degenerate, e.g. excesses piled at the top, and says nothing of stability): the lowest such j with
    ``xi_low[l] <= xi[j] <= xi_high[l]`` for every such l > j (the highest always qualifies). With none in
    range, the lowest candidate (its fit then gives the verdict); -1 for no candidates.
    """
    xi, lo, hi = (np.asarray(a, dtype=float) for a in (xi, xi_low, xi_high))
    ok = np.flatnonzero((SHAPE_RANGE[0] < xi) & (xi < SHAPE_RANGE[1]))
    for i, j in enumerate(ok):
        rest = ok[i + 1:]
        if np.all((lo[rest] <= xi[j]) & (xi[j] <= hi[rest])):
            return int(j)
    return 0 if xi.size else -1


def block_maxima(x, time_s, block_s: float, t0_s: float, run) -> np.ndarray:
    """Maxima (nb,) of x over blocks ``floor((t - t0) / block_s)`` of each run (run (n,) labels), blocks with an
    observation only. x, time_s (n,) [unit, s]."""
    x, t = np.asarray(x, dtype=float), np.asarray(time_s, dtype=float)
    run = np.asarray(run)
    ok = np.isfinite(x) & np.isfinite(t)
    if not ok.any():
        return np.zeros(0)
    block = np.floor((t[ok] - t0_s) / block_s).astype(np.int64)
    _, key = np.unique(np.stack([np.unique(run[ok], return_inverse=True)[1], block]), axis=1, return_inverse=True)
    out = np.full(key.max() + 1, -math.inf)
    np.maximum.at(out, key.reshape(-1), x[ok])
    return out


def choose_block(x, time_s, t0_s: float, run) -> float:
    """The longest of BLOCK_CANDIDATES_S [s] with >= MIN_EXTREMES non-empty blocks; NaN when none has."""
    best = math.nan
    for b in BLOCK_CANDIDATES_S:
        if block_maxima(x, time_s, b, t0_s, run).size >= MIN_EXTREMES:
            best = b
    return best


def _columns(names, rows) -> dict[str, np.ndarray]:
    cols = list(zip(*rows)) if rows else [()] * len(names)
    return {n: np.asarray(c, dtype=float) for n, c in zip(names, cols)}
