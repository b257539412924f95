"""SSAM conflict typing by angle, and SSAM's summary statistics."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sumo_ai2.records.ssam import conflict_angle_deg, ssam_conflict_type
from sumo_ai2.report.tables import conflicts_frame, ssam_summary


@pytest.mark.parametrize(("angle", "expected"), [
    (0.0, "rear-end"), (29.0, "rear-end"), (30.0, "lane-change"), (31.0, "lane-change"), (79.0, "lane-change"),
    (80.0, "lane-change"), (81.0, "crossing"), (179.0, "crossing"), (-29.0, "rear-end"), (331.0, "rear-end"),
    (-81.0, "crossing"), (200.0, "crossing"), (310.0, "lane-change"),  # folded to 160 and 50 deg
])
def test_type_by_angle(angle, expected):
    assert ssam_conflict_type(angle).item() == expected


def test_type_by_angle_is_vectorised_and_nan_is_none():
    got = ssam_conflict_type(np.array([[29.0, 31.0], [79.0, math.nan]]))
    assert got.tolist() == [["rear-end", "lane-change"], ["lane-change", None]]


def test_conflict_angle_wraps():
    rad = np.radians
    assert conflict_angle_deg(rad(350.0), rad(10.0)) == pytest.approx(20.0)
    assert conflict_angle_deg(rad(0.0), rad(180.0)) == pytest.approx(180.0)
    np.testing.assert_allclose(conflict_angle_deg(rad(np.array([90.0, -45.0])), rad(0.0)), [90.0, 45.0])


def test_summary_matches_numpy(events):
    frame = conflicts_frame(events)
    measures, counts = ssam_summary(frame)
    ttc = np.array([0.4, 0.8, 1.4, 2.0, 2.8, 3.5, 1.2])  # gap / dv of the fixtures, then the crossing
    row = measures.loc["TTC"]
    assert row["count"] == 7
    assert row["min"] == pytest.approx(0.4) and row["max"] == pytest.approx(3.5)
    assert row["mean"] == pytest.approx(ttc.mean())
    assert row["variance"] == pytest.approx(ttc.var(ddof=1))
    assert measures.loc["PET", "count"] == 1 and math.isnan(measures.loc["PET", "variance"])
    assert counts["conflicts"].to_dict() == {"total": 7, "rear-end": 5, "lane-change": 1, "crossing": 1,
                                             "TTC <= 0.5 s": 1, "TTC <= 1 s": 2, "TTC <= 1.5 s": 4}
