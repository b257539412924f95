"""Distributions of HF-TTC and HF-ITTC over prediction modes (paper Section 3.3).

With per-mode values HF-TTC_m and probabilities p_m (sum_m p_m = 1)::

    HF-ITTC_m = 1 / HF-TTC_m          (0 for no breach, HF-TTC = inf; inf for HF-TTC = 0)
    PMF  f(t) = sum_m p_m delta(t - HF-TTC_m)
    CDF  F(t) = sum_m p_m H(t - HF-TTC_m)      (H(0) = 1: right-continuous)
    P(conflict within the horizon) = sum_m p_m 1[HF-TTC_m <= horizon]

The same forms hold for HF-ITTC. Modes without a breach keep their mass at +inf (HF-TTC) or 0 (HF-ITTC), so
the CDF of HF-TTC within the horizon tops out at P(conflict).
"""

from __future__ import annotations

import numpy as np

from sumo_ai2.arrays import check_array


def _checked(ttc_s, prob) -> tuple[np.ndarray, np.ndarray]:
    ttc = check_array("ttc_s", ttc_s)
    p = check_array("prob", prob)
    if ttc.shape[-1:] != p.shape[-1:]:
        raise ValueError(f"prob: last dimension (modes) {p.shape} does not match ttc_s {ttc.shape}")
    if (p < 0).any():
        raise ValueError("prob: negative probabilities")
    return ttc, p


def hf_ittc(ttc_s) -> np.ndarray:
    """Inverse TTC [1/s] per mode: 1 / HF-TTC; inf -> 0, 0 -> inf."""
    ttc = check_array("ttc_s", ttc_s)
    if (ttc < 0).any():
        raise ValueError("ttc_s: negative times")
    with np.errstate(divide="ignore"):
        return 1.0 / ttc


def cdf(values, prob, at) -> np.ndarray:
    """F(x) = sum_m p_m 1[value_m <= x] for every x in ``at``.

    Args:
        values: (..., M) per-mode values (HF-TTC [s] or HF-ITTC [1/s]). prob: (..., M).
        at: (K,) evaluation points.

    Returns:
        (..., K).
    """
    v, p = _checked(values, prob)
    x = check_array("at", at)
    return (p[..., None, :] * (v[..., None, :] <= x.reshape(-1, 1))).sum(axis=-1)


def pmf(values, prob, edges) -> np.ndarray:
    """Probability mass per bin [edges_k, edges_k+1) (..., K-1); mass outside the edges is dropped."""
    v, p = _checked(values, prob)
    e = check_array("edges", edges)
    inside = (v[..., None, :] >= e[:-1, None]) & (v[..., None, :] < e[1:, None])
    return (p[..., None, :] * inside).sum(axis=-1)


def p_conflict(ttc_s, prob, horizon_s: float) -> np.ndarray:
    """P(HF-TTC <= horizon) = sum of the probabilities of breaching modes (...). A mode without a breach
    (HF-TTC inf) never counts, also for ``horizon_s = inf`` (then: P(any breach within the extended horizon)).
    The sum is clipped at 1: six modes of 1/6 add up to 1 + 2e-16 in floating point."""
    ttc, p = _checked(ttc_s, prob)
    return np.minimum((p * ((ttc <= horizon_s) & np.isfinite(ttc))).sum(axis=-1), 1.0)


def atoms(values, prob):
    """Sorted support and masses of one discrete distribution: values (M,), prob (M,) -> (x (K,), p (K,)).

    Equal values are merged, so the result is the PMF as plotted (stems) and ``cumsum(p)`` its CDF.
    """
    v, p = _checked(values, prob)
    if v.ndim != 1:
        raise ValueError(f"ttc_s: atoms() takes one distribution (M,), got shape {v.shape}")
    x, inv = np.unique(v, return_inverse=True)
    mass = np.zeros(x.shape)
    np.add.at(mass, inv, p)
    return x, mass
