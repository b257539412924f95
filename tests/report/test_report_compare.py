"""sumo-ai2 compare: SSAM's t-test per measure and conflict rates per vehicle-hour, against closed forms."""

from __future__ import annotations

import json
import math

import numpy as np
import pandas as pd
import pytest
from scipy import special
from scipy import stats as sps

from sumo_ai2.cli import main
from sumo_ai2.report.compare import measure_tests, rate_tests, run_totals
from sumo_ai2.records.schema import HFTTC_FORMAT, NETWORK_FORMAT
from sumo_ai2.report.tables import conflicts_frame, write_conflicts, write_parquet
from sumo_ai2.stats import poisson_rates, welch


def hand_welch(a: np.ndarray, b: np.ndarray) -> tuple[float, float, float, float]:
    """Welch's t, Welch-Satterthwaite dof, two-sided p and the 95 % half-width of mean(a) - mean(b)."""
    va, vb = a.var(ddof=1) / a.size, b.var(ddof=1) / b.size
    se = math.sqrt(va + vb)
    dof = (va + vb) ** 2 / (va**2 / (a.size - 1) + vb**2 / (b.size - 1))
    t = (a.mean() - b.mean()) / se
    return t, dof, 2 * sps.t.sf(abs(t), dof), sps.t.ppf(0.975, dof) * se


def test_welch_matches_the_written_out_formula():
    a, b = np.array([3.1, 2.4, 4.0, 3.3, 2.9]), np.array([1.2, 2.8, 1.9, 2.2])
    t, dof, p, half = hand_welch(a, b)
    got = welch(a, b)
    assert got["diff"] == pytest.approx(a.mean() - b.mean())
    assert (got["t"], got["dof"], got["p"]) == pytest.approx((t, dof, p))
    assert (got["low"], got["high"]) == pytest.approx((got["diff"] - half, got["diff"] + half))
    assert math.isnan(welch([1.0], [2.0, 3.0])["p"]) and welch([1.0], [2.0, 3.0])["diff"] == -1.5
    assert math.isnan(welch([0.1] * 3, [0.3] * 3)["p"])  # two constant samples: nothing to test against
    assert welch([0.1] * 3, [0.2, 0.3, 0.4])["p"] > 0  # one constant side is fine


def test_poisson_rates_equal_exposure_is_a_fair_coin():
    # 3 against 9 events over equal exposure: p = 2 P(X >= 9), X ~ Binomial(12, 1/2)
    got = poisson_rates(3, 2.0, 9, 2.0)
    p = 2 * sum(special.comb(12, k) for k in range(9, 13)) / 2**12
    assert got["p"] == pytest.approx(p) and got["ratio"] == pytest.approx(3.0)
    assert (got["rate_a"], got["rate_b"]) == (1.5, 4.5)
    # Clopper-Pearson bounds of 9/12 from the beta quantiles, mapped to the rate ratio pi / (1 - pi)
    lo, hi = sps.beta.ppf(0.025, 9, 4), sps.beta.ppf(0.975, 10, 3)
    assert (got["low"], got["high"]) == pytest.approx((lo / (1 - lo), hi / (1 - hi)))


def test_poisson_rates_follow_exposure():
    # 3 events in 1 h against 9 in 3 h: equal rates, so the central p is 2 min(P(X <= 9), P(X >= 9)) capped at 1
    got = poisson_rates(3, 1.0, 9, 3.0)
    assert got["ratio"] == pytest.approx(1.0) and got["p"] == pytest.approx(1.0)
    # 7 events in 2 h against 15 in 3 h: at each end of the interval the binomial tail of the observed split
    # is 2.5 % (pi = r E_b / (E_a + r E_b) for a rate ratio r), the Clopper-Pearson definition
    got = poisson_rates(7, 2.0, 15, 3.0)
    assert got["ratio"] == pytest.approx((15 / 3) / (7 / 2))
    pi = lambda r: r * 3.0 / (2.0 + r * 3.0)  # noqa: E731
    assert sps.binom.sf(14, 22, pi(got["low"])) == pytest.approx(0.025)
    assert sps.binom.cdf(15, 22, pi(got["high"])) == pytest.approx(0.025)
    p0 = 3.0 / 5.0
    assert got["p"] == pytest.approx(min(1.0, 2 * min(sps.binom.cdf(15, 22, p0), sps.binom.sf(14, 22, p0))))
    # the central p agrees with the interval: p < 0.05 exactly when 1 lies outside it
    for c_a, e_a, c_b, e_b in [(1, 2.0, 4, 1.0), (2, 1.0, 9, 1.5), (12, 3.0, 3, 2.0), (0, 1.0, 5, 1.0)]:
        r = poisson_rates(c_a, e_a, c_b, e_b)
        assert (r["p"] < 0.05) == (not r["low"] <= 1.0 <= r["high"])
    assert poisson_rates(0, 1.0, 0, 1.0)["p"] == 1.0 and math.isnan(poisson_rates(0, 1.0, 0, 1.0)["ratio"])
    assert math.isnan(poisson_rates(1, 0.0, 2, 1.0)["p"])


def _events(make_rear_end, gaps_m: list[float], dv_mps: float = 2.0):
    """Rear-end conflicts with TTC = gap / dv [s]."""
    return [make_rear_end(k, g, 20.0 + dv_mps, 20.0, 10.0 + k) for k, g in enumerate(gaps_m)]


def test_measure_tests_compare_ttc_means(make_rear_end):
    a = conflicts_frame(_events(make_rear_end, [2.0, 4.0, 6.0]))  # TTC 1, 2, 3 s
    b = conflicts_frame(_events(make_rear_end, [4.0, 6.0, 8.0, 10.0]))  # TTC 2, 3, 4, 5 s
    table = measure_tests(a, b)
    row = table.loc["TTC"]
    assert (row["n_a"], row["n_b"]) == (3, 4)
    assert (row["mean_a"], row["mean_b"], row["difference"]) == pytest.approx((2.0, 3.5, 1.5))
    t, dof, p, _ = hand_welch(np.array([2.0, 3.0, 4.0, 5.0]), np.array([1.0, 2.0, 3.0]))
    assert (row["t"], row["dof"], row["p"]) == pytest.approx((t, dof, p))
    assert row["significant"] == (p < 0.05)
    assert table.loc["PET", "n_a"] == 0 and math.isnan(table.loc["PET", "p"])  # rear-ends have no PET
    assert {"min_hfttc_s_average", "min_hfttc_s_last-step"} <= set(table.index)
    only = measure_tests(a, b, max_ttc_s=2.5).loc["TTC"]  # SSAM's conflict definition: TTC <= 2.5 s
    assert (only["n_a"], only["n_b"], only["mean_a"], only["mean_b"]) == (2, 1, 1.5, 2.0)


def _network(vehicle_s: list[float], conflicts: list[int], tet_s: list[float]) -> pd.DataFrame:
    """A network.parquet-shaped table: one row per (edge, lane, bin)."""
    n = len(vehicle_s)
    return pd.DataFrame({
        "edge": ["e"] * n, "lane": ["e_0"] * n, "bin": range(n), "t_begin_s": 0.0, "t_end_s": 60.0,
        "vehicles": 10, "vehicle_seconds": vehicle_s, "conflicts": conflicts, "conflicts_rear_end": conflicts,
        "conflicts_lane_change": 0, "conflicts_crossing": 0, "conflicts_ttc_le_1.5s": 0,
        "tet_s": tet_s, "tit_s2": 0.0, "expected_tet_s": 0.0,
    })


def test_rate_tests_pool_counts_and_test_runs(make_rear_end):
    runs_a = [run_totals(_network([3600.0, 3600.0], [2, 3], [1.0, 1.0])),  # 5 conflicts in 2 h
              run_totals(_network([7200.0], [4], [3.0]))]  # 4 in 2 h
    runs_b = [run_totals(_network([3600.0], [6], [2.0])), run_totals(_network([3600.0], [8], [1.0]))]  # 14 in 2 h
    table = rate_tests(runs_a, runs_b)
    row = table.loc["conflicts"]
    assert (row["total_a"], row["total_b"]) == (9, 14)
    assert (row["rate_a"], row["rate_b"]) == pytest.approx((9 / 4, 14 / 2))
    assert row["p"] == pytest.approx(poisson_rates(9, 4.0, 14, 2.0)["p"])
    _, _, p_runs, _ = hand_welch(np.array([6.0, 8.0]), np.array([2.5, 2.0]))
    assert row["p_runs"] == pytest.approx(p_runs)
    assert table.loc["tet_s", "rate_b"] == pytest.approx(3.0 / 2) and math.isnan(table.loc["tet_s", "p"])


def _run_folder(path, events, network: pd.DataFrame):
    path.mkdir()
    write_conflicts(events, path / "conflicts.parquet")
    write_parquet(path / "network.parquet", network, NETWORK_FORMAT)
    return path


def test_compare_command(tmp_path, make_rear_end, capsys):
    a = _run_folder(tmp_path / "a", _events(make_rear_end, [2.0, 4.0, 6.0]), _network([3600.0], [3], [1.0]))
    b = _run_folder(tmp_path / "b", _events(make_rear_end, [4.0, 6.0, 8.0, 10.0]), _network([3600.0], [4], [2.0]))
    out = tmp_path / "compare.json"
    assert main(["compare", "--a", str(a), "--b", str(b), "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "| TTC | 3 | 2.000 | 4 | 3.500 | 1.500 |" in printed
    assert "| conflicts | 3 | 4 | 3.000 | 4.000 | 1.333 |" in printed
    doc = json.loads(out.read_text())
    assert doc["measures"]["TTC"]["difference"] == pytest.approx(1.5)
    assert doc["measures"]["PET"]["p"] is None  # NaN is null in the JSON
    assert doc["rates"]["conflicts"]["p"] == pytest.approx(poisson_rates(3, 1.0, 4, 1.0)["p"])


def test_a_run_without_conflicts_compares(tmp_path, make_rear_end):
    a = conflicts_frame([])  # typed but empty: no min_hfttc_s_* columns at all
    b = conflicts_frame(_events(make_rear_end, [4.0, 6.0]))
    table = measure_tests(a, b)
    assert table.loc["TTC", "n_a"] == 0 and table.loc["TTC", "n_b"] == 2 and math.isnan(table.loc["TTC", "p"])
    assert "min_hfttc_s_average" in table.index  # B's HF-TTC columns are kept
    rates = rate_tests([run_totals(_network([3600.0], [0], [0.0]))], [run_totals(_network([3600.0], [2], [1.0]))])
    assert rates.loc["conflicts", "ratio"] == math.inf and rates.loc["tet_s", "ratio"] == math.inf


def test_compare_rejects_a_folder_without_tables(tmp_path, make_rear_end, capsys):
    a = _run_folder(tmp_path / "a", _events(make_rear_end, [2.0]), _network([3600.0], [1], [0.0]))
    empty = tmp_path / "empty"
    empty.mkdir()
    assert main(["compare", "--a", str(a), "--b", str(empty)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "empty/conflicts.parquet: missing" in err
    foreign = _run_folder(tmp_path / "foreign", _events(make_rear_end, [2.0]), _network([3600.0], [1], [0.0]))
    write_parquet(foreign / "network.parquet", _network([3600.0], [1], [0.0]), HFTTC_FORMAT)
    assert main(["compare", "--a", str(a), "--b", str(foreign)]) == 2
    err = capsys.readouterr().err.strip()
    assert "foreign/network.parquet: sumo_ai2_format is 'hfttc/1', expected 'network/1'" in err
    assert main(["compare", "--a", str(a), "--b", str(a), "--max-ttc", "0"]) == 2
    assert "--max-ttc: 0.0 is not a positive time" in capsys.readouterr().err
    assert main(["compare", "--a", str(a), "--b", str(a), "--out", str(tmp_path)]) == 2  # a folder
    assert "not a file path in an existing folder" in capsys.readouterr().err
