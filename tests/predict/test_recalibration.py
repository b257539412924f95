"""The recalibration of P(conflict): PAV against closed forms, a known true frequency recovered, the map's
monotonicity, out-of-fold fits, the one-line errors of bad card blocks, the analysis applying it."""

import json
import types

import numpy as np
import pytest

from sumo_ai2.analysis import observe
from sumo_ai2.analysis.config import AnalysisConfig
from sumo_ai2.analysis.rule import calibration_in_use, rule_probability
from sumo_ai2.analysis.scoring import roc_auc, score_summary
from sumo_ai2.errors import UserError
from sumo_ai2.predict import recalibration as R


def test_pav_closed_forms():
    """[1, 3, 2, 4] -> the violators 3, 2 pooled to 2.5; weights 1 and 3 on [3, 1] -> (3 + 3) / 4 = 1.5."""
    assert R.pav([1, 3, 2, 4], [1, 1, 1, 1]).tolist() == [1, 2.5, 2.5, 4]
    assert R.pav([3, 1], [1, 3]).tolist() == [1.5, 1.5]
    assert R.pav([0, 0, 1, 0, 1, 1], [1] * 6).tolist() == [0, 0, 0.5, 0.5, 1, 1]


def _synthetic(n, seed):
    """Raw P uniform on [0, 1]; the true frequency of a near-miss at raw P = x is x^2 (over-confident)."""
    rng = np.random.default_rng(seed)
    p = rng.random(n)
    return p, rng.random(n) < p ** 2


def test_known_true_frequency_is_recovered():
    p, y = _synthetic(200_000, 1)
    g = R.fit(p, y)
    grid = np.linspace(0.1, 0.9, 9)
    assert np.abs(g(grid) - grid ** 2).max() < 0.03
    held_p, held_y = _synthetic(50_000, 2)  # an independent sample
    assert score_summary(held_p, held_y, True)["ece_p_ge_0.1"] > 0.15  # raw: x against x^2
    assert score_summary(g(held_p), held_y, True)["ece_p_ge_0.1"] < 0.02


def test_map_is_strictly_increasing_and_keeps_the_ranking():
    p, y = _synthetic(20_000, 3)
    g = R.fit(p, y)
    assert g.x[0] == 0 and g.x[-1] == 1 and (np.diff(g.x) > 0).all() and (np.diff(g.y) > 0).all()
    q = g(np.sort(p))
    assert (np.diff(q) >= 0).all() and 0 <= q.min() and q.max() <= 1
    assert roc_auc(g(p), y) == pytest.approx(roc_auc(p, y), abs=1e-12)
    assert np.abs(g.y - np.interp(g.x, g.x, g.y)).max() == 0  # the table is the map at its knots


def test_cell_statistics_pool_like_the_pairs_together():
    p, y = _synthetic(3000, 4)
    a, b = R.cell_stats(p[:1000], y[:1000]), R.cell_stats(p[1000:], y[1000:])
    both, pooled = R.cell_stats(p, y), R.pool_stats([a, b])
    assert pooled["cell"] == both["cell"] and pooled["n"] == both["n"]
    assert pooled["positives"] == both["positives"] and np.allclose(pooled["sum_p"], both["sum_p"])
    assert sum(both["n"]) == 3000 and sum(both["positives"]) == int(y.sum())


def test_cross_fit_never_sees_the_fold_it_maps():
    p, y = _synthetic(6000, 5)
    t0 = np.repeat(np.arange(0, 600, 10), 100)  # 60 windows' starts, 100 pairs each: blocks of 200 frames
    fold = R.time_folds(t0)
    assert sorted(set(fold.tolist())) == [0, 1, 2]
    out = R.cross_fit(p, y, fold)
    flipped = y.copy()
    flipped[fold == 0] = ~flipped[fold == 0]  # fold 0's labels must not move fold 0's P
    again = R.cross_fit(p, flipped, fold)
    assert np.array_equal(out[fold == 0], again[fold == 0]) and not np.array_equal(out[fold == 1], again[fold == 1])
    with pytest.raises(UserError, match="one 20 s block"):
        R.cross_fit(p, y, np.zeros(len(p), int))


@pytest.mark.parametrize("block, field", [
    ([0, 1], "'calibration' must be an object"),
    ({"y": [0, 1]}, "'calibration.x' is missing"),
    ({"x": [0, 1], "y": ["a", 1]}, "must be lists of numbers"),
    ({"x": [0, 0.6, 0.5, 1], "y": [0, 0.1, 0.2, 0.3]}, "'calibration.x' must increase strictly from 0 to 1"),
    ({"x": [0, 0.5, 1], "y": [0, 0.4, 0.3]}, "'calibration.y' must not decrease"),
    ({"x": [0, 1], "y": [0, 1.5]}, "'calibration.y' must be a list of at least 2 numbers in [0, 1]"),
    ({"x": [0, 0.5, 1], "y": [0, 1]}, "differ in length"),
])
def test_bad_calibration_block_is_one_line_naming_file_and_field(tmp_path, block, field):
    ckpt = tmp_path / "mine.pt"
    ckpt.write_bytes(b"")
    card = tmp_path / "mine.validation.json"
    card.write_text(json.dumps({"checkpoint": "mine", "validations": [], "calibration": block}))
    with pytest.raises(UserError) as err:
        R.for_checkpoint(ckpt)
    msg = str(err.value)
    assert "\n" not in msg and str(card) in msg and field in msg


def test_the_rule_and_the_conflict_mask_apply_the_map_before_the_level():
    g = R.Recalibration(np.array([0.0, 0.5, 1.0]), np.array([0.0, 0.2, 0.9]))
    p_thr = np.array([[[0.4, 1.0, 1.0], [0.6, 0.2, 1.0]]])  # (S=1, B=2, N=3): raw means 0.5, 0.6, 1.0
    assert rule_probability(p_thr, axis=1, calibration=g)[0] == pytest.approx([0.2, 0.34, 0.9])
    cfg = AnalysisConfig()
    res, scenes = types.SimpleNamespace(p_threshold=p_thr), types.SimpleNamespace(
        batch=types.SimpleNamespace(ambient_mask=np.array([[False, True, True]])))
    predictor = types.SimpleNamespace(recalibration=g)
    assert observe.conflict_mask(res, scenes, cfg).tolist() == [[False, True, True]]  # raw 0.6 > 0.5
    assert observe.conflict_mask(res, scenes, cfg, predictor).tolist() == [[False, False, True]]  # 0.34 < 0.5
    off = cfg.replace(recalibrate=False)
    assert calibration_in_use(predictor, off) is None and calibration_in_use(object(), cfg) is None
    assert observe.conflict_mask(res, scenes, off, predictor).tolist() == [[False, True, True]]


def _shipped_card(name):
    from sumo_ai2.predict.checkpoint import resolve
    from sumo_ai2.predict.model_card import card_path, load_card

    path = card_path(resolve(name))
    return path, load_card(path)


def _ece_from_cells(stats, g):
    """ECE over P >= 0.1 (10 bins on [0.1, 1]) of the recalibrated P, each cell's pairs at g(its centroid)."""
    n, pos, sum_p = (np.asarray(stats[k], float) for k in ("n", "positives", "sum_p"))
    q = g(sum_p / n)
    keep = q >= 0.1
    b = np.clip(((q[keep] - 0.1) / 0.09).astype(int), 0, 9)
    cnt, pred, obs = (np.bincount(b, weights=w, minlength=10) for w in (n[keep], n[keep] * q[keep], pos[keep]))
    ok = cnt > 0
    return float(np.abs(pred[ok] - obs[ok]).sum() / cnt.sum())


@pytest.mark.parametrize("name", ["highway", "ngsim"])
def test_shipped_recalibration_on_the_held_out_sets(name):
    """The shipped cards' maps: fitted on every entry's pairs; per held-out set, the cross-fitted recalibrated
    rule's ECE over P >= 0.1 is a fraction of the raw rule's and at most 0.055 (issue 35's target 0.05: met on
    the incident recording, 0.051-0.052 on the default demand and NGSIM, whose noise floors are about 0.03),
    while the single strictly increasing map ranks as the raw rule does (AUC, precision at recall 0.5). The
    in-sample ECE is recomputed here from the entry's cell statistics and the card's map."""
    path, card = _shipped_card(name)
    g = R.parse(card["calibration"], str(path))
    assert card["calibration"]["fitted_on"] == [v["label"] for v in card["validations"]]
    assert card["calibration"]["pairs"] == sum(v["pairs"] for v in card["validations"])
    for v in card["validations"]:
        raw, once, cross = (v["scores"][k] for k in ("rule", "rule_recalibrated", "rule_recalibrated_crossfit"))
        assert raw["ece_p_ge_0.1"] > 0.2 and cross["ece_p_ge_0.1"] <= min(0.055, raw["ece_p_ge_0.1"] / 4)
        assert once["auc"] >= raw["auc"] - 1e-4
        assert once["precision_at_recall_0.5"] >= raw["precision_at_recall_0.5"] - 1e-9
        assert sum(v["calibration_data"]["n"]) == v["pairs"] and sum(v["calibration_data"]["positives"]) == v["positives"]
        assert _ece_from_cells(v["calibration_data"], g) == pytest.approx(once["ece_p_ge_0.1"], abs=0.01)


def test_shipped_predictor_loads_its_map():
    from sumo_ai2.predict.api import Predictor

    p = Predictor.load("highway")
    assert isinstance(p.recalibration, R.Recalibration) and p.recalibration(1.0) < 0.95  # over-confident raw
