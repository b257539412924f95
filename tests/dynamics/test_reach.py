"""The extension filter's bounds (sumo_ai2/dynamics/reach.py): every extended path stays within its bound of
its straight line, and the bounds are not vacuous."""

import numpy as np
import pytest

from sumo_ai2.dynamics.extend import extension
from sumo_ai2.dynamics.lane_extend import lane_extension
from sumo_ai2.dynamics.lane_follow import LaneReference
from sumo_ai2.dynamics.reach import lane_bend, mode_lines

DT, E = 0.1, 20
K = 3000


def _modes(rng, k: int, heading=None) -> np.ndarray:
    """(k, 3, 2) last three positions of modes with random speed, acceleration (past the clipping bounds too),
    yaw rate and heading, ending near the origin."""
    v = rng.uniform(0.0, 35.0, k)
    a = rng.uniform(-12.0, 8.0, k)
    w = rng.uniform(-1.5, 1.5, k) * rng.choice([0.0, 0.02, 1.0], k)
    psi = rng.uniform(-np.pi, np.pi, k) if heading is None else heading
    out = np.zeros((k, 3, 2))
    for j, back in enumerate((2, 1, 0)):  # positions at -2 dt, -dt, 0 of constant a, w
        t = -back * DT
        speed = np.maximum(v + a * t, 0.0)
        h = psi + w * t
        out[:, j] = -back * DT * speed[:, None] * np.stack([np.cos(h), np.sin(h)], -1)
    return out


def _deviation(path: np.ndarray, start: np.ndarray, vel: np.ndarray) -> np.ndarray:
    """max over the extension's samples of |p_k - p_T - vel k dt| (K,)."""
    k = np.arange(1, path.shape[1] + 1) * DT
    return np.linalg.norm(path - start[:, None] - vel[:, None] * k[:, None], axis=-1).max(axis=-1)


def test_controls_extension_stays_within_its_bound():
    rng = np.random.default_rng(0)
    last = _modes(rng, K)
    lines = mode_lines(last, np.tile([1.0, 0.0], (K, 1)), np.zeros(K), np.full(K, 3.5), E, DT)
    ok = lines["bounded"]
    path = extension(last[:, None], DT, E)[:, 0]
    dev = _deviation(path, last[:, -1], lines["v"][:, None] * lines["heading"])
    assert ok.mean() > 0.99
    assert np.all(dev[ok] <= lines["dev_c"][ok] + 1e-9)
    ratio = dev[ok] / np.maximum(lines["dev_c"][ok], 1e-9)
    assert ratio.max() > 0.9  # straight braking reaches |a| t^2 / 2 exactly


def _lanes(rng, k: int, kind: str):
    """k centrelines (401 samples 1 m apart, from 50 m behind the origin along heading theta0), straight, with
    an arc of radius 40-300 m from a random station, or a corner of 0.2-0.5 rad; and theta0 (k,)."""
    sigma = np.arange(400, dtype=float)
    start = rng.uniform(0.0, 200.0, k)[:, None]
    side = rng.choice([-1.0, 1.0], k)[:, None]
    if kind == "arc":
        theta = np.maximum(sigma - start, 0.0) * side / rng.uniform(40.0, 300.0, k)[:, None]
    elif kind == "kink":
        theta = np.where(sigma >= start, side * rng.uniform(0.2, 0.5, k)[:, None], 0.0)
    else:
        theta = np.zeros((k, 400))
    theta0 = rng.uniform(-np.pi, np.pi, k)
    theta = theta + theta0[:, None]
    steps = np.stack([np.cos(theta), np.sin(theta)], -1)
    centre = np.concatenate([np.zeros((k, 1, 2)), np.cumsum(steps, axis=1)], axis=1)
    return centre - centre[:, 50:51], theta0


@pytest.mark.parametrize("kind", ["straight", "arc", "kink"])
def test_lane_extension_stays_within_its_bound(kind):
    """Modes ending on their lane's centre or up to 2.5 lane widths off it, heading up to 0.4 rad off it (lane
    changes at up to 14 m/s sideways), on straight, bending and cornered lanes, some at the road's edge. (On a
    bending lane the bound is loose: e_C is the whole stored lane's.)"""
    rng = np.random.default_rng({"straight": 1, "arc": 2, "kink": 3}[kind])
    centre, theta0 = _lanes(rng, K, kind)
    width = rng.uniform(2.8, 3.8, K)
    # the mode's end, sideways from the lane at the origin: on its centre (half of them) or up to 2.5 widths off
    off = rng.uniform(-2.5, 2.5, K) * width * rng.choice([0.0, 1.0], K)
    normal = np.stack([-np.sin(theta0), np.cos(theta0)], -1)
    last = _modes(rng, K, theta0 + rng.uniform(-0.4, 0.4, K) * rng.choice([0.0, 0.1, 1.0], K))
    last = last + (off[:, None] * normal)[:, None]
    ref = LaneReference(1.0, centre, np.zeros(K), width, rng.random(K) < 0.5, rng.random(K) < 0.5, np.ones(K, bool))
    path, used = lane_extension(last, ref, DT, E)
    direction, err = lane_bend(centre, 1.0)
    np.testing.assert_allclose(direction, np.stack([np.cos(theta0), np.sin(theta0)], -1), atol=1e-9)
    assert (err < 1e-9).all() if kind == "straight" else (err > 0.1).mean() > 0.5
    lines = mode_lines(last, direction, err, width, E, DT)
    ok = used & lines["bounded"]
    assert ok.mean() > 0.9
    dev = _deviation(path, last[:, -1], lines["v"][:, None] * direction)
    assert np.all(dev[ok] <= lines["dev_l"][ok] + 1e-9)
    if kind == "straight":  # lane changes from the centre (one width in the cubic) come close to the bound
        assert (dev[ok] / lines["dev_l"][ok]).max() > 0.8


def test_lane_changes_from_the_centre_come_close_to_the_lane_bound():
    """Modes on a straight lane's centre at constant speed, drifting sideways at 0.6-3 m/s: the cubic takes them
    one lane width across; the bound (one width plus the rate term) is within 1.4x of the largest move."""
    rng = np.random.default_rng(4)
    k = 500
    centre, theta0 = _lanes(rng, k, "straight")
    v = rng.uniform(20.0, 35.0, k)
    drift = np.arcsin(rng.uniform(0.6, 3.0, k) / v) * rng.choice([-1.0, 1.0], k)
    t = np.array([-2, -1, 0])[None, :, None] * DT
    heading = theta0 + drift
    last = v[:, None, None] * t * np.stack([np.cos(heading), np.sin(heading)], -1)[:, None]
    width = np.full(k, 3.5)
    ref = LaneReference(1.0, centre, np.zeros(k), width, np.ones(k, bool), np.ones(k, bool), np.ones(k, bool))
    path, used = lane_extension(last, ref, DT, E)
    direction, err = lane_bend(centre, 1.0)
    lines = mode_lines(last, direction, err, width, E, DT)
    dev = _deviation(path, last[:, -1], lines["v"][:, None] * direction)
    assert used.all() and np.all(dev <= lines["dev_l"] + 1e-9)
    assert (dev / lines["dev_l"]).max() > 1 / 1.4
