"""Recalibration of the conflict rule's P(conflict): a monotone map fitted on held-out recordings.

The rule's raw P(conflict) ranks pairs well but is over-confident (pairs scored 0.5 became near-misses about a
quarter of the time). The map g: [0, 1] -> [0, 1] is isotonic regression of the realized near-miss label
y in {0, 1} on the raw P x (non-decreasing g minimising sum_k w_k (g(x_k) - y_k)^2, pool-adjacent-violators),
stored as a piecewise-linear table:

- knots: the PAV blocks' weighted mean raw P (centroid) and their fitted frequency (centred isotonic
  regression), plus (0, g_first) and (1, g_last) so that the table spans [0, 1];
- a tilt g <- (1 - TILT) g + TILT x (TILT = 1e-3), so that g is strictly increasing: the recalibrated rule ranks
  pairs exactly as the raw one (same ROC AUC and precision at recall; raw values closer than about 1e-13 near 0
  may merge), at most 0.001 off the fitted frequency.

Applied with ``np.interp`` to the raw P(conflict) before the ``p_conflict_level`` comparison
(:func:`~sumo_ai2.analysis.rule.rule_probability`). The table lives in the checkpoint's validation card
(``<checkpoint>.validation.json``, block ``calibration``: ``{"x": [...], "y": [...], "method", "fitted_on",
"pairs", "positives"}``), fitted by ``sumo-ai2 validate ... --fit-calibration --card FILE`` on the pooled
sufficient statistics (:func:`cell_stats`) its entries store.

Fits pool pairs into cells of raw P (width :data:`CELL`), keeping per cell the count, the positives and the sum
of raw P: the isotonic fit on cells (weights = counts, targets = cell frequencies) is PAV on the pairs with
each cell's pairs pooled first, and the cell centroids keep the knots exact.
"""

from __future__ import annotations

import dataclasses
import functools
from pathlib import Path

import numpy as np

from sumo_ai2.errors import UserError

TILT = 1e-3
#: width of the raw-P cells the fits pool pairs into.
CELL = 0.005
METHOD = "isotonic regression (PAV) on held-out pairs, centred knots, 0.001 tilt (sumo_ai2/predict/recalibration.py)"


def pav(y: np.ndarray, w: np.ndarray) -> np.ndarray:
    """(K,) the non-decreasing sequence minimising sum_k w_k (f_k - y_k)^2 for (K,) targets ``y`` in the order
    given and (K,) positive weights ``w`` (pool adjacent violators, O(K): a sequential loop, not batched, run on
    the at most 200 cells of a fit). Adjacent blocks of equal value are pooled too, so block values increase."""
    y, w = np.asarray(y, float), np.asarray(w, float)
    val, wt, size = [], [], []
    for yk, wk in zip(y, w):
        val.append(yk)
        wt.append(wk)
        size.append(1)
        while len(val) > 1 and val[-2] >= val[-1]:
            v1, w1, s1 = val.pop(), wt.pop(), size.pop()
            w0 = wt[-1]
            val[-1] = (val[-1] * w0 + v1 * w1) / (w0 + w1)
            wt[-1], size[-1] = w0 + w1, size[-1] + s1
    return np.repeat(val, size)


def cell_stats(p: np.ndarray, label: np.ndarray) -> dict:
    """``{"cell", "n", "positives", "sum_p"}`` (lists, non-empty cells only) of (K,) raw P and (K,) labels pooled
    into cells of width :data:`CELL` on [0, 1]."""
    p, y = np.clip(np.asarray(p, float), 0.0, 1.0), np.asarray(label, float)
    cell = np.minimum((p / CELL).astype(int), int(round(1 / CELL)) - 1)
    cells, inv = np.unique(cell, return_inverse=True)
    return {"cell": cells.tolist(), "n": np.bincount(inv).tolist(),
            "positives": np.bincount(inv, weights=y).astype(int).tolist(),
            "sum_p": np.bincount(inv, weights=p).tolist()}


def pool_stats(stats) -> dict:
    """The cell statistics of several :func:`cell_stats` dicts together."""
    cells = np.concatenate([np.asarray(s["cell"], int) for s in stats]) if stats else np.zeros(0, int)
    out, inv = np.unique(cells, return_inverse=True)

    def total(key):
        return np.bincount(inv, weights=np.concatenate([np.asarray(s[key], float) for s in stats]),
                           minlength=len(out)) if stats else np.zeros(0)
    return {"cell": out.tolist(), "n": total("n").astype(int).tolist(),
            "positives": total("positives").astype(int).tolist(), "sum_p": total("sum_p").tolist()}


@dataclasses.dataclass(frozen=True)
class Recalibration:
    """A piecewise-linear map of raw P(conflict) (module docstring): (K,) knots ``x`` strictly increasing from 0
    to 1 and (K,) ``y`` non-decreasing in [0, 1]."""

    x: np.ndarray
    y: np.ndarray

    def __call__(self, p: np.ndarray) -> np.ndarray:
        """Recalibrated P, the shape of ``p`` (raw P(conflict), any shape)."""
        return np.interp(np.asarray(p, float), self.x, self.y)

    def to_json(self) -> dict:
        return {"x": [round(float(v), 6) for v in self.x], "y": [round(float(v), 6) for v in self.y]}


def fit_stats(stats: dict) -> Recalibration:
    """The map fitted on pooled cell statistics (:func:`cell_stats`; without any positive: g = 0, the tilt aside)."""
    n, pos, sum_p = (np.asarray(stats[k], float) for k in ("n", "positives", "sum_p"))
    keep = n > 0
    n, pos, sum_p = n[keep], pos[keep], sum_p[keep]
    order = np.argsort(sum_p / n, kind="stable")
    n, pos, sum_p = n[order], pos[order], sum_p[order]
    fitted = pav(pos / n, n)
    start = np.r_[0, np.nonzero(np.diff(fitted))[0] + 1]  # first cell of each block (block values increase)
    bn = np.add.reduceat(n, start)
    xc, yc = np.add.reduceat(sum_p, start) / bn, fitted[start]
    x, y = np.r_[0.0, xc, 1.0], np.r_[yc[0], yc, yc[-1]]
    keep = np.r_[xc[0] > 0, np.ones(len(xc), bool), xc[-1] < 1]  # a centroid at 0 or 1 is the end knot
    x, y = x[keep], y[keep]
    return Recalibration(x, (1.0 - TILT) * y + TILT * x)


def fit(p: np.ndarray, label: np.ndarray) -> Recalibration:
    """The map fitted on (K,) raw P(conflict) and (K,) realized labels."""
    return fit_stats(cell_stats(p, label))


def cross_fit(p: np.ndarray, label: np.ndarray, fold: np.ndarray, extra=()) -> np.ndarray:
    """(K,) out-of-fold recalibrated P: each pair's P mapped by the map fitted on the other folds' pairs (and
    the cell statistics ``extra`` of other data); ``fold`` (K,) int fold index per pair."""
    p, label, fold = np.asarray(p, float), np.asarray(label, bool), np.asarray(fold)
    out = np.empty_like(p)
    if len(np.unique(fold)) < 2 and not extra:
        raise UserError("--fit-calibration: the frames hold one 20 s block only; cross-fitting needs two or more "
                        "(give more frames)")
    for f in np.unique(fold):
        rest = fold != f
        out[~rest] = fit_stats(pool_stats([cell_stats(p[rest], label[rest]), *extra]))(p[~rest])
    return out


def time_folds(t0_frame: np.ndarray, block_frames: int = 200) -> np.ndarray:
    """(K,) fold index per pair: the block of ``block_frames`` frames (20 s at 0.1 s) its window starts in,
    counted from the first window (leave-one-block-out; contiguous blocks, since neighbouring windows share
    traffic and a random split would leak: a window spans 8 s, so only pairs near a block's edge overlap)."""
    t = np.asarray(t0_frame, np.int64)
    return ((t - t.min()) // block_frames).astype(int) if len(t) else np.zeros(0, int)


def parse(block, where: str) -> Recalibration:
    """A card's ``calibration`` block -> the map; UserError naming ``where`` and the field when it is bad."""
    if not isinstance(block, dict):
        raise UserError(f"{where}: field 'calibration' must be an object with 'x' and 'y' lists")
    try:
        x, y = (np.asarray(block[k], dtype=float) for k in ("x", "y"))
    except KeyError as exc:
        raise UserError(f"{where}: field 'calibration.{exc.args[0]}' is missing") from None
    except (TypeError, ValueError):
        raise UserError(f"{where}: fields 'calibration.x' / 'calibration.y' must be lists of numbers") from None
    for name, v in (("x", x), ("y", y)):
        if v.ndim != 1 or len(v) < 2 or not np.isfinite(v).all() or v.min() < 0 or v.max() > 1:
            raise UserError(f"{where}: field 'calibration.{name}' must be a list of at least 2 numbers in [0, 1]")
    if len(x) != len(y):
        raise UserError(f"{where}: fields 'calibration.x' and 'calibration.y' differ in length ({len(x)}, {len(y)})")
    if not (np.diff(x) > 0).all() or x[0] != 0 or x[-1] != 1:
        raise UserError(f"{where}: field 'calibration.x' must increase strictly from 0 to 1")
    if (np.diff(y) < 0).any():
        raise UserError(f"{where}: field 'calibration.y' must not decrease (the map is monotone)")
    return Recalibration(x, y)


@functools.lru_cache(maxsize=8)
def _from_card(path: str, mtime: float) -> Recalibration | None:
    from sumo_ai2.predict.model_card import load_card

    card = load_card(Path(path))
    block = (card or {}).get("calibration")
    return None if block is None else parse(block, path)


def for_checkpoint(checkpoint_file) -> Recalibration | None:
    """The map in the validation card beside ``checkpoint_file`` (a path; None without a card or a block)."""
    from sumo_ai2.predict.model_card import card_path

    path = card_path(Path(checkpoint_file))
    return _from_card(str(path), path.stat().st_mtime) if path.is_file() else None
