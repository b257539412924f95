"""How well a risk score separates pairs that really came close from those that did not.

For K pairs with scores s_k (higher = riskier) and realized labels y_k in {0, 1} (P positives, N negatives):

- ROC AUC = P(s_pos > s_neg) + P(s_pos = s_neg) / 2, from the Mann-Whitney U statistic (midranks for ties):
  AUC = (R_pos - P (P + 1) / 2) / (P N), R_pos the rank sum of the positives;
- Brier score = mean (p_k - y_k)^2 (probability scores only);
- reliability: B equal-width bins of p in [0, 1]; per bin the count n_b, the mean predicted p_b and the observed
  frequency o_b; expected calibration error ECE = sum_b n_b / K |p_b - o_b| (probability scores only);
  ``ece_p_ge_0.1``: the same over the K' pairs with p >= 0.1 only, 10 equal bins on [0.1, 1], weights n_b / K'
  (where the rule says something: 99 % of pairs sit at p = 0 and make the plain ECE small whatever the rest does);
  its noise floor: the mean ``ece_p_ge_0.1`` of labels drawn y_k ~ Bernoulli(p_k), i.e. what a perfectly
  calibrated score with these values shows on this many pairs (a few hundred pairs cannot show 0);
- precision at recall r: the precision of the set {s >= s*} with s* the largest threshold whose recall is at
  least r (ties at s* all included).

Pure numpy and scipy (rankdata); NaN scores are invalid input, use -inf for "no risk at all".
"""

from __future__ import annotations

import numpy as np
from scipy.stats import rankdata


def roc_auc(score: np.ndarray, label: np.ndarray) -> float | None:
    """ROC AUC (module docstring); None when either class is empty."""
    s, y = np.asarray(score, float), np.asarray(label, bool)
    p, n = int(y.sum()), int((~y).sum())
    if p == 0 or n == 0:
        return None
    ranks = rankdata(s)  # -inf / inf order like any other value; ties get midranks
    return float((ranks[y].sum() - p * (p + 1) / 2.0) / (p * n))


def brier(prob: np.ndarray, label: np.ndarray) -> float:
    """Mean squared difference of probabilities and 0/1 outcomes."""
    return float(np.mean((np.asarray(prob, float) - np.asarray(label, float)) ** 2))


def reliability(prob: np.ndarray, label: np.ndarray, bins: int = 10, lo: float = 0.0) -> dict:
    """``{"edges", "count", "mean_predicted", "observed", "ece"}`` over equal-width bins on [lo, 1] of the pairs
    with prob >= lo ((K,) probabilities, (K,) 0/1 labels; empty bins: NaN)."""
    p, y = np.asarray(prob, float), np.asarray(label, float)
    p, y = p[p >= lo], y[p >= lo]
    edges = np.linspace(lo, 1.0, bins + 1)
    idx = np.clip(np.searchsorted(edges, p, side="right") - 1, 0, bins - 1)
    count = np.bincount(idx, minlength=bins)
    with np.errstate(invalid="ignore"):
        mean_p = np.bincount(idx, weights=p, minlength=bins) / count
        observed = np.bincount(idx, weights=y, minlength=bins) / count
    ece = float(np.nansum(count / max(len(p), 1) * np.abs(mean_p - observed)))
    return {"edges": edges.tolist(), "count": count.tolist(), "mean_predicted": mean_p.tolist(),
            "observed": observed.tolist(), "ece": ece}


def ece_floor(prob: np.ndarray, lo: float = 0.1, draws: int = 200, seed: int = 0) -> float:
    """Mean ECE over the pairs with p >= ``lo`` (10 bins on [lo, 1]) of ``draws`` label sets drawn from (K,)
    ``prob`` itself (module docstring; NaN without such pairs)."""
    p = np.asarray(prob, float)
    p = p[p >= lo]
    if not len(p):
        return float("nan")
    rng = np.random.default_rng(seed)
    return float(np.mean([reliability(p, rng.random(len(p)) < p, lo=lo)["ece"] for _ in range(draws)]))


def precision_at_recall(score: np.ndarray, label: np.ndarray, recall: float = 0.8) -> float | None:
    """Precision of the highest-scored set reaching ``recall`` of the positives (ties included); None without
    positives."""
    s, y = np.asarray(score, float), np.asarray(label, bool)
    p = int(y.sum())
    if p == 0:
        return None
    pos = np.sort(s[y])[::-1]
    threshold = pos[int(np.ceil(recall * p)) - 1]
    chosen = s >= threshold
    return float(y[chosen].sum() / chosen.sum())


def score_summary(score: np.ndarray, label: np.ndarray, probability: bool) -> dict:
    """``{"auc", "brier", "ece", "ece_p_ge_0.1", "precision_at_recall_0.8", "precision_at_recall_0.5"}`` (brier
    and the ECEs None for non-probabilities; at recall 0.8 every score may have to take in pairs it gives no risk at all, where
    precision falls to the base rate, so 0.5 is reported too)."""
    out = {"auc": roc_auc(score, label), "brier": None, "ece": None, "ece_p_ge_0.1": None,
           "precision_at_recall_0.8": precision_at_recall(score, label, 0.8),
           "precision_at_recall_0.5": precision_at_recall(score, label, 0.5)}
    if probability:
        out["brier"] = brier(score, label)
        out["ece"] = reliability(score, label)["ece"]
        out["ece_p_ge_0.1"] = reliability(score, label, lo=0.1)["ece"]
    return out
