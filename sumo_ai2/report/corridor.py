"""Where the conflicts are, in a frame a map can show: a long corridor straightened, everything else as is.

A network is a **corridor** when its lanes' extent along their principal axis is at least
:data:`CORRIDOR_ASPECT` times the extent across (a 5 km freeway is 5,000 m by 150 m). A corridor is drawn
straightened: position along the axis [m] against the lane, one strip per direction of travel (a lane's
direction: the sign of its heading on the axis). Lanes are counted from the median side (lane 1 = the inner
lane: lanes added on the right, such as an auxiliary lane, come last); ramps and side roads (lanes heading
off the axis or drifting away from it, :func:`lane_table`) share a last row of their direction's strip.

Conflicts are placed at their minimum TTC (else where they began) on their lane; a conflict on a lane the
map does not draw (a junction's internal lane) goes to the nearest drawn lane. They are then counted per
segment of the corridor (or per cell of a grid over the network), so that hundreds of conflicts become a few
sized markers.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence

import numpy as np
import pandas as pd

#: A network is a corridor when its length along the principal axis is at least this many times its width.
CORRIDOR_ASPECT = 4.0
#: A lane heading more than this off the corridor's axis is a ramp or side road [deg].
PARALLEL_DEG = 25.0
#: A lane drifting sideways by more than this share of its length (about 5 deg) is a ramp when its edge has
#: fewer lanes than its direction's widest.
RAMP_DRIFT = 0.09
#: Segment lengths [m] the corridor is cut into (the smallest giving at most :data:`MAX_SEGMENTS`).
NICE_SEGMENTS_M = (10.0, 20.0, 25.0, 50.0, 100.0, 200.0, 250.0, 500.0, 1000.0, 2000.0, 5000.0)
MAX_SEGMENTS = 60
_COMPASS = ("east", "north-east", "north", "north-west", "west", "south-west", "south", "south-east")


@dataclasses.dataclass(frozen=True)
class Axis:
    """The corridor frame: ``origin`` [m], unit vector ``u`` along, ``aspect`` = length / width."""

    origin: np.ndarray
    u: np.ndarray
    length_m: float
    aspect: float

    def along(self, xy: np.ndarray) -> np.ndarray:
        """Position along the axis [m] of ``xy`` (..., 2)."""
        return (np.asarray(xy, float) - self.origin) @ self.u

    def heading(self, sign: int) -> str:
        """``eastbound``, ``north-westbound``...: the compass direction of travel ``sign * u``."""
        angle = math.degrees(math.atan2(sign * self.u[1], sign * self.u[0])) % 360.0
        return _COMPASS[int(((angle + 22.5) % 360.0) // 45.0)] + "bound"


def principal_axis(lanes: Sequence[tuple[str, str, np.ndarray]]) -> Axis:
    """The lanes' principal axis (pointing east, or north when exactly north-south), its origin at the smallest
    position along it."""
    pts = np.concatenate([np.asarray(xy, float)[:, :2] for _, _, xy in lanes])
    centre = pts.mean(axis=0)
    _, _, vt = np.linalg.svd(pts - centre, full_matrices=False)
    u = vt[0] if len(vt) else np.array([1.0, 0.0])
    if u[0] < -1e-9 or (abs(u[0]) <= 1e-9 and u[1] < 0):
        u = -u
    n = np.array([-u[1], u[0]])
    s, d = (pts - centre) @ u, (pts - centre) @ n
    length, width = float(np.ptp(s)), float(np.ptp(d))
    return Axis(centre + s.min() * u, u, length, length / max(width, 1.0))


def lane_index(lane_id: str) -> int:
    """SUMO's lane index: the number after the lane id's last ``_`` (0 = rightmost)."""
    tail = lane_id.rsplit("_", 1)[-1]
    return int(tail) if tail.isdigit() else 0


def lane_table(lanes: Sequence[tuple[str, str, np.ndarray]], axis: Axis) -> pd.DataFrame:
    """One row per lane: ``edge, lane, s0, s1`` (its extent along the axis [m]), ``d`` (its mean offset across
    the axis [m]), ``direction`` (+1 along the axis, -1 against), ``side`` (a ramp or side road: heading more than
    :data:`PARALLEL_DEG` off the axis, or drifting sideways by more than :data:`RAMP_DRIFT` of its length on
    an edge with fewer lanes than its direction's widest) and ``row`` (0 = inner lane; ramps and side roads: one
    past the last lane of their direction)."""
    n = np.array([-axis.u[1], axis.u[0]])
    per_edge = pd.Series([e for e, _, _ in lanes]).value_counts()
    rows = []
    for edge, lane, xy in lanes:
        xy = np.asarray(xy, float)[:, :2]
        s, d = axis.along(xy), (xy - axis.origin) @ n
        step = xy[-1] - xy[0]
        cos = float(step @ axis.u) / max(float(np.hypot(*step)), 1e-9)
        rows.append({"edge": edge, "lane": lane, "s0": float(s.min()), "s1": float(s.max()), "d": float(d.mean()),
                     "direction": 1 if cos >= 0 else -1, "off_axis": abs(cos) < math.cos(math.radians(PARALLEL_DEG)),
                     "drift": float(np.ptp(d)) / max(float(np.ptp(s)), 1.0), "lanes": int(per_edge[edge]),
                     "row": int(per_edge[edge]) - 1 - lane_index(lane)})
    table = pd.DataFrame(rows)
    widest = table.groupby("direction")["lanes"].transform("max")
    table["side"] = table["off_axis"] | ((table["drift"] > RAMP_DRIFT) & (table["lanes"] < widest))
    for sign in (1, -1):
        mine = table["direction"] == sign
        main = mine & ~table["side"]
        table.loc[mine & table["side"], "row"] = (table.loc[main, "row"].max() + 1) if main.any() else 0
    return table.drop(columns=["off_axis", "drift", "lanes"])


def conflict_xy(conflicts: pd.DataFrame) -> np.ndarray:
    """(N, 2) where each conflict is drawn: its minimum TTC, else where it began (NaN when neither)."""
    x = conflicts["xMinTTC"].astype(float).fillna(conflicts["FirstX"].astype(float))
    y = conflicts["yMinTTC"].astype(float).fillna(conflicts["FirstY"].astype(float))
    return np.stack([x.to_numpy(float), y.to_numpy(float)], axis=1)


def nearest_lane(xy: np.ndarray, lanes: Sequence[tuple[str, str, np.ndarray]]) -> np.ndarray:
    """(N,) index into ``lanes`` of the lane with the nearest shape point to each of ``xy`` (N, 2)."""
    best = np.full(len(xy), np.inf)
    which = np.zeros(len(xy), dtype=int)
    for k, (_, _, shape) in enumerate(lanes):
        d = np.min(np.linalg.norm(xy[:, None, :] - np.asarray(shape, float)[None, :, :2], axis=2), axis=1)
        closer = d < best
        best[closer], which[closer] = d[closer], k
    return which


def place_on_corridor(conflicts: pd.DataFrame, lanes: Sequence[tuple[str, str, np.ndarray]], axis: Axis,
                      table: pd.DataFrame) -> pd.DataFrame:
    """Per conflict with a position: ``direction, row, s`` (its lane's, or the nearest drawn lane's) and
    ``ConflictType``."""
    xy = conflict_xy(conflicts)
    ok = np.isfinite(xy).all(axis=1)
    known = {lane: k for k, lane in enumerate(table["lane"])}
    idx = np.array([known.get(str(lane), -1) for lane in conflicts["lane"]], dtype=int)
    far = ok & (idx < 0)
    if far.any():
        idx[far] = nearest_lane(xy[far], lanes)
    keep = ok & (idx >= 0)
    lane_rows = table.iloc[idx[keep]]
    return pd.DataFrame({"direction": lane_rows["direction"].to_numpy(), "row": lane_rows["row"].to_numpy(),
                         "s": axis.along(xy[keep]), "ConflictType": conflicts["ConflictType"].to_numpy()[keep]})


def segment_m(length_m: float) -> float:
    """The smallest of :data:`NICE_SEGMENTS_M` cutting ``length_m`` into at most :data:`MAX_SEGMENTS`."""
    return next((s for s in NICE_SEGMENTS_M if length_m / s <= MAX_SEGMENTS), NICE_SEGMENTS_M[-1])


def counts_per_cell(keys: pd.DataFrame, by: list[str]) -> pd.DataFrame:
    """Conflicts counted per ``by`` (and ``ConflictType``): one row per non-empty cell, column ``count``."""
    return keys.groupby([*by, "ConflictType"], dropna=False).size().rename("count").reset_index()
