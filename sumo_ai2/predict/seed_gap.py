"""Is an ablation gap larger than training noise? Welch's t-interval over training seeds.

Each training seed of a recipe gives one RMSE at 50 frames on the same held-out windows; the windows are fixed,
so the seed-to-seed spread is the noise that matters (about 0.02-0.04 m on our data, as large as some ablation
gaps). ``seed_gap`` compares the full HGT's seeds with an ablation's as two independent samples, with unequal
variances (Welch-Satterthwaite degrees of freedom), and reports the mean gap and its 95 % interval.

Our choice: the samples are treated as unpaired. Runs with the same ``train.seed`` share their scene draws and
are positively correlated (the seed-1 runs of HGT and HGT-Kinematic are both the worst of their three on the
highway), so a paired test would be tighter, but only if every column had the same seeds, which ``tables`` does
not require.
"""

from __future__ import annotations

from sumo_ai2.stats import welch


def seed_gap(full: list[float], ablation: list[float], level: float = 0.95) -> dict:
    """full (n,), ablation (m,) RMSEs [m] of the seeds of two recipes -> {"gap_m", "low_m", "high_m", "p"}.

    gap_m = mean(full) - mean(ablation): negative means the full model is better. low_m / high_m bound the
    ``level`` Welch t-interval of that difference and p is the two-sided p-value of "no difference"; all three
    are NaN when either side has fewer than two seeds or both spreads are zero.
    """
    w = welch(full, ablation, level)
    return {"gap_m": w["diff"], "low_m": w["low"], "high_m": w["high"], "p": w["p"]}
