"""The trajectory table: one row per vehicle per frame, the format every loader returns.

Columns (SI units, geometric centre of the vehicle, right-handed x/y, heading 0 = +x, counter-clockwise):

===============  ========  ==========================================================
column           dtype     meaning
===============  ========  ==========================================================
``track_id``     str       unique vehicle id within the table (e.g. ``"i-80:1234"``)
``frame``        int64     10 Hz frame index
``t_s``          float64   time [s] (= frame * 0.1 for 10 Hz tables)
``x_m``          float64   centre x [m]
``y_m``          float64   centre y [m]
``z_m``          float64   centre z [m] (0 where unknown)
``heading_rad``  float64   heading [rad], math convention
``speed_mps``    float64   speed [m/s]
``accel_mps2``   float64   longitudinal acceleration [m/s^2]
``length_m``     float64   vehicle length [m]
``width_m``      float64   vehicle width [m]
``lane``         str       lane label
``vclass``       str       vehicle class (:class:`VehicleClass` values for real data)
===============  ========  ==========================================================

Rows are sorted by ``(track_id, frame)`` and ``(track_id, frame)`` is unique. Parquet files carry the
file-level metadata ``sumo_ai2_format = "trajectories/1"`` and ``source``.
"""

from __future__ import annotations

import enum
import os

import numpy as np
import pandas as pd

from sumo_ai2.errors import UserError

#: Frame rate of every trajectory table [Hz] and its time step [s].
FRAME_RATE_HZ = 10.0

#: Parquet file-level metadata key and the value naming this format.
FORMAT_KEY = "sumo_ai2_format"
FORMAT_VERSION = "trajectories/1"
SOURCE_KEY = "source"

#: column name -> dtype ("str" columns hold Python strings).
COLUMNS: dict[str, str] = {
    "track_id": "str",
    "frame": "int64",
    "t_s": "float64",
    "x_m": "float64",
    "y_m": "float64",
    "z_m": "float64",
    "heading_rad": "float64",
    "speed_mps": "float64",
    "accel_mps2": "float64",
    "length_m": "float64",
    "width_m": "float64",
    "lane": "str",
    "vclass": "str",
}
FLOAT_COLUMNS = tuple(c for c, d in COLUMNS.items() if d == "float64")
STR_COLUMNS = tuple(c for c, d in COLUMNS.items() if d == "str")


class VehicleClass(str, enum.Enum):
    """Vehicle classes used by the real-data loaders."""

    MOTORCYCLE = "motorcycle"
    CAR = "car"
    TRUCK = "truck"


def finalize(df: pd.DataFrame) -> pd.DataFrame:
    """Return ``df`` with exactly the schema's columns, dtypes and row order (a new frame).

    Args:
        df: a frame holding at least the schema's columns.
    """
    out = pd.DataFrame({c: df[c].to_numpy() for c in COLUMNS})
    for c in STR_COLUMNS:
        out[c] = out[c].astype(str)
    out["frame"] = out["frame"].astype(np.int64)
    for c in FLOAT_COLUMNS:
        out[c] = out[c].astype(np.float64)
    out = out.sort_values(["track_id", "frame"], kind="stable").reset_index(drop=True)
    return out


def validate(df: pd.DataFrame, path: str | os.PathLike = "<table>") -> pd.DataFrame:
    """Check that ``df`` is a trajectory table; return it unchanged.

    Args:
        df: the candidate table.
        path: file name used in error messages.

    Raises:
        UserError: a missing column, a wrong dtype, a NaN/inf value, unsorted or duplicated rows.
    """
    missing = [c for c in COLUMNS if c not in df.columns]
    if missing:
        raise UserError(f"{path}: missing column {missing[0]!r} (trajectory table needs {list(COLUMNS)})")
    if df["frame"].dtype != np.int64:
        raise UserError(f"{path}: column 'frame' must be int64, got {df['frame'].dtype}")
    for c in FLOAT_COLUMNS:
        if not pd.api.types.is_float_dtype(df[c].dtype):
            raise UserError(f"{path}: column {c!r} must be float64, got {df[c].dtype}")
        values = df[c].to_numpy(dtype=np.float64)
        bad = ~np.isfinite(values)
        if bad.any():
            raise UserError(f"{path}: column {c!r} has a non-finite value in row {int(np.argmax(bad))}")
    for c in ("length_m", "width_m"):
        bad = df[c].to_numpy() <= 0.0
        if bad.any():
            raise UserError(f"{path}: column {c!r} has a non-positive value {df[c].iloc[int(np.argmax(bad))]}")
    for c in STR_COLUMNS:
        if not (pd.api.types.is_string_dtype(df[c].dtype) or df[c].dtype == object):
            raise UserError(f"{path}: column {c!r} must hold strings, got {df[c].dtype}")
    ids = df["track_id"].to_numpy().astype(str)
    frames = df["frame"].to_numpy()
    if len(df) > 1:
        same = ids[1:] == ids[:-1]
        ordered = (ids[1:] > ids[:-1]) | (same & (frames[1:] > frames[:-1]))
        if not ordered.all():
            row = int(np.argmin(ordered)) + 1
            raise UserError(
                f"{path}: rows not sorted by (track_id, frame) or duplicated at row {row} "
                f"(track_id={ids[row]!r}, frame={frames[row]})"
            )
    return df
