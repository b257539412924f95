"""Straight lanes from a recording's lane labels and road axis."""

import numpy as np
import pandas as pd
import pytest

from sumo_ai2.data.lane_axes import StraightLanes

THETA = 0.3


def table():
    """Three lanes 3.7 m apart along a road at 0.3 rad, both directions' headings, and a curved 'ramp'."""
    rng = np.random.default_rng(0)
    u, n = np.array([np.cos(THETA), np.sin(THETA)]), np.array([-np.sin(THETA), np.cos(THETA)])
    rows = []
    for lane, c in (("1", 0.0), ("2", 3.7), ("3", 7.4)):
        s = rng.uniform(0, 400, 200)
        lat = c + rng.normal(0, 0.2, 200)
        xy = s[:, None] * u + lat[:, None] * n
        rows.append(pd.DataFrame({"x_m": xy[:, 0], "y_m": xy[:, 1], "heading_rad": THETA + rng.normal(0, 0.02, 200),
                                  "lane": lane}))
    s = rng.uniform(0, 100, 50)
    ramp = s[:, None] * u + (-20 + s**2 / 50)[:, None] * n  # bends 200 m sideways: not a straight lane
    rows.append(pd.DataFrame({"x_m": ramp[:, 0], "y_m": ramp[:, 1], "heading_rad": THETA, "lane": "ramp"}))
    return pd.concat(rows, ignore_index=True)


def test_axis_and_lane_centres_are_recovered():
    lanes = StraightLanes.from_table(table())
    assert lanes.axis_rad == pytest.approx(THETA, abs=0.01)
    assert sorted(lanes.centre_m) == ["1", "2", "3"]  # the ramp is not a straight lane
    np.testing.assert_allclose([lanes.centre_m[k] for k in "123"], [0.0, 3.7, 7.4], atol=0.1)


def test_reference_of_hosts_in_both_directions():
    lanes = StraightLanes(THETA, {"1": 0.0, "2": 3.7, "3": 7.4})
    u, n = np.array([np.cos(THETA), np.sin(THETA)]), np.array([-np.sin(THETA), np.cos(THETA)])
    xy = np.stack([50 * u + 4.2 * n, 50 * u + 4.2 * n, 50 * u])
    ref = lanes.reference(["2", "2", "ramp"], xy, np.array([THETA, THETA + np.pi, THETA]), length_m=10.0)
    assert ref.valid.tolist() == [True, True, False]
    np.testing.assert_allclose(ref.offset_m[:2], [0.5, -0.5], atol=1e-9)  # left of travel is +n one way, -n the other
    np.testing.assert_allclose(ref.lane_width_m[:2], 3.7, atol=1e-9)
    assert ref.has_left[:2].tolist() == [True, True] and ref.has_right[:2].tolist() == [True, True]
    np.testing.assert_allclose(ref.centre_xy[0, 10], 60 * u + 3.7 * n, atol=1e-9)  # along +u
    np.testing.assert_allclose(ref.centre_xy[1, 10], 40 * u + 3.7 * n, atol=1e-9)  # along -u
    edge = lanes.reference(["3"], [100 * u + 7.4 * n], np.array([THETA]))
    assert not edge.has_left[0] and edge.has_right[0]
