"""HF-TTC / HF-ITTC distributions, exposure measures and PET from paths."""

import numpy as np
import pytest

from sumo_ai2.safety import atoms, cdf, expected_tet, hf_ittc, p_conflict, pet_from_paths, pmf, tet, tit

TTC = np.array([1.5, 3.0, np.inf, 1.5])
P = np.array([0.1, 0.3, 0.4, 0.2])


def test_ittc_is_inverse_with_inf_and_zero():
    np.testing.assert_allclose(hf_ittc([2.0, np.inf, 0.0]), [0.5, 0.0, np.inf])


def test_cdf_is_a_weighted_step_function():
    np.testing.assert_allclose(cdf(TTC, P, [0.0, 1.5, 2.9, 3.0, 5.0]), [0.0, 0.3, 0.3, 0.6, 0.6])
    # HF-ITTC CDF: values 2/3, 1/3, 0, 2/3
    np.testing.assert_allclose(cdf(hf_ittc(TTC), P, [0.0, 0.5, 1.0]), [0.4, 0.7, 1.0])


def test_pmf_bins_and_p_conflict():
    np.testing.assert_allclose(pmf(TTC, P, [0.0, 1.0, 2.0, 3.0, 4.0]), [0.0, 0.3, 0.0, 0.3])
    assert p_conflict(TTC, P, 5.0) == pytest.approx(0.6)
    assert p_conflict(TTC, P, 2.0) == pytest.approx(0.3)
    assert p_conflict(TTC, P, np.inf) == pytest.approx(0.6)  # the mode without a breach (0.4) never counts


def test_atoms_merge_equal_values():
    x, m = atoms(TTC, P)
    np.testing.assert_allclose(x, [1.5, 3.0, np.inf])
    np.testing.assert_allclose(m, [0.3, 0.3, 0.4])


def test_batched_cdf_shape_and_mismatch():
    assert cdf(np.ones((4, 3, 6)), np.full((4, 3, 6), 1 / 6), np.linspace(0, 5, 11)).shape == (4, 3, 11)
    with pytest.raises(ValueError, match="prob"):
        cdf(np.ones(6), np.ones(5), [1.0])


def test_tet_tit_by_hand():
    ttc = np.array([5.0, 2.5, 1.0, np.inf, 0.5, np.nan, 3.0])
    assert tet(ttc, 0.1, 3.0) == pytest.approx(0.4)  # 2.5, 1.0, 0.5, 3.0
    assert tit(ttc, 0.1, 3.0) == pytest.approx((0.5 + 2.0 + 2.5 + 0.0) * 0.1)
    assert expected_tet([0.2, 0.5, 1.0], 0.1) == pytest.approx(0.17)
    with pytest.raises(ValueError, match="p_below"):
        expected_tet([1.5], 0.1)


def test_pet_perpendicular_crossing():
    t = np.arange(51) * 0.1
    a = np.stack([-20 + 10 * t, np.zeros_like(t)], -1)  # passes (0, 0) at t = 2.0
    b = np.stack([np.zeros_like(t), -40 + 10 * t], -1)  # passes (0, 0) at t = 4.0
    # a's rear clears at 2.0 + 2.25/10; b's front arrives at 4.0 - 2.25/10
    assert pet_from_paths(a, b, 0.1, 4.5, 4.5) == pytest.approx(2.0 - 0.45)
    assert pet_from_paths(b, a, 0.1, 4.5, 4.5) == pytest.approx(2.0 - 0.45)


def test_pet_following_is_na():
    t = np.arange(51) * 0.1
    a = np.stack([10 * t, np.zeros_like(t)], -1)
    b = np.stack([-20 + 10 * t, np.zeros_like(t)], -1)
    assert np.isnan(pet_from_paths(a, b, 0.1, 4.5, 4.5))
    batch = pet_from_paths(np.stack([a, a]), np.stack([b, b]), 0.1, 4.5, 4.5)
    assert batch.shape == (2,) and np.isnan(batch).all()
