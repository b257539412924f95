"""Lane geometry a recording gives without a network: straight lanes from lane labels and the road axis.

NGSIM and HighD record straight freeway sections with a lane label per sample. From a trajectory table:

- road axis: the axial median of the headings, theta = atan2(median sin 2 psi, median cos 2 psi) / 2
  (direction-free, so both carriageways share it; a median, since over a few km a 1 mrad bias from ramps
  would shift lateral positions by metres); u = (cos theta, sin theta), n = (-sin theta, cos theta);
- lane centre c_L: the median of n . p over the samples labelled L; a label is a *straight lane* when the
  interquartile range of n . p is at most ``max_spread_m`` (a curved ramp, or labels that are not lanes, are
  not, and their hosts keep the behaviours' paper forms);
- for a host at p with heading psi and label L: travel sign sigma = sign(u . (cos psi, sin psi)); its lateral
  offset d_0 = sigma (n . p - c_L) (positive left of travel); the centreline runs from the foot
  p - (n . p - c_L) n along sigma u; a lane lies on the left / right when another straight lane's centre sits
  at sigma (c - c_L) in (0.5 w, 1.5 w) / (-1.5 w, -0.5 w), w the distance to the nearest other lane centre
  (clipped to 2.5-4.5 m; 3.7 m when the label is alone).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from sumo_ai2.dynamics.lane_follow import LaneReference

DEFAULT_WIDTH_M = 3.7


@dataclass(frozen=True)
class StraightLanes:
    """Straight lanes of a recording.

    Attributes:
        axis_rad: road axis angle theta [rad] (module docstring).
        centre_m: lane label -> lateral coordinate n . p of its centre [m] (straight lanes only).
    """

    axis_rad: float
    centre_m: dict[str, float]

    @classmethod
    def from_table(cls, table: pd.DataFrame, max_spread_m: float = 1.5) -> "StraightLanes":
        """Fit the axis and lane centres of a trajectory table (:mod:`sumo_ai2.data.schema`)."""
        psi = table["heading_rad"].to_numpy(float)
        theta = 0.5 * float(np.arctan2(np.median(np.sin(2 * psi)), np.median(np.cos(2 * psi)))) if len(psi) else 0.0
        lat = -np.sin(theta) * table["x_m"].to_numpy(float) + np.cos(theta) * table["y_m"].to_numpy(float)
        frame = pd.DataFrame({"lane": table["lane"].astype(str).to_numpy(), "lat": lat})
        stats = frame.groupby("lane")["lat"].quantile([0.25, 0.5, 0.75]).unstack()
        straight = stats[(stats[0.75] - stats[0.25]) <= max_spread_m]
        return cls(theta, {str(k): float(v) for k, v in straight[0.5].items()})

    def reference(self, lanes, xy_m: np.ndarray, heading_rad: np.ndarray, length_m: float = 400.0,
                  ds_m: float = 1.0) -> LaneReference:
        """The :class:`LaneReference` (world frame) of K hosts with labels ``lanes`` (K,), centres (K, 2) and
        headings (K,)."""
        k = len(lanes)
        u = np.array([np.cos(self.axis_rad), np.sin(self.axis_rad)])
        n = np.array([-u[1], u[0]])
        xy_m = np.asarray(xy_m, float)
        sigma = np.where(np.cos(np.asarray(heading_rad, float) - self.axis_rad) >= 0, 1.0, -1.0)
        c_l = np.array([self.centre_m.get(str(lab), np.nan) for lab in lanes], dtype=float)
        valid = np.isfinite(c_l)
        lat = xy_m @ n
        rel_lat = np.where(valid, lat - np.nan_to_num(c_l), 0.0)
        foot = xy_m - rel_lat[:, None] * n
        steps = np.arange(int(np.floor(length_m / ds_m + 1e-9)) + 1) * ds_m
        centre = foot[:, None, :] + (sigma[:, None, None] * u) * steps[None, :, None]
        others = np.array(sorted(self.centre_m.values()), dtype=float)
        rel = sigma[:, None] * (others[None, :] - np.nan_to_num(c_l)[:, None])  # (K, L)
        gap = np.where(np.abs(rel) > 0.5, np.abs(rel), np.inf).min(axis=1) if len(others) else np.full(k, np.inf)
        width = np.where(np.isfinite(gap), np.clip(gap, 2.5, 4.5), DEFAULT_WIDTH_M)
        w = width[:, None]
        has_left = ((rel > 0.5 * w) & (rel < 1.5 * w)).any(axis=1) & valid
        has_right = ((rel < -0.5 * w) & (rel > -1.5 * w)).any(axis=1) & valid
        return LaneReference(ds_m, centre, sigma * rel_lat, width, has_left, has_right, valid)
