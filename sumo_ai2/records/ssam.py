"""SSAM's conflict typing and severity bins (FHWA Surrogate Safety Assessment Model conventions).

SSAM classifies a conflict by the angle between both vehicles' headings at tMinTTC: rear-end below 30
degrees, crossing above 80 degrees, lane change in between (both boundaries belong to lane change).
Severity is binned by minimum TTC: SSAM's defaults are TTC <= 0.5, 1.0 and 1.5 s.
"""

from __future__ import annotations

import numpy as np

from sumo_ai2.records.schema import ConflictType

#: Angles below this are rear-end conflicts [deg].
REAR_END_MAX_DEG = 30.0
#: Angles above this are crossing conflicts [deg].
CROSSING_MIN_DEG = 80.0
#: SSAM severity thresholds on minimum TTC [s].
SEVERITY_TTC_S = (0.5, 1.0, 1.5)


def conflict_angle_deg(heading_a_rad: np.ndarray, heading_b_rad: np.ndarray) -> np.ndarray:
    """Unsigned angle between two headings, wrapped to [0, 180] degrees.

    Shapes: (...) and (...) broadcast -> (...).
    """
    d = np.angle(np.exp(1j * (np.asarray(heading_a_rad) - np.asarray(heading_b_rad))))
    return np.abs(np.degrees(d))


def ssam_conflict_type(
    angle_deg: np.ndarray | float,
    rear_end_max_deg: float = REAR_END_MAX_DEG,
    crossing_min_deg: float = CROSSING_MIN_DEG,
) -> np.ndarray:
    """SSAM conflict type per angle: (...) float [deg] -> (...) object array of :class:`ConflictType` values.

    ``|angle| < rear_end_max_deg`` -> rear-end; ``|angle| > crossing_min_deg`` -> crossing; otherwise lane
    change. Angles are folded into [0, 180] first. NaN angles give ``None``.
    """
    a = np.abs(np.asarray(angle_deg, dtype=float)) % 360.0
    a = np.where(a > 180.0, 360.0 - a, a)
    out = np.full(a.shape, ConflictType.LANE_CHANGE.value, dtype=object)
    out[a < rear_end_max_deg] = ConflictType.REAR_END.value
    out[a > crossing_min_deg] = ConflictType.CROSSING.value
    out[np.isnan(a)] = None
    return out


def event_conflict_type(event) -> str | None:
    """The conflict type stored on a :class:`~sumo_ai2.records.schema.ConflictEvent` (typed by lanes and headings
    when it was made), or SSAM's angle class for an event that has none."""
    return event.conflict_type or ssam_conflict_type(event.conflict_angle_deg).item()
