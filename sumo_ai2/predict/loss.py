"""Training loss of the HGT predictor.

For every scored agent with future positions Y (T, 2), M predicted modes Y_hat_m and probabilities p_m:

    e_m  = (1 / |valid|) sum_{t valid} ||Y_hat_m(t) - Y(t)||^2          (squared metres)
    L    = min_m e_m + lambda * A + beta * CE(logits, argmin_m e_m)

Best-of-M MSE plus lambda times an average MSE A (lambda = 1) plus beta times the cross-entropy of the mode
probabilities against the index of the best mode (the winner-takes-all classification term: our choice for
teaching p_m, which the paper does not specify). Three averages are available:

* ``Average.UNIFORM``: A = (1 / M) sum_m e_m, the paper's equation. It pulls every mode toward the truth;
  at the optimum each mode sits about halfway between its own cell and the conditional mean, which shrinks
  the spread of the modes (best-of-M suffers).
* ``Average.PROBABILITY``: A = sum_m p_m e_m, the MSE averaged under the predicted mode distribution. It
  shrinks the probable modes in the same way (measured on NGSIM: most probable 3.01 m, best-of-6 2.10 m).
* ``Average.MIXTURE`` (default, our choice): A = MSE of the probability-weighted mean path
  sum_m p_m Y_hat_m, the "average" prediction of the mixture. It constrains where the mixture is centred,
  not how far its modes spread, so the winner-takes-all term is free to spread them. With the model's
  ``central_mode`` (mode 0 is the probability-weighted mean of modes 1..M-1, which makes the mixture mean
  exactly mode 0) it trains mode 0 as the conditional mean; the cross-entropy then makes mode 0 the most
  probable whenever it is the best guess (measured on NGSIM: most probable 3.02 m, best-of-6 1.16 m,
  brier-minFDE 1.44 m; with the uniform or probability average the targets on best-of-M are missed).

The best index is taken without gradient. Terms are averaged over scored agents.

``centre_margin`` (delta, default 0; our choice, for models with a central mode 0): the cross-entropy target is
argmin_m e_m (1 + delta [m >= 1]), so a spread mode is the target only when it beats the central mode by more
than the factor 1 + delta; winner-takes-all still uses the plain argmin. Why: with delta = 0 a spread mode got
the highest probability in 7.4 % of the held-out highway windows, where it scored 6.45 m against 5.55 m for
mode 0 (most probable 2.83 m overall, mode 0 alone 2.69 m). The plain target asks "which mode will be
closest", the most-probable-mode metric asks "which single guess is best in squared error", and that is the
conditional mean, mode 0, unless another mode is clearly closer. Measured on the held-out highway frames
(most probable / share of windows where a spread mode is the most probable): delta 1: 2.75 m / 1.7 %;
delta 2: 2.72 m / 0.4 %; delta 3 (the highway config): 2.70 m / 0.3 %; delta 5: 2.71 m.
"""

from __future__ import annotations

import enum

import torch
import torch.nn.functional as F


class Average(str, enum.Enum):
    """How the average-MSE term weighs the modes."""

    UNIFORM = "uniform"
    PROBABILITY = "probability"
    MIXTURE = "mixture"


def hgt_loss(traj, logits, fut_xy, fut_valid, scored, lam: float = 1.0, beta: float = 1.0,
             average: Average = Average.MIXTURE, centre_margin: float = 0.0):
    """traj (S, N, M, T, 2) [m], logits (S, N, M), fut_xy (S, N, T, 2) [m], fut_valid (S, N, T), scored (S, N).

    Returns (total loss, dict of the three detached terms as floats).
    """
    w = fut_valid.to(traj.dtype)  # (S, N, T)
    sq = ((traj - fut_xy[:, :, None]) ** 2).sum(-1)  # (S, N, M, T)
    mse = (sq * w[:, :, None]).sum(-1) / w.sum(-1, keepdim=True).clamp(min=1.0)  # (S, N, M)
    sel = scored & fut_valid.any(-1)  # (S, N)
    mse, logits = mse[sel], logits[sel]  # (K, M)
    if mse.shape[0] == 0:
        zero = traj.sum() * 0.0
        return zero, {"best": 0.0, "average": 0.0, "ce": 0.0}
    best, idx = mse.min(-1)
    best = best.mean()
    prob = torch.softmax(logits, dim=-1)  # (K, M)
    kind = Average(average)
    if kind is Average.UNIFORM:
        avg = mse.mean()
    elif kind is Average.PROBABILITY:
        avg = (prob * mse).sum(-1).mean()
    else:
        mean_traj = (prob[..., None, None] * traj[sel]).sum(1)  # (K, T, 2) probability-weighted mean path
        wk = w[sel]
        avg = ((((mean_traj - fut_xy[sel]) ** 2).sum(-1) * wk).sum(-1) / wk.sum(-1).clamp(min=1.0)).mean()
    target = idx
    if centre_margin:
        scale = torch.ones(mse.shape[-1], dtype=mse.dtype)
        scale[1:] += centre_margin
        target = (mse.detach() * scale).argmin(-1)
    ce = F.cross_entropy(logits, target.detach())
    total = best + lam * avg + beta * ce
    return total, {"best": float(best.detach()), "average": float(avg.detach()), "ce": float(ce.detach())}
