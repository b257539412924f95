"""The safety indicators against hand-computed closed forms."""

from __future__ import annotations

import numpy as np
import pytest

from sumo_ai2.calibration.indicators import (
    Trace, count_episodes, drac_mps2, indicators, ks, samples, time_gap_s, ttc_s,
)


def test_a_follower_closing_at_constant_speed():
    # gap 30 m closing at 5 m/s (20 against 15 m/s): 0.5 m per 0.1 s frame, TTC = gap / 5, DRAC = 25 / (2 gap)
    n = 40
    gap = 30.0 - 0.5 * np.arange(n)
    vf, vl = np.full(n, 20.0), np.full(n, 15.0)
    np.testing.assert_allclose(ttc_s(gap, vf, vl), gap / 5.0)
    np.testing.assert_allclose(drac_mps2(gap, vf, vl), 25.0 / (2.0 * gap))
    ind = indicators([Trace(gap, vf, vl, False)])
    exposed = int(np.sum(gap / 5.0 <= 3.0))  # gap <= 15 m: frames 30..39
    assert exposed == 10
    veh_h = n * 0.1 / 3600.0
    assert ind["ttc3_episodes_per_veh_h"] == pytest.approx(1 / veh_h)
    assert ind["tet3_s_per_veh_h"] == pytest.approx(exposed * 0.1 / veh_h)
    assert ind["pairs_min_ttc_le_3_share"] == 1.0
    assert ind["min_ttc_s"]["q50"] == pytest.approx(gap[-1] / 5.0)
    assert ind["drac_gt_3_frames_per_veh_h"] == pytest.approx(np.sum(25.0 / (2 * gap) > 3.0) / veh_h)
    np.testing.assert_allclose(samples([Trace(gap, vf, vl, False)]).time_gap_s, gap / 20.0)


def test_opening_gaps_and_overlaps_have_no_ttc():
    gap = np.array([10.0, 10.0, -1.0, 0.0])
    vf, vl = np.array([10.0, 15.0, 20.0, 20.0]), np.array([12.0, 15.0, 10.0, 10.0])
    assert np.isinf(ttc_s(gap, vf, vl)).all()  # opening, equal speeds, overlap, touching
    assert (drac_mps2(gap, vf, vl) == 0).all()


def test_an_episode_split_by_one_frame_is_two_episodes():
    assert count_episodes(np.array([True, True, False, True, True])) == 2
    assert count_episodes(np.array([False, True, True, True, False])) == 1
    assert count_episodes(np.array([], dtype=bool)) == 0
    # the same through the indicators: TTC 2 s, 2 s, 4 s, 2 s, 2 s
    gap = np.array([10.0, 10.0, 20.0, 10.0, 10.0])
    ind = indicators([Trace(gap, np.full(5, 10.0), np.full(5, 5.0), False)])
    veh_h = 5 * 0.1 / 3600.0
    assert ind["ttc3_episodes_per_veh_h"] == pytest.approx(2 / veh_h)
    assert ind["tet3_s_per_veh_h"] == pytest.approx(0.4 / veh_h)


def test_time_gap_is_defined_from_5_mps():
    out = time_gap_s(np.array([10.0, 10.0, 10.0]), np.array([5.0, 4.99, 10.0]))
    assert out[0] == pytest.approx(2.0) and np.isnan(out[1]) and out[2] == pytest.approx(1.0)


def test_a_pair_that_never_closes_has_an_infinite_minimum_ttc():
    never = Trace(np.full(10, 20.0), np.full(10, 10.0), np.full(10, 12.0), False)
    closing = Trace(np.full(10, 20.0), np.full(10, 12.0), np.full(10, 10.0), False)  # TTC 10 s
    s = samples([never, closing])
    assert np.isinf(s.min_ttc_s[0]) and s.min_ttc_s[1] == pytest.approx(10.0)
    ind = indicators([never, closing, closing, closing])  # q10 between two 10 s pairs, q90 next to inf
    assert ind["min_ttc_s"]["q10"] == pytest.approx(10.0) and ind["pairs_min_ttc_le_3_share"] == 0.0
    assert ind["min_ttc_s"]["q50"] == pytest.approx(10.0)


def test_ks_statistic_closed_forms():
    assert ks(np.array([1.0, 2.0, 3.0, 4.0]), np.array([3.0, 4.0, 5.0, 6.0])) == pytest.approx(0.5)
    assert ks(np.array([1.0, 2.0]), np.array([10.0, 20.0])) == pytest.approx(1.0)
    assert ks(np.array([1.0, 2.0, 3.0]), np.array([3.0, 2.0, 1.0])) == pytest.approx(0.0)
    assert ks(np.array([1.0, np.inf]), np.array([1.0, np.inf])) == pytest.approx(0.0)
    assert ks(np.zeros(0), np.ones(3)) is None


def test_spacing_rmspe_only_on_simulated_traces():
    real = Trace(np.full(4, 10.0), np.full(4, 10.0), np.full(4, 10.0), False)
    sim = Trace(np.full(4, 10.0), np.full(4, 10.0), np.full(4, 10.0), False, np.array([0.1, -0.1, 0.1, -0.1]))
    assert "rmspe_spacing" not in indicators([real])
    assert indicators([sim])["rmspe_spacing"] == pytest.approx(0.1)


def test_quantile_equals_numpy_on_finite_values_and_is_inf_next_to_inf():
    from sumo_ai2.calibration.indicators import quantile

    x = np.array([3.0, 1.0, 2.0, 7.5])
    for q in (0.0, 0.1, 0.5, 0.9, 1.0):
        assert quantile(x, q) == pytest.approx(np.quantile(x, q))
    assert quantile(np.array([1.0, 2.0, np.inf]), 0.5) == 2.0
    assert np.isinf(quantile(np.array([1.0, 2.0, np.inf]), 0.6))

