"""Welch's interval over training seeds against the Welch-Satterthwaite formula written out by hand, the
non-inferiority verdict ("the full HGT at least as good as the ablation") against that interval and a margin, and
the O'Brien-Fleming boundaries of a later look against published constants and a bivariate-normal integral."""

import json
import math

import pytest
from scipy import integrate, stats

from research.__main__ import main
from research.seed_gap import MARGIN_M, gap_table, seed_gap, seed_gaps, verdict
from research.sequential import final_look_level, obrien_fleming


def _welch_by_hand(full, abl, level=0.95):
    n, m = len(full), len(abl)
    mean = lambda x: sum(x) / len(x)  # noqa: E731
    var = lambda x: sum((v - mean(x)) ** 2 for v in x) / (len(x) - 1)  # noqa: E731
    se2 = var(full) / n + var(abl) / m
    df = se2**2 / ((var(full) / n) ** 2 / (n - 1) + (var(abl) / m) ** 2 / (m - 1))
    gap = mean(full) - mean(abl)
    half = stats.t.ppf(0.5 + level / 2, df) * math.sqrt(se2)
    return gap, half, 2 * stats.t.sf(abs(gap) / math.sqrt(se2), df)


def test_seed_gap_matches_welch_formula():
    full, abl = [2.734, 2.769, 2.734], [2.724, 2.760, 2.739, 2.751]
    gap, half, p = _welch_by_hand(full, abl)
    got = seed_gap(full, abl)
    assert got["gap_m"] == pytest.approx(gap, abs=1e-12)
    assert got["low_m"] == pytest.approx(gap - half, rel=1e-9) and got["high_m"] == pytest.approx(gap + half, rel=1e-9)
    assert got["p"] == pytest.approx(p, rel=1e-9)
    # the interval's upper end is 0.0424 m: below the default 0.05 m margin, above a 0.04 m one
    assert gap + half == pytest.approx(0.0424, abs=1e-4)
    assert got["at_least_as_good"] == "yes" and got["margin_m"] == MARGIN_M == 0.05
    assert seed_gap(full, abl, margin_m=0.04)["at_least_as_good"] == "not shown"


def test_verdict_is_the_interval_against_the_margin():
    assert verdict(-0.03, 0.049) == "yes"
    assert verdict(-0.03, 0.05) == "not shown"  # strictly below the margin
    assert verdict(0.051, 0.09) == "worse"  # the ablation better by more than the margin, significantly
    assert verdict(0.02, 0.09) == "not shown"
    assert verdict(float("nan"), 0.0) == "n/a"
    # a superiority test is a negative margin: the HGT must be ahead by more than |margin|
    assert verdict(-0.2, -0.11, margin_m=-0.1) == "yes" and verdict(-0.2, -0.09, margin_m=-0.1) == "not shown"


def test_seed_gap_needs_two_seeds_per_side():
    got = seed_gap([2.7], [2.8, 2.9])
    assert got["gap_m"] == pytest.approx(-0.15) and math.isnan(got["low_m"]) and math.isnan(got["p"])
    assert got["at_least_as_good"] == "n/a"
    assert math.isnan(seed_gap([1.0, 1.0], [2.0, 2.0])["p"])  # no spread on either side: no interval


def _doc(mp, bm, brier):
    return {"most_probable": {"rmse_m": {"50": mp}}, "best_of_m": {"rmse_m": {"50": bm}, "brier_min_fde_m": brier}}


# HGT seeds; "far" is 0.10 m worse than the HGT on every measure (HGT clearly at least as good), "ahead" 0.10 m
# better with the same spread (clearly worse than the margin), "noisy" level in the mean with a wide spread
HGT = [_doc(2.70, 1.30, 1.14), _doc(2.72, 1.31, 1.15), _doc(2.71, 1.32, 1.16)]
FAR = [_doc(2.80, 1.40, 1.24), _doc(2.82, 1.41, 1.25), _doc(2.81, 1.42, 1.26)]
AHEAD = [_doc(2.60, 1.20, 1.04), _doc(2.62, 1.21, 1.05), _doc(2.61, 1.22, 1.06)]
NOISY = [_doc(2.50, 1.10, 0.94), _doc(2.92, 1.52, 1.36), _doc(2.71, 1.31, 1.15)]


def test_seed_gaps_cover_every_ablation_and_measure():
    gaps = seed_gaps({"A": FAR, "B": AHEAD, "C": NOISY, "HGT": HGT})
    assert set(gaps) == {"A", "B", "C"} and set(gaps["A"]) == {"most_probable", "best_of_m", "brier_min_fde"}
    for key in gaps["A"]:
        assert gaps["A"][key]["gap_m"] == pytest.approx(-0.10, abs=1e-9)
        assert gaps["A"][key]["at_least_as_good"] == "yes"
        assert gaps["B"][key]["at_least_as_good"] == "worse"
        assert gaps["C"][key]["at_least_as_good"] == "not shown"
    gap, half, _p = _welch_by_hand([d["best_of_m"]["brier_min_fde_m"] for d in HGT],
                                   [d["best_of_m"]["brier_min_fde_m"] for d in NOISY])
    assert gaps["C"]["brier_min_fde"]["high_m"] == pytest.approx(gap + half, rel=1e-9)
    assert gap_table({"A": FAR, "HGT": HGT[:1]}) == ({}, [])  # one full-HGT seed: no table


def _write(path, columns, windows=100, first=0, scored_on=None):
    path.write_text(json.dumps({"windows": windows, "scored_on": scored_on, "checkpoints": {
        label: {f"{label}-{first + i}.pt": d for i, d in enumerate(docs)} for label, docs in columns.items()}}))
    return str(path)


def test_gaps_command_rejudges_saved_tables(tmp_path, capsys):
    good = _write(tmp_path / "good.json", {"HGT-GNN": FAR, "HGT": HGT})
    bad = _write(tmp_path / "bad.json", {"HGT-GNN": FAR, "HGT-Kinematic": AHEAD, "HGT": HGT})
    out = tmp_path / "gaps.json"
    assert main(["gaps", good, "--out", str(out)]) == 0
    text = capsys.readouterr().out
    assert "| HGT-GNN | most probable RMSE@50 | 3 / 3 | -0.100 |" in text
    assert "the full HGT is at least as good as every ablation on every measure." in text
    doc = json.loads(out.read_text())
    assert doc["at_least_as_good"] is True and doc["margin_m"] == 0.05
    assert doc["files"][good]["HGT-GNN"]["brier_min_fde"]["at_least_as_good"] == "yes"
    assert main(["gaps", good, bad, "--out", str(out)]) == 0
    text = capsys.readouterr().out
    assert "| HGT-Kinematic | best-of-M RMSE@50 | 3 / 3 | +0.100 |" in text and "| worse |" in text
    assert "at least as good not shown on 3 row(s)." in text
    assert json.loads(out.read_text())["at_least_as_good"] is False
    # a margin beyond the 0.10 m gap and its interval turns "worse" into "yes"
    assert main(["gaps", bad, "--margin", "0.2"]) == 0
    assert "at least as good as every ablation on every measure." in capsys.readouterr().out


@pytest.mark.parametrize("content, message", [
    (None, "no such file"),
    ("{not json", "not a JSON file"),
    (json.dumps({"windows": 3, "ablations": {}}), "no 'checkpoints' with two or more full-HGT entries"),
    (json.dumps({"checkpoints": {"HGT": {"a": _doc(1, 1, 1), "b": {"most_probable": {}}}}}),
     "checkpoints.HGT.b: no most probable RMSE@50 value"),
])
def test_gaps_command_bad_input_is_one_line(tmp_path, capsys, content, message):
    path = tmp_path / "t.json"
    if content is not None:
        path.write_text(content)
    assert main(["gaps", str(path)]) == 2
    captured = capsys.readouterr()
    assert captured.out == "" and message in captured.err and str(path) in captured.err
    assert len(captured.err.strip().splitlines()) == 1
    assert main(["gaps", str(path), "--margin", "nan"]) == 2


def test_obrien_fleming_matches_published_constants_and_the_error_it_promises():
    # Jennison & Turnbull (2000), Table 2.3, one-sided 0.025 (two-sided 0.05): C_B = 1.977, 2.004, 2.024, 2.040
    assert obrien_fleming(1) == [pytest.approx(1.960, abs=1e-3)]
    assert obrien_fleming(2) == [pytest.approx(2.797, abs=2e-3), pytest.approx(1.977, abs=1e-3)]
    assert obrien_fleming(3) == pytest.approx([3.471, 2.454, 2.004], abs=2e-3)
    assert obrien_fleming(4)[-1] == pytest.approx(2.024, abs=1e-3)
    # two looks: P(Z1 >= z1 or Z2 >= z2) = 0.025 with corr sqrt(1/2), integrated over Z1 by quadrature
    z1, z2 = obrien_fleming(2)
    rho = math.sqrt(0.5)
    inside, _err = integrate.quad(lambda u: stats.norm.pdf(u) * stats.norm.cdf((z2 - rho * u) / math.sqrt(1 - rho**2)),
                                  -12.0, z1)
    assert 1.0 - inside == pytest.approx(0.025, abs=2e-5)
    assert final_look_level(1) == pytest.approx(0.95) and final_look_level(2) == pytest.approx(0.952, abs=2e-4)
    with pytest.raises(ValueError):
        obrien_fleming(0)


def test_a_later_look_is_judged_at_the_wider_final_boundary():
    full, abl = [2.734, 2.769, 2.734], [2.724, 2.760, 2.739, 2.751]
    gap, half95, _p = _welch_by_hand(full, abl)
    _gap, half2, _p = _welch_by_hand(full, abl, final_look_level(2))
    assert half2 > half95
    margin = gap + (half95 + half2) / 2  # between the two upper ends
    per = {"HGT-Kinematic": [_doc(v, v, v) for v in abl], "HGT": [_doc(v, v, v) for v in full]}
    one, two = seed_gaps(per, margin, looks=1), seed_gaps(per, margin, looks=2)
    assert one["HGT-Kinematic"]["most_probable"]["at_least_as_good"] == "yes"
    assert two["HGT-Kinematic"]["most_probable"]["at_least_as_good"] == "not shown"
    assert two["HGT-Kinematic"]["best_of_m"]["high_m"] == pytest.approx(gap + half2, rel=1e-9)
    assert two["HGT-Kinematic"]["brier_min_fde"]["level"] == pytest.approx(final_look_level(2))


def test_gaps_command_looks(tmp_path, capsys):
    good = _write(tmp_path / "good.json", {"HGT-GNN": FAR, "HGT": HGT})
    out = tmp_path / "gaps.json"
    assert main(["gaps", good, "--looks", "2", "--out", str(out)]) == 0
    text = capsys.readouterr().out
    assert "| 95.2 % interval |" in text and "the last of 2 O'Brien-Fleming looks" in text
    doc = json.loads(out.read_text())
    level = doc["files"][good]["HGT-GNN"]["most_probable"]["level"]
    assert doc["looks"] == 2 and level == pytest.approx(0.952, abs=2e-4)
    assert main(["gaps", good, "--looks", "0"]) == 2
    err = capsys.readouterr().err
    assert "--looks 0" in err and len(err.strip().splitlines()) == 1


def test_gaps_pool_merges_seed_sets_scored_on_the_same_windows(tmp_path, capsys):
    whole = _write(tmp_path / "whole.json", {"HGT-Kinematic": NOISY, "HGT": HGT})
    # the same five checkpoints split over two files; HGT-0 is in both (as a re-run 'tables' would list it)
    a = _write(tmp_path / "a.json", {"HGT-Kinematic": NOISY[:2], "HGT": HGT[:2]})
    b = _write(tmp_path / "b.json", {"HGT-Kinematic": NOISY[2:], "HGT": HGT[2:]}, first=2)
    doc_b = json.loads((tmp_path / "b.json").read_text())
    doc_b["checkpoints"]["HGT"]["HGT-0.pt"] = HGT[0]
    (tmp_path / "b.json").write_text(json.dumps(doc_b))
    out_whole, out_pool = tmp_path / "w.json", tmp_path / "p.json"
    assert main(["gaps", whole, "--out", str(out_whole)]) == 0
    assert main(["gaps", a, b, "--pool", "--out", str(out_pool)]) == 0
    text = capsys.readouterr().out
    assert f"## {a} + {b} (100 windows)" in text and "| HGT-Kinematic | most probable RMSE@50 | 3 / 3 |" in text
    assert "| HGT | 3 | 2.710 ± 0.010 |" in text  # the means table: 2.70, 2.72, 2.71
    pooled = json.loads(out_pool.read_text())["files"][f"{a} + {b}"]
    assert pooled == json.loads(out_whole.read_text())["files"][whole]


@pytest.mark.parametrize("change, message", [
    ({"windows": 99}, "99 windows"),
    ({"scored_on": {"data": "ngsim:other.csv"}}, "scored_on"),
    ({"score": 2.75}, "checkpoints.HGT.HGT-0.pt scores differently"),
])
def test_gaps_pool_refuses_files_scored_differently(tmp_path, capsys, change, message):
    on = {"data": "ngsim:shipped:ngsim-dev"}
    a = _write(tmp_path / "a.json", {"HGT": HGT[:2]}, scored_on=on)
    b = _write(tmp_path / "b.json", {"HGT": HGT}, windows=change.get("windows", 100),
               scored_on=change.get("scored_on", on))
    if "score" in change:
        doc = json.loads((tmp_path / "b.json").read_text())
        doc["checkpoints"]["HGT"]["HGT-0.pt"]["most_probable"]["rmse_m"]["50"] = change["score"]
        (tmp_path / "b.json").write_text(json.dumps(doc))
    assert main(["gaps", a, b, "--pool"]) == 2
    err = capsys.readouterr().err
    assert message in err and b in err and len(err.strip().splitlines()) == 1


def test_gaps_pool_accepts_one_seed_a_file(tmp_path, capsys):
    a = _write(tmp_path / "a.json", {"HGT-GNN": FAR[:1], "HGT": HGT[:1]})
    b = _write(tmp_path / "b.json", {"HGT-GNN": FAR[1:2], "HGT": HGT[1:2]}, first=1)
    assert main(["gaps", a, b, "--pool"]) == 0
    assert "| HGT-GNN | most probable RMSE@50 | 2 / 2 | -0.100 |" in capsys.readouterr().out
    assert main(["gaps", a, a, "--pool"]) == 2  # the same single checkpoint twice counts once
    assert "fewer than two full-HGT checkpoints" in capsys.readouterr().err
    assert main(["gaps", a]) == 2  # alone a one-seed file has nothing to judge
