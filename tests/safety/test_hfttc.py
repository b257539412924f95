"""HF-TTC: closed forms, levels, invariance, and a brute-force sweep at 1e-3 s."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from sumo_ai2.safety import default_thresholds, hf_ttc

DT = 0.1
T = np.arange(51) * DT


def straight(x0, y0, vx, vy, t=T):
    return np.stack([x0 + vx * t, y0 + vy * t], -1)


def host_path(x0, y0, v, psi, t=T):
    xy = straight(x0, y0, v * np.cos(psi), v * np.sin(psi), t)
    return np.concatenate([xy, np.full(t.shape + (1,), psi)], -1)


def test_rear_end_is_gap_over_closing_speed():
    host = host_path(0, 0, 25.0, 0.0)
    ambient = straight(40.0, 0.3, 15.0, 0.0)[None]
    r_long, r_lat = default_thresholds(4.5, 1.8, 4.5, 1.8)
    ttc = hf_ttc(host, ambient, DT, r_long, r_lat)
    assert ttc.shape == (1,)
    assert ttc[0] == pytest.approx((40.0 - r_long) / 10.0, abs=1e-9)  # centre gap minus lengths


def test_breach_time_is_not_rounded_to_the_grid():
    host = host_path(0, 0, 20.0, 0.0)
    ambient = straight(10.0 + 4.5 + 0.37, 0.0, 10.0, 0.0)[None]
    assert hf_ttc(host, ambient, DT, 4.5, 1.8)[0] == pytest.approx(1.037, abs=1e-9)


def test_parallel_lanes_never_conflict():
    host = host_path(0, 0, 25.0, 0.0)
    ambient = np.stack([straight(-30.0, 3.5, 35.0, 0.0), straight(5.0, -3.5, 25.0, 0.0)])
    assert np.isinf(hf_ttc(host, ambient, DT, 4.5, 1.8)).all()


def test_perpendicular_crossing_at_known_speeds():
    host = host_path(0, 0, 10.0, 0.0)  # east at 10 m/s
    ambient = straight(30.0, -30.0, 0.0, 10.0)[None]  # north at 10 m/s
    # |dx| = |30 - 10 t| <= 3 and |dy| = |-30 + 10 t| <= 3  ->  t = 2.7 s
    assert hf_ttc(host, ambient, DT, 3.0, 3.0)[0] == pytest.approx(2.7, abs=1e-9)


def test_already_overlapping_is_zero_and_modes_are_independent():
    host = host_path(0, 0, 20.0, 0.0)
    modes = np.stack([straight(2.0, 0.5, 20.0, 0.0), straight(30.0, 0.0, 20.0, 0.0),
                      straight(30.0, 0.0, 10.0, 0.0)])
    ttc = hf_ttc(host, modes, DT, 4.5, 1.8)
    assert ttc[0] == 0.0 and np.isinf(ttc[1]) and ttc[2] == pytest.approx(2.55, abs=1e-9)


def test_lateral_cut_in_is_caught_between_samples():
    host = host_path(0, 0, 20.0, 0.0)
    ambient = straight(10.0, 3.5, 20.0, -1.0)[None]  # 10 m ahead, drifting in at 1 m/s
    assert hf_ttc(host, ambient, DT, 12.0, 1.8)[0] == pytest.approx(1.7, abs=1e-9)


def test_different_levels_never_conflict():
    host = host_path(0, 0, 20.0, 0.0)
    ambient = straight(30.0, -30.0, 0.0, 20.0)[None]  # crossing the host's path on a bridge
    assert np.isfinite(hf_ttc(host, ambient, DT, 3.0, 3.0))[0]
    assert np.isinf(hf_ttc(host, ambient, DT, 3.0, 3.0, dz_m=6.5))[0]
    assert np.isfinite(hf_ttc(host, ambient, DT, 3.0, 3.0, dz_m=0.4))[0]


def test_batched_shapes_hosts_behaviours_modes():
    rng = np.random.default_rng(0)
    host = np.concatenate([rng.normal(size=(5, 3, 51, 2)), np.zeros((5, 3, 51, 1))], -1)
    ambient = rng.normal(size=(5, 3, 8, 6, 51, 2))
    out = hf_ttc(host[:, :, None], ambient, DT, np.full((5, 1, 8, 1), 4.5), 1.8)
    assert out.shape == (5, 3, 8, 6)
    one = hf_ttc(host[2, 1], ambient[2, 1, 4], DT, 4.5, 1.8)
    np.testing.assert_array_equal(out[2, 1, 4], one)


def test_bad_input_names_the_argument():
    host = host_path(0, 0, 20.0, 0.0)
    with pytest.raises(ValueError, match="ambient"):
        hf_ttc(host, straight(0, 0, 1, 0)[None, :30], DT, 4.5, 1.8)
    with pytest.raises(ValueError, match="host"):
        hf_ttc(host[:, :2], straight(0, 0, 1, 0)[None], DT, 4.5, 1.8)
    bad = straight(0, 0, 1, 0)[None].copy()
    bad[0, 3, 1] = np.nan
    with pytest.raises(ValueError, match="ambient"):
        hf_ttc(host, bad, DT, 4.5, 1.8)
    with pytest.raises(ValueError, match="r_lat_m"):
        hf_ttc(host, straight(0, 0, 1, 0)[None], DT, 4.5, np.nan)


# ---- brute force: closed-form arcs, swept at 1e-3 s with a separating-axis rectangle test ----------------

def arc_pose(x0, y0, psi0, v, w, t):
    """Pose on a constant-speed, constant-yaw-rate arc (w may be 0)."""
    psi = psi0 + w * t
    if abs(w) < 1e-9:
        return x0 + v * np.cos(psi0) * t, y0 + v * np.sin(psi0) * t, psi
    return x0 + v / w * (np.sin(psi) - np.sin(psi0)), y0 - v / w * (np.cos(psi) - np.cos(psi0)), psi


def corners(x, y, psi, length, width):
    u = np.array([np.cos(psi), np.sin(psi)])
    w = np.array([-np.sin(psi), np.cos(psi)])
    c = np.array([x, y])
    return np.array([c + sx * length / 2 * u + sy * width / 2 * w for sx in (-1, 1) for sy in (-1, 1)])


def sat_overlap(box_a, box_b, axes):
    for n in axes:
        pa, pb = box_a @ n, box_b @ n
        if pa.max() < pb.min() or pb.max() < pa.min():
            return False
    return True


def brute_force(host, amb, r_long, r_lat, amb_size=(0.0, 0.0), horizon=5.0):
    """First t on a 1e-3 s grid where the host safety box (2 r_long x 2 r_lat) meets the ambient box."""
    for t in np.arange(0.0, horizon + 1e-9, 1e-3):
        hx, hy, hpsi = arc_pose(*host, t)
        ax, ay, apsi = arc_pose(*amb, t)
        box_h = corners(hx, hy, hpsi, 2 * r_long, 2 * r_lat)
        box_a = corners(ax, ay, apsi, *amb_size)
        axes = [np.array([np.cos(a), np.sin(a)]) for a in (hpsi, hpsi + np.pi / 2, apsi, apsi + np.pi / 2)]
        if sat_overlap(box_h, box_a, axes):
            return t
    return np.inf


def sample(pose_args, t=T):
    x, y, psi = arc_pose(*pose_args, t)
    return np.stack([x, y, psi], -1)


@pytest.mark.parametrize("seed", range(12))
def test_agrees_with_brute_force_sweep_with_yaw_rates(seed):
    rng = np.random.default_rng(seed)
    host = (0.0, 0.0, rng.uniform(-np.pi, np.pi), rng.uniform(5, 30), rng.uniform(-0.3, 0.3))
    # place the ambient near the host's path so that many cases breach
    hx, hy, _ = arc_pose(*host, rng.uniform(1.0, 4.0))
    amb = (hx + rng.normal(0, 15), hy + rng.normal(0, 15), rng.uniform(-np.pi, np.pi), rng.uniform(0, 25),
           rng.uniform(-0.3, 0.3))
    r_long, r_lat = rng.uniform(2.5, 6.0), rng.uniform(1.0, 2.5)
    got = hf_ttc(sample(host), sample(amb)[None, :, :2], DT, r_long, r_lat)[0]
    want = brute_force(host, amb, r_long, r_lat)
    if np.isinf(want):
        assert np.isinf(got) or got > 4.9
    else:
        assert got == pytest.approx(want, abs=0.01)


def test_equals_box_overlap_for_aligned_vehicles():
    """With the ambient heading equal to the host's, the thresholds from sizes mean overlapping boxes."""
    host = (0.0, 0.0, 0.3, 22.0, 0.0)
    amb = (25.0, 9.0, 0.3, 12.0, 0.0)
    size_h, size_a = (4.6, 1.9), (12.0, 2.5)
    r_long, r_lat = default_thresholds(size_h[0], size_h[1], *size_a)
    got = hf_ttc(sample(host), sample(amb)[None, :, :2], DT, r_long, r_lat)[0]
    # brute force with both real boxes (host box of its own size, not the inflated one)
    want = np.inf
    for t in np.arange(0.0, 5.0, 1e-3):
        bh = corners(*arc_pose(*host, t), *size_h)
        ba = corners(*arc_pose(*amb, t), *size_a)
        axes = [np.array([np.cos(a), np.sin(a)]) for a in (0.3, 0.3 + np.pi / 2)]
        if sat_overlap(bh, ba, axes):
            want = t
            break
    assert np.isfinite(want)
    assert got == pytest.approx(want, abs=2e-3)


@settings(max_examples=60, deadline=None, derandomize=True)
@given(dx=st.floats(-1e3, 1e3), dy=st.floats(-1e3, 1e3), theta=st.floats(-np.pi, np.pi),
       seed=st.integers(0, 10_000))
def test_invariant_under_translation_and_rotation(dx, dy, theta, seed):
    rng = np.random.default_rng(seed)
    host = sample((0.0, 0.0, rng.uniform(-3, 3), rng.uniform(5, 30), rng.uniform(-0.2, 0.2)))
    amb = np.stack([sample((rng.normal(0, 30), rng.normal(0, 30), rng.uniform(-3, 3), rng.uniform(0, 30),
                            rng.uniform(-0.2, 0.2)))[:, :2] for _ in range(4)])
    base = hf_ttc(host, amb, DT, 4.5, 1.8)
    c, s = np.cos(theta), np.sin(theta)
    rot = np.array([[c, -s], [s, c]])
    host2 = np.concatenate([host[:, :2] @ rot.T + [dx, dy], host[:, 2:] + theta], -1)
    amb2 = amb @ rot.T + [dx, dy]
    moved = hf_ttc(host2, amb2, DT, 4.5, 1.8)
    finite = np.isfinite(base)
    np.testing.assert_array_equal(finite, np.isfinite(moved))
    np.testing.assert_allclose(moved[finite], base[finite], atol=1e-6)


def test_gathered_rows_match_the_broadcast_kernel():
    """hf_ttc_rows (shared host paths, gathered pair-modes) equals hf_ttc on the same pairs spelled out."""
    from sumo_ai2.safety.hfttc import hf_ttc_rows

    rng = np.random.default_rng(3)
    t = np.arange(21) * 0.1
    host = np.stack([np.stack([v * t, np.zeros_like(t), np.full_like(t, h)], -1)
                     for v, h in [(20.0, 0.0), (10.0, 0.1), (30.0, -0.05)]])  # (3, 21, 3)
    rows = rng.integers(0, 3, 40)
    start = rng.uniform([-10, -4], [60, 4], (40, 2))
    vel = rng.uniform([-5, -1], [25, 1], (40, 2))
    amb = start[:, None] + vel[:, None] * t[:, None]  # (40, 21, 2)
    r_long, r_lat = rng.uniform(4, 6, 40), rng.uniform(1.6, 2.2, 40)
    got = hf_ttc_rows(host, rows, amb, r_long, r_lat, 0.1)
    want = hf_ttc(host[rows], amb[:, None], 0.1, r_long[:, None], r_lat[:, None])[:, 0]
    assert np.isfinite(want).sum() > 5
    np.testing.assert_array_equal(got, want)
