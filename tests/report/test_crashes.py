"""sumo-ai2 crashes: run folders with a known tail -> crashes.json, against independent computations."""

from __future__ import annotations

import json
import math

import numpy as np
import pandas as pd
import pytest
from scipy import stats

from sumo_ai2.cli import main
from sumo_ai2.records.schema import CONFLICTS_FORMAT, HFTTC_FORMAT, NETWORK_FORMAT, ConflictEvent, MeasurePoint, RunSummary
from sumo_ai2.report.crash_records import load
from sumo_ai2.report.summary import write_summary
from sumo_ai2.report.tables import conflicts_frame, write_parquet

EST_KEYS = {"encounters", "exceedances", "threshold", "p_crash_per_encounter", "crashes_per_million_veh_h", "ci95",
            "verdict", "crashes_per_million_veh_km", "times_us_average"}
DOC_KEYS = {"measure", "method", "runs", "vehicle_hours", "network", "edges", "vehicle_km", "reference"}


def make_run(path, ttc, *, prefix="a", extra_pairs=0, vehicle_s=36000.0, hf_rows=None, edge="E0", vehicle_m=None):
    """A run folder: one conflict per TTC value (pair prefix+i), ``extra_pairs`` analysed pairs without a
    conflict, each pair with one hfttc.parquet step (2 modes, or ``hf_rows``), TTC recorded below 3 s."""
    path.mkdir()
    events = [ConflictEvent(begin_s=float(i), end_s=float(i) + 1, ego=f"{prefix}{i:04d}e", foe=f"{prefix}{i:04d}f",
                            min_ttc=MeasurePoint(time_s=float(i) + 0.5, value=float(v)), edge=edge, lane=f"{edge}_0")
              for i, v in enumerate(ttc)]
    write_parquet(path / "conflicts.parquet", conflicts_frame(events), CONFLICTS_FORMAT)
    if hf_rows is None:
        n = len(ttc) + extra_pairs
        ids = [f"{prefix}{i:04d}" for i in range(n)]
        hf_rows = pd.DataFrame({
            "time_s": 0.0, "host": np.repeat([f"{i}e" for i in ids], 2), "ambient": np.repeat([f"{i}f" for i in ids], 2),
            "behaviour": "average", "mode": np.tile([0, 1], n), "probability": 0.5,
            "hfttc_s": np.tile([5.0, math.inf], n), "hfittc_per_s": 0.0})
    write_parquet(path / "hfttc.parquet", hf_rows, HFTTC_FORMAT)
    net = {"edge": [edge], "vehicle_seconds": [vehicle_s]}
    if vehicle_m is not None:  # a folder written before network.parquet had the distance travelled has none
        net["vehicle_metres"] = [vehicle_m]
    write_parquet(path / "network.parquet", pd.DataFrame(net), NETWORK_FORMAT)
    write_summary(path / "summary.json", RunSummary("synthetic", 1, complete=True, extra={"analysis": {"rule": {
        "ttc_threshold_s": 3.0, "pet_threshold_s": 2.0, "hf_ttc_threshold_s": 3.0}}}))
    return path


def gpd_ttc(n, u, xi, sigma, seed):
    """TTC values whose negation exceeds u by GPD(xi, sigma) excesses (below 3 s: all recorded)."""
    y = stats.genpareto.rvs(xi, 0, sigma, size=n, random_state=np.random.default_rng(seed))
    return -(u + y)


def test_crashes_json_matches_an_independent_gpd_fit(tmp_path):
    u, xi, sigma = -2.0, -0.2, 0.9
    ttc = gpd_ttc(300, u, xi, sigma, seed=2)
    run = make_run(tmp_path / "r", ttc, extra_pairs=2700, vehicle_m=5e5)
    out = tmp_path / "crashes.json"
    assert main(["crashes", str(run), "--measure", "ttc", "--threshold", "-2", "--by", "edge",
                 "--bootstrap", "100", "--out", str(out)]) == 0
    doc = json.loads(out.read_text())
    assert set(doc) == DOC_KEYS
    net = doc["network"]
    assert set(net) == EST_KEYS and set(doc["edges"]["E0"]) == EST_KEYS
    c, _, s = stats.genpareto.fit(-ttc - u, floc=0)
    p = 300 / 3000 * stats.genpareto.sf(-u, c, 0, s)
    assert (net["encounters"], net["exceedances"], net["verdict"]) == (3000, 300, "estimated")
    assert net["p_crash_per_encounter"] == pytest.approx(p, rel=1e-6)
    assert net["crashes_per_million_veh_h"] == pytest.approx(p * 3000 / 10.0 * 1e6, rel=1e-6)
    truth = 0.1 * (1 + xi * 2 / sigma) ** (-1 / xi) * 3000 / 10.0 * 1e6
    assert net["ci95"][0] <= truth <= net["ci95"][1]
    assert doc["edges"]["E0"]["encounters"] == 300  # an edge's encounters are its conflicts
    # 500 veh-km; the US average: 6.756 million crashes over 3.262e12 vehicle-miles of 1.609344 km
    assert doc["vehicle_km"] == pytest.approx(500.0)
    assert net["crashes_per_million_veh_km"] == pytest.approx(p * 3000 / 500.0 * 1e6, rel=1e-6)
    assert net["times_us_average"] == pytest.approx(p * 3000 / 500.0 * 1e6 / 1.2870, rel=1e-4)


def test_pooling_two_runs_equals_one_run_with_both(tmp_path):
    ttc_a, ttc_b = gpd_ttc(120, -2.0, -0.1, 0.8, 3), gpd_ttc(150, -2.0, -0.1, 0.8, 4)
    a = make_run(tmp_path / "a", ttc_a, prefix="a", extra_pairs=500, vehicle_s=7200.0)
    b = make_run(tmp_path / "b", ttc_b, prefix="b", extra_pairs=800, vehicle_s=3600.0)
    hf = pd.concat([pd.read_parquet(a / "hfttc.parquet"), pd.read_parquet(b / "hfttc.parquet")], ignore_index=True)
    both = make_run(tmp_path / "both", [], prefix="x", hf_rows=hf, vehicle_s=10800.0)
    conf = pd.concat([pd.read_parquet(a / "conflicts.parquet"), pd.read_parquet(b / "conflicts.parquet")])
    write_parquet(both / "conflicts.parquet", conf.reset_index(drop=True), CONFLICTS_FORMAT)
    docs = []
    for runs, name in (([a, b], "ab.json"), ([both], "both.json")):
        assert main(["crashes", *map(str, runs), "--measure", "ttc", "--bootstrap", "60",
                     "--out", str(tmp_path / name)]) == 0
        docs.append(json.loads((tmp_path / name).read_text()))
    assert docs[0]["runs"] == 2 and docs[1]["runs"] == 1
    assert docs[0]["vehicle_hours"] == docs[1]["vehicle_hours"] == 3.0
    assert docs[0]["network"] == docs[1]["network"]
    assert docs[0]["network"]["encounters"] == 270 + 1300


def _hf(rows):
    return pd.DataFrame(rows, columns=["time_s", "host", "ambient", "behaviour", "mode", "probability", "hfttc_s"]
                        ).assign(hfittc_per_s=0.0)


def test_hfttc_modes_weighted_and_most_probable(tmp_path):
    """Pair (p, q): at t = 0 P(HF-TTC <= 3 s) = 0.2, at t = 1 (seen from q) (0.6 + 0.2) / 2 = 0.4 over two
    behaviours: that slice is critical. Weighted: its four (behaviour, mode) values with weights p / 2."""
    rows = [(0.0, "p", "q", "b1", 0, 0.8, 9.0), (0.0, "p", "q", "b1", 1, 0.2, 1.0),
            (0.0, "p", "q", "b2", 0, 0.8, 9.0), (0.0, "p", "q", "b2", 1, 0.2, 1.0),
            (1.0, "q", "p", "b1", 0, 0.6, 2.0), (1.0, "q", "p", "b1", 1, 0.4, 8.0),
            (1.0, "q", "p", "b2", 0, 0.2, 0.5), (1.0, "q", "p", "b2", 1, 0.8, math.inf)]
    run = make_run(tmp_path / "r", [], hf_rows=_hf(rows))
    enc = load([run], "hfttc", "weighted")
    assert enc.n_encounters == 1
    order = np.argsort(enc.x)
    np.testing.assert_allclose(enc.x[order], [-math.inf, -8.0, -2.0, -0.5])
    np.testing.assert_allclose(enc.w[order], [0.4, 0.2, 0.3, 0.1])
    assert enc.time_s.tolist() == [1.0] * 4
    top = load([run], "hfttc", "most-probable")
    assert (top.x.tolist(), top.w.tolist()) == ([-math.inf], [1.0])  # b2's mode 1 (0.8 / 2 = 0.4) is the likeliest


def test_no_conflicts_gives_the_verdict_not_a_number(tmp_path, capsys):
    run = make_run(tmp_path / "r", [], extra_pairs=40)
    out = tmp_path / "c.json"
    assert main(["crashes", str(run), "--measure", "ttc", "--out", str(out)]) == 0
    net = json.loads(out.read_text())["network"]
    assert net == {"encounters": 40, "exceedances": 0, "threshold": None, "p_crash_per_encounter": None,
                   "crashes_per_million_veh_h": None, "ci95": None, "verdict": "too few extremes",
                   "crashes_per_million_veh_km": None, "times_us_average": None}
    assert "network: too few extremes" in capsys.readouterr().out


def test_yearly_exposure_both_ways(tmp_path):
    run = make_run(tmp_path / "r", gpd_ttc(200, -2.0, -0.2, 0.9, 5), extra_pairs=800, vehicle_s=36000.0)
    docs = {}
    for name, flags in (("x", ["--exposure-veh-h-per-year", "2e5"]), ("aadt", ["--aadt", "24000", "--hours-per-year", "100"])):
        out = tmp_path / f"{name}.json"
        assert main(["crashes", str(run), "--measure", "ttc", "--threshold", "-2", "--bootstrap", "40", *flags,
                     "--out", str(out)]) == 0
        docs[name] = json.loads(out.read_text())
    rate = docs["x"]["network"]["crashes_per_million_veh_h"]
    assert docs["x"]["per_year"]["network"][0] == pytest.approx(rate * 0.2)
    # AADT 24000 -> 1000 veh/h for 100 h = 1e5 vehicles, each 10 veh-h / 2000 vehicles (hosts and ambients)
    assert docs["aadt"]["per_year"]["exposure_veh_h_per_year"] == pytest.approx(1e5 * 10.0 / 2000)


@pytest.mark.parametrize("flags, message", [
    (["--threshold", "0.5"], "--threshold: 0.5 is not a negative number"),
    (["--threshold", "low"], "--threshold: 'low' is neither 'auto' nor a number"),
    (["--block", "-3"], "--block: -3 is not a positive time"),
    (["--aadt", "1000"], "--aadt and --hours-per-year go together"),
    (["--method", "block", "--modes", "weighted"], "block maxima need one value per encounter"),
    (["--exposure-veh-h-per-year", "-1"], "--exposure-veh-h-per-year: -1 is not a positive number"),
    (["--measure", "ttc", "--threshold", "-4"], "--threshold: -4 is below -3, under which the runs do not record"),
])
def test_bad_input_is_one_line_exit_2(tmp_path, capsys, flags, message):
    run = make_run(tmp_path / "r", [1.0, 2.0])
    assert main(["crashes", str(run), *flags, "--out", str(tmp_path / "c.json")]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and message in err and not (tmp_path / "c.json").exists()


def test_a_folder_without_tables_is_named(tmp_path, capsys):
    (tmp_path / "empty").mkdir()
    assert main(["crashes", str(tmp_path / "empty"), "--out", str(tmp_path / "c.json")]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "empty/conflicts.parquet: missing" in err
    assert main(["crashes", str(tmp_path / "nowhere"), "--out", str(tmp_path / "c.json")]) == 2
    assert "nowhere: not a folder" in capsys.readouterr().err


def test_crash_card_shows_the_estimates_and_diagnostics(tmp_path):
    from sumo_ai2.report.crash_card import crash_card

    run = make_run(tmp_path / "r", gpd_ttc(300, -2.0, -0.2, 0.9, 6), extra_pairs=2700)
    section, entry = crash_card(run, n_boot=40)
    out = tmp_path / "c.json"
    assert main(["crashes", str(run), "--measure", "ttc", "--bootstrap", "40", "--out", str(out)]) == 0
    assert entry["ttc"] == json.loads(out.read_text())["network"]  # the card is the command's network estimate
    assert entry["vehicle_hours"] == pytest.approx(10.0)
    # the synthetic HF-TTC is 5 s or inf for every pair: one value, no tail to fit
    assert entry["hfttc"]["verdict"] == "too few extremes" and entry["hfttc"]["p_crash_per_encounter"] is None
    assert "<h2>Expected crashes</h2>" in section and "TTC (classic)" in section
    assert section.count("data:image/png;base64,") == 2  # MRL and stability; a return level only when estimated
    empty = tmp_path / "empty"
    empty.mkdir()
    section, entry = crash_card(empty)
    assert "conflicts.parquet: missing" in entry["verdict"] and "No estimate" in section


def test_crash_plots_draw_the_diagnostics():
    from sumo_ai2.report import crash_plots
    from sumo_ai2.safety import threshold as thr

    x = -stats.genpareto.rvs(0.1, 0, 1.0, size=400, random_state=np.random.default_rng(0)) - 0.5
    w = np.ones_like(x)
    cand = thr.candidate_thresholds(x, w)
    for png in (crash_plots.plot_mean_residual_life(thr.mean_residual_life(x, w, cand), cand[0], "X"),
                crash_plots.plot_stability(thr.stability(x, w, cand), cand[0], "X"),
                crash_plots.plot_return_level([10.0, 100.0], [-1.0, -0.5], [10.0], [-1.1], "encounters", "X")):
        assert png[:8] == b"\x89PNG\r\n\x1a\n"


def test_compare_gains_the_crash_ratio(tmp_path, capsys):
    """B has A's conflicts (the same TTC values) in half A's vehicle-hours: its rate is exactly twice A's."""
    ttc = gpd_ttc(300, -2.0, -0.2, 0.9, 8)
    a = make_run(tmp_path / "a", ttc, extra_pairs=2700, vehicle_s=72000.0)
    b = make_run(tmp_path / "b", ttc, extra_pairs=700, vehicle_s=36000.0)
    out = tmp_path / "compare.json"
    assert main(["compare", "--a", str(a), "--b", str(b), "--crashes", "ttc", "--out", str(out)]) == 0
    row = json.loads(out.read_text())["crashes"]["ttc"]
    assert (row["verdict_a"], row["verdict_b"]) == ("estimated", "estimated")
    assert row["rate_b"] == pytest.approx(2 * row["rate_a"]) and row["ratio"] == pytest.approx(2.0)
    assert row["low"] < 2.0 < row["high"]
    assert "Expected crashes per million veh-h (ttc" in capsys.readouterr().out


@pytest.mark.parametrize("ratio, text", [(1606.4, "1,600x"), (11940.0, "12,000x"), (0.5234, "0.52x"), (0.0, "0x"),
                                         (9.96, "10x")])
def test_multiples_of_the_reference_read_as_said(ratio, text):
    from sumo_ai2.report.crashes import times_text

    assert times_text(ratio) == text
