"""Pieces of one analysis step: the beyond-horizon search and the same-level neighbour selection."""

import numpy as np
import pytest

from sumo_ai2.analysis.live_scenes import nearest_on_level
from sumo_ai2.analysis.step import _extend_breaches
from sumo_ai2.clock import DT_S

T = np.arange(51) * DT_S


def straight(x0, v):
    return np.stack([x0 + v * T, np.zeros_like(T)], -1)


def test_a_breach_after_the_horizon_is_found_by_the_extension():
    """Host at 20 m/s, a stopped car 140 m ahead: (140 - 4.5) / 20 = 6.775 s, past the 5 s horizon."""
    modes = np.zeros((1, 1, 3, 2, 51, 2))
    modes[0, 0, 1, :] = straight(140.0, 0.0)  # slot 1: stopped ahead (both modes)
    modes[0, 0, 2, :] = straight(140.0, 0.0)  # slot 2: the same, but padding (not a real agent)
    ttc = np.full((1, 1, 3, 2), np.inf)
    r_long, r_lat = np.full((1, 3), 4.5), np.full((1, 3), 1.8)
    valid = np.array([[False, True, False]])
    host = np.concatenate([np.concatenate([straight(0.0, 20.0), straight(0.0, 20.0)[1:21] + [100.0, 0]]),
                           np.zeros((71, 1))], -1)[None, None]  # (1, 1, 71, 3) [x, y, heading]
    _extend_breaches(ttc, host, modes, r_long, r_lat, 20, valid)
    np.testing.assert_allclose(ttc[0, 0, 1], (140.0 - 4.5) / 20.0, atol=1e-9)
    assert np.isinf(ttc[0, 0, 2]).all() and np.isinf(ttc[0, 0, 0]).all()


def test_pairs_that_cannot_reach_each_other_are_not_extended():
    plans = np.concatenate([straight(0.0, 20.0), np.zeros((51, 1)), np.full((51, 1), 20.0)], -1)[None, None]
    modes = np.zeros((1, 1, 2, 1, 51, 2))
    modes[0, 0, 1, 0] = straight(2000.0, 0.0)
    ttc = np.full((1, 1, 2, 1), np.inf)
    host = plans[..., :3]
    _extend_breaches(ttc, np.concatenate([host, host[:, :, -20:]], axis=-2), modes, np.full((1, 2), 4.5),
                     np.full((1, 2), 1.8), 20, np.array([[False, True]]))
    assert np.isinf(ttc).all()


@pytest.mark.parametrize("seed", range(5))
def test_nearest_on_level_matches_brute_force(seed):
    rng = np.random.default_rng(seed)
    xyz = np.column_stack([rng.uniform(0, 300, 80), rng.uniform(-20, 20, 80), rng.choice([0.0, 8.0], 80)])
    hosts = rng.choice(80, 10, replace=False)
    agents = nearest_on_level(xyz, hosts, 60.0, 3.0, 4)
    for s, h in enumerate(hosts):
        d = np.hypot(*(xyz[:, :2] - xyz[h, :2]).T)
        ok = (d <= 60.0) & (np.abs(xyz[:, 2] - xyz[h, 2]) <= 3.0)
        ok[h] = False
        want = [i for i in np.argsort(d, kind="stable") if ok[i]][:4]
        got = [i for i in agents[s, 1:] if i >= 0]
        assert agents[s, 0] == h and sorted(got) == sorted(want)
        assert all(xyz[i, 2] == xyz[h, 2] for i in got)  # never a vehicle on the other level


def test_exposure_uses_the_leader_ttc_and_p_below_ttc_star():
    from types import SimpleNamespace

    from sumo_ai2.analysis.config import AnalysisConfig
    from sumo_ai2.analysis.observe import exposure

    inf = np.inf
    res = SimpleNamespace(
        behaviours=("last_step", "average"),
        lon_m=np.array([[0.0, 20.0, -15.0]]), lat_m=np.array([[0.0, 0.3, 0.0]]),
        ttc_s=np.array([[inf, 2.0, 1.0]]),  # the follower behind (1.0 s) is not the host's leader
        hfttc_s=np.array([[[[inf, inf], [inf, inf], [inf, inf]], [[inf, inf], [1.0, 4.0], [inf, 0.5]]]]),
        prob=np.full((1, 2, 3, 2), 0.5) * np.array([1.0, 1.0]) + np.array([[[[0, 0], [-0.2, 0.2], [0, 0]]] * 2]),
    )
    scenes = SimpleNamespace(batch=SimpleNamespace(ambient_mask=np.array([[False, True, True]])))  # slot 0: the host
    band = np.full((1, 3), 1.8)
    ttc, p = exposure(res, scenes, band, AnalysisConfig.of(ttc_threshold_s=3.0))
    assert ttc[0] == 2.0
    assert p[0] == pytest.approx(0.5)  # slot 2 under "average": mode 2 (p 0.5) at 0.5 s; slot 1: 0.3 at 1.0 s
    _, p5 = exposure(res, scenes, band, AnalysisConfig.of(ttc_threshold_s=5.0, hf_ttc_threshold_s=3.0))
    assert p5[0] == pytest.approx(1.0)  # slot 1: both modes (1.0 s and 4.0 s) are below TTC* = 5 s


def _lane(rng, x0, y0, bend: str, n: int = 401) -> np.ndarray:
    """(n, 2) centreline samples 1 m apart from 50 m behind (x0, y0) along +x: straight, or turning at a random
    station into an arc of random radius and side (``arc``), or by a corner of 0.2-0.5 rad (``kink``)."""
    sigma = np.arange(n - 1, dtype=float)
    start = rng.uniform(30.0, 250.0)
    if bend == "arc":
        theta = np.maximum(sigma - start, 0.0) / (rng.choice([-1, 1]) * rng.uniform(40.0, 300.0))
    elif bend == "kink":
        theta = np.where(sigma >= start, rng.choice([-1, 1]) * rng.uniform(0.2, 0.5), 0.0)
    else:
        theta = np.zeros(n - 1)
    steps = np.stack([np.cos(theta), np.sin(theta)], -1)
    return np.array([x0 - 50.0, y0]) + np.concatenate([np.zeros((1, 2)), np.cumsum(steps, axis=0)])


@pytest.mark.parametrize("lanes", [None, "straight", "arc", "kink"])
@pytest.mark.parametrize("seed", range(3))
def test_pruning_the_extension_loses_no_breach(seed, lanes):
    """Extending every pair-mode without a breach and extending only those :func:`~sumo_ai2.dynamics.reach.
    reachable` keeps give the same HF-TTC, for hosts that brake, speed up and turn, and ambient modes extended by
    their controls or along their slots' lanes (straight, bending into an arc, or with a corner), drifting
    across them; the filter drops most pair-modes where the lanes are straight."""
    from sumo_ai2.dynamics import LaneReference, extend_modes, rollout
    from sumo_ai2.dynamics.lane_extend import FramedLanes, lane_extension
    from sumo_ai2.dynamics.reach import reachable
    from sumo_ai2.safety import hf_ttc

    rng = np.random.default_rng(seed)
    s_, b_, n_, m_ = 24, 2, 6, 4
    x0 = np.zeros((s_, b_, 4))
    x0[..., 3] = rng.uniform(5, 35, (s_, b_))
    u = np.stack([rng.uniform(-3, 2, (s_, b_)), rng.uniform(-0.08, 0.08, (s_, b_))], -1)
    plans = rollout(x0, np.broadcast_to(u[:, :, None], (s_, b_, 70, 2)), DT_S)  # horizon + extension
    a0 = np.column_stack([rng.uniform(-40, 160, s_ * n_), rng.choice([-3.6, 0.0, 3.6], s_ * n_),
                          rng.uniform(-0.1, 0.1, s_ * n_), rng.uniform(0, 35, s_ * n_)]).reshape(s_, 1, n_, 1, 4)
    ua = np.stack([rng.uniform(-4, 2, (s_, b_, n_, m_)), rng.uniform(-0.1, 0.1, (s_, b_, n_, m_))], -1)
    modes = rollout(np.broadcast_to(a0, (s_, b_, n_, m_, 4)), np.broadcast_to(ua[..., None, :], ua.shape[:-1] + (50, 2)),
                    DT_S)[..., :2]
    r_long, r_lat = np.full((s_, n_), 4.6), np.full((s_, n_), 1.8)
    valid = np.ones((s_, n_), bool)
    valid[:, 0] = False
    host_ext = plans[..., :3]
    ttc = hf_ttc(host_ext[:, :, None, :51], modes, DT_S, r_long[:, None, :, None],
                 r_lat[:, None, :, None])
    ttc = np.where(valid[:, None, :, None], ttc, np.inf)
    pruned = ttc.copy()
    ref = None
    extended = extend_modes(modes, DT_S, 20)
    if lanes is not None:  # each slot's lane, from 50 m behind it at its lane centre
        k = s_ * n_
        centre = np.stack([_lane(rng, x, y, lanes) for x, y in a0[:, 0, :, 0, :2].reshape(-1, 2)])
        ref = LaneReference(1.0, centre, np.zeros(k), np.full(k, 3.6), rng.random(k) < 0.7, rng.random(k) < 0.7,
                            np.ones(k, bool))
        last = modes[..., -3:, :].reshape(-1, 3, 2)
        rows = np.broadcast_to(np.arange(s_)[:, None, None, None] * n_ + np.arange(n_)[None, None, :, None],
                               modes.shape[:4]).reshape(-1)
        along, used = lane_extension(last, ref.take(rows), DT_S, 20)
        assert used.any() and not used.all()  # both extensions occur
        tail = np.where(used[:, None, None], along, extended[..., 51:, :].reshape(-1, 20, 2))
        extended = np.concatenate([modes, tail.reshape(modes.shape[:4] + (20, 2))], axis=-2)
    framed = None if ref is None else FramedLanes(ref, np.arange(s_ * n_).reshape(s_, n_), np.zeros((s_, 2)),
                                                  np.zeros(s_))
    _extend_breaches(pruned, host_ext, modes, r_long, r_lat, 20, valid, framed)
    full = hf_ttc(host_ext[:, :, None], extended, DT_S, r_long[:, None, :, None],
                  r_lat[:, None, :, None])
    full = np.where(valid[:, None, :, None], full, np.inf)
    assert np.isfinite(full).sum() > np.isfinite(ttc).sum()  # some breaches lie past the horizon
    np.testing.assert_allclose(pruned, full, atol=1e-9)
    kept = reachable(ttc, host_ext, modes, r_long, r_lat, 20, DT_S, valid, None if framed is None else framed.bend())
    # the lane bound holds for the whole stored lane: a lane bending into an arc anywhere ahead keeps most
    share = kept.sum() / (np.isinf(ttc) & valid[:, None, :, None]).sum()
    assert share < {None: 0.1, "straight": 0.15, "kink": 0.5, "arc": 1.0}[lanes]


def test_oncoming_vehicles_passing_in_narrow_lanes_are_no_collision():
    """A car and an oncoming bus 2.0 m apart sideways in their own lanes (narrower than both half widths, 2.15 m):
    without the cap the |dy| test reads their passing as a collision when they meet, HF-TTC = (gap - r_long) /
    (v_1 + v_2); with the oncoming cap (0.9 x 2.0 = 1.8 m) they pass, as SUMO moves them."""
    from types import SimpleNamespace

    from sumo_ai2.analysis.step import _oncoming_cap
    from sumo_ai2.safety import default_thresholds, hf_ttc

    t = np.arange(51) * 0.1
    v_car, v_bus, gap0 = 10.0, 8.0, 60.0
    host = np.stack([v_car * t, np.zeros_like(t), np.zeros_like(t)], axis=-1)  # along +x
    bus = np.stack([gap0 - v_bus * t, np.full_like(t, 2.0)], axis=-1)  # the other way, 2.0 m to the left
    r_long, r_lat = default_thresholds(4.5, 1.8, 12.0, 2.5)
    assert r_lat == pytest.approx(2.15)
    bus = bus[None]  # one mode (M=1, T, 2)
    plain = float(hf_ttc(host, bus, 0.1, r_long, r_lat)[0])
    assert plain == pytest.approx((gap0 - r_long) / (v_car + v_bus), abs=1e-6)
    batch = SimpleNamespace(hist_xy=np.array([[[[0.0, 0.0]], [[gap0, 2.0]]]]))  # (S=1, N=2, T=1, 2)
    capped = _oncoming_cap(np.array([[r_lat, r_lat]]), batch, np.array([[False, True]]))
    assert capped[0, 1] == pytest.approx(1.8) and capped[0, 0] == pytest.approx(r_lat)
    assert np.isinf(hf_ttc(host, bus, 0.1, r_long, capped[0, 1])[0])
