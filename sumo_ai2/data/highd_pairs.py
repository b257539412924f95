"""Car-following pairs of a HighD recording (``NN_tracks.csv`` with its ``precedingId``), as NGSIM's pairs are.

HighD gives per 25 Hz frame the upper-left corner ``x`` of each bounding box (image axes), its extent along x
(``width`` = the vehicle's length), ``xVelocity`` and ``precedingId`` (the vehicle ahead in the lane, 0 if none);
tracksMeta gives ``drivingDirection`` (1: towards -x, 2: towards +x) and ``class``. Along the direction of
travel, SI units::

    front_m = x + width   (drivingDirection 2)        front_m = -x   (drivingDirection 1)
    speed_mps = |xVelocity|

A pair is a maximal run of consecutive frames in which a car (``class`` Car) has the same ``precedingId`` and that
leader is recorded in the same frames, at least ``min_duration_s`` long; both vehicles are then resampled by
linear interpolation onto the 10 Hz grid ``t = k / 10 s`` within the run (``Pair.first_frame`` is ``k`` of the
first sample, ``t = frame / frameRate`` for the source frames). HighD records no collision, so the same pair
checks as NGSIM's apply.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pandas as pd

from sumo_ai2.clock import DT_S
from sumo_ai2.data.csvio import integer_values, numeric_column, read_csv_text
from sumo_ai2.data.highd import _companion, _read_numeric, _read_vehicles, _recording
from sumo_ai2.data.pairs import Pair
from sumo_ai2.data.schema import VehicleClass
from sumo_ai2.errors import UserError

PAIR_COLUMNS = ("frame", "id", "x", "width", "xVelocity", "precedingId")
"""tracks.csv columns a pair needs."""


def _vehicle_tracks(tracks_csv: Path, vehicles: pd.DataFrame) -> pd.DataFrame:
    """tracks.csv rows as (id, frame, front_m, speed_mps, preceding), sorted by (id, frame)."""
    raw = _read_numeric(tracks_csv, PAIR_COLUMNS, "a HighD tracks CSV")
    vid = integer_values(raw["id"], "id", tracks_csv)
    unknown = ~np.isin(vid, vehicles.index.to_numpy())
    if unknown.any():
        raise UserError(f"{tracks_csv}: track id {vid[unknown][0]} is not in its tracksMeta file")
    forward = vehicles.loc[vid, "direction"].to_numpy() == 2
    x, length = raw["x"].to_numpy(np.float64), raw["width"].to_numpy(np.float64)
    table = pd.DataFrame({
        "id": vid, "frame": integer_values(raw["frame"], "frame", tracks_csv),
        "front_m": np.where(forward, x + length, -x), "speed_mps": np.abs(raw["xVelocity"].to_numpy(np.float64)),
        "preceding": integer_values(raw["precedingId"], "precedingId", tracks_csv),
    }).sort_values(["id", "frame"], kind="stable")
    if table.duplicated(["id", "frame"]).any():
        raise UserError(f"{tracks_csv}: duplicated (id, frame) rows")
    return table


def _resampled(t_s: np.ndarray, values: np.ndarray, first_k: int, last_k: int) -> np.ndarray:
    return np.interp(np.arange(first_k, last_k + 1) * DT_S, t_s, values)


def read_highd_pairs(tracks_csv: str | os.PathLike, min_duration_s: float = 30.0) -> list[Pair]:
    """The car-following pairs of one HighD recording (module docstring), sorted by (first frame, follower id).

    ``NN_tracksMeta.csv`` (required) and ``NN_recordingMeta.csv`` (its ``frameRate``; 25 Hz without it) are
    found next to ``tracks_csv``.

    Raises:
        UserError: a missing file or column, a bad value, a track id absent from tracksMeta.
    """
    tracks_csv = Path(tracks_csv)
    meta_path = _companion(tracks_csv, "tracksMeta")
    if meta_path is None:
        raise UserError(f"{tracks_csv}: no tracksMeta file found next to it (NN_tracksMeta.csv)")
    _, rate_hz = _recording(_companion(tracks_csv, "recordingMeta"), tracks_csv)
    vehicles = _read_vehicles(meta_path)
    tracks = _vehicle_tracks(tracks_csv, vehicles)
    lead = tracks[["id", "frame", "front_m", "speed_mps"]].rename(
        columns={"id": "preceding", "front_m": "lead_front_m", "speed_mps": "lead_speed_mps"})
    cars = vehicles.index[vehicles["vclass"] == VehicleClass.CAR.value]
    both = tracks[(tracks["preceding"] > 0) & tracks["id"].isin(cars)].merge(lead, on=["preceding", "frame"])
    both = both.sort_values(["id", "frame"], kind="stable")
    new_run = ((both["id"].diff() != 0) | (both["preceding"].diff() != 0) | (both["frame"].diff() != 1)).to_numpy()
    pairs = []
    for _, run in both.groupby(np.cumsum(new_run), sort=False):
        t_s = run["frame"].to_numpy(np.float64) / rate_hz
        first_k, last_k = int(np.ceil(t_s[0] / DT_S - 1e-9)), int(np.floor(t_s[-1] / DT_S + 1e-9))
        if (last_k - first_k + 1) * DT_S < min_duration_s - 1e-9:
            continue
        follower, leader = int(run["id"].iloc[0]), int(run["preceding"].iloc[0])
        pairs.append(Pair(
            follower_id=follower, leader_id=leader, first_frame=first_k,
            leader_front_m=_resampled(t_s, run["lead_front_m"].to_numpy(), first_k, last_k),
            leader_speed_mps=_resampled(t_s, run["lead_speed_mps"].to_numpy(), first_k, last_k),
            follower_front_m=_resampled(t_s, run["front_m"].to_numpy(), first_k, last_k),
            follower_speed_mps=_resampled(t_s, run["speed_mps"].to_numpy(), first_k, last_k),
            leader_length_m=float(vehicles.loc[leader, "length_m"]),
            follower_length_m=float(vehicles.loc[follower, "length_m"]),
        ))
    return sorted(pairs, key=lambda p: (p.first_frame, p.follower_id))


ADVISORY_SPEED_MPS = 130.0 / 3.6
"""German motorways' advisory speed (Richtgeschwindigkeit) [m/s], where a HighD recording has no speed limit."""


def track_speed_mps(tracks_csv: str | os.PathLike, pairs: list[Pair]) -> float:
    """Speed limit of the replay tracks for a HighD recording's pairs [m/s]: the recording's ``speedLimit``
    (recordingMeta, m/s; -1 = none) or :data:`ADVISORY_SPEED_MPS`, raised to the fastest recorded speed of the
    pairs (rounded up to 0.1 m/s) so that SUMO's desired speed never holds a follower below what was driven."""
    limit = ADVISORY_SPEED_MPS
    rec = _companion(Path(tracks_csv), "recordingMeta")
    if rec is not None:
        meta = read_csv_text(rec, "a HighD recordingMeta CSV")
        if "speedLimit" in meta.columns and len(meta):
            given = float(numeric_column(meta, "speedLimit", rec, required=True).iloc[0])
            if given > 0:
                limit = given
    fastest = max((float(max(p.leader_speed_mps.max(), p.follower_speed_mps.max())) for p in pairs), default=0.0)
    return max(limit, float(np.ceil(fastest * 10.0) / 10.0))
