"""The crash estimate's diagnostic figures, each returning PNG bytes (matplotlib, Agg backend; issue 36).

- :func:`plot_mean_residual_life`: the mean excess over each candidate threshold with its 95 % band;
- :func:`plot_stability`: the GPD shape and modified scale per candidate threshold with Wald 95 % bars;
- :func:`plot_return_level`: the fitted return level against the return period with the observed extremes,
  the crash level X = 0 marked.

The inputs are the dictionaries of :mod:`sumo_ai2.safety.threshold` and the arrays of
:mod:`sumo_ai2.safety.extremes`; the chosen threshold is drawn as a vertical line.
"""

from __future__ import annotations

import math

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from sumo_ai2.report.plots import png_bytes  # noqa: E402


def _mark(ax, u: float | None) -> None:
    if u is not None and math.isfinite(u):
        ax.axvline(u, color="tab:red", lw=1, ls="--", label=f"chosen u = {u:.3g}")
        ax.legend(loc="best", fontsize=8)


def plot_mean_residual_life(mrl: dict, chosen: float | None, label: str) -> bytes:
    """Mean excess e(u) [s] over threshold u [s] (``mrl`` of :func:`~sumo_ai2.safety.threshold.mean_residual_life`)."""
    fig, ax = plt.subplots(figsize=(5, 3.2))
    ax.fill_between(mrl["threshold"], mrl["low"], mrl["high"], color="tab:blue", alpha=0.2, label="95 %")
    ax.plot(mrl["threshold"], mrl["mean_excess"], "o-", color="tab:blue", ms=3)
    ax.set_xlabel(f"threshold u on {label}")
    ax.set_ylabel("mean excess E[X - u | X > u]")
    ax.set_title("Mean residual life")
    _mark(ax, chosen)
    return png_bytes(fig)


def plot_stability(stab: dict, chosen: float | None, label: str) -> bytes:
    """Shape xi and modified scale sigma* = sigma - xi u per threshold (``stab`` of ``threshold.stability``)."""
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.2))
    u = stab["threshold"]
    for ax, key, name in ((axes[0], "xi", "shape xi"), (axes[1], "sigma_star", "modified scale sigma*")):
        est = stab[key]
        ax.errorbar(u, est, yerr=[est - stab[f"{key}_low"], stab[f"{key}_high"] - est], fmt="o", ms=3, capsize=2)
        ax.set_xlabel(f"threshold u on {label}")
        ax.set_ylabel(name)
        _mark(ax, chosen)
    low = min(-1.5, float(np.nanmin(stab["xi_low"], initial=-1.5)))
    axes[0].axhspan(low, -1.0, color="0.85", zorder=0, label="refused: shape out of range")
    axes[0].set_ylim(low, max(1.0, float(np.nanmax(stab["xi_high"], initial=1.0))))
    fig.suptitle("Parameter stability")
    return png_bytes(fig)


def plot_return_level(periods, levels, observed_periods, observed, unit: str, label: str) -> bytes:
    """Return level [s] against return period (``periods`` (k,), ``levels`` (k,), in ``unit``: "encounters" or
    "blocks") with the observed extremes at their empirical periods; the crash level X = 0 dashed."""
    fig, ax = plt.subplots(figsize=(5, 3.2))
    ax.semilogx(periods, levels, "-", color="tab:blue", label="fitted")
    ax.semilogx(observed_periods, observed, ".", color="k", ms=4, label="observed")
    ax.axhline(0.0, color="tab:red", lw=1, ls="--", label="crash level")
    ax.set_xlabel(f"return period [{unit}]")
    ax.set_ylabel(label)
    ax.set_title("Return level")
    ax.legend(loc="best", fontsize=8)
    return png_bytes(fig)
