"""NGSIM trajectories in the raw export format (data.transportation.gov), converted to the trajectory table.

The raw export is 10 Hz, in feet, ft/s and ft/s^2, with a UTF-8 byte-order mark, thousands separators in
quoted numbers (``"1,156"``) and unsorted rows. ``Local_X`` is lateral (to the right of the direction of
travel), ``Local_Y`` longitudinal at the FRONT centre of the vehicle.

Conversion to the table (see :mod:`sumo_ai2.data.schema`)::

    x_m = 0.3048 * Local_Y - length_m / 2     (geometric centre, direction of travel)
    y_m = -0.3048 * Local_X                   (lateral, pointing left: right-handed)
    speed_mps = 0.3048 * v_Vel,  accel_mps2 = 0.3048 * v_Acc,  t_s = 0.1 * Frame_ID

The heading comes from smoothed centred differences of (x_m, y_m) (:func:`heading_from_positions`).

The shipped I-80 dev subset (:func:`sumo_ai2.data.resources.ngsim_dev_path`) also holds leaders that are
not tracked themselves: their longitudinal position, speed and acceleration are measured, but their lateral
position and lane are their follower's. They load like any other vehicle (their heading is therefore the
follower's lateral motion plus their own longitudinal motion).
"""

from __future__ import annotations

import os

import numpy as np
import pandas as pd

from sumo_ai2.data.csvio import integer_values, numeric_column, read_csv_text, require_columns
from sumo_ai2.data.kinematics import heading_from_positions
from sumo_ai2.clock import DT_S
from sumo_ai2.data.schema import VehicleClass, finalize
from sumo_ai2.errors import UserError

FT_TO_M = 0.3048
"""Feet to metres (exact) [m/ft]."""

#: Columns :func:`load_ngsim_raw` requires; all numeric.
REQUIRED_COLUMNS = (
    "Vehicle_ID", "Frame_ID", "Local_X", "Local_Y", "v_length", "v_Width", "v_Class", "v_Vel", "v_Acc",
    "Lane_ID",
)
#: Optional columns parsed as numbers when present.
OPTIONAL_NUMERIC = (
    "Total_Frames", "Global_Time", "Global_X", "Global_Y", "O_Zone", "D_Zone", "Int_ID", "Section_ID",
    "Direction", "Movement", "Preceding", "Following", "Space_Headway", "Time_Headway",
)
_INT_COLUMNS = ("Vehicle_ID", "Frame_ID", "v_Class", "Lane_ID")
#: Optional id/count columns returned as nullable ``Int64`` (blank -> <NA>) when all values are integers.
_OPTIONAL_INT = (
    "Total_Frames", "Global_Time", "O_Zone", "D_Zone", "Int_ID", "Section_ID", "Direction", "Movement",
    "Preceding", "Following",
)

#: NGSIM ``v_Class`` code -> vehicle class.
V_CLASS = {1: VehicleClass.MOTORCYCLE, 2: VehicleClass.CAR, 3: VehicleClass.TRUCK}


def load_ngsim_raw(path: str | os.PathLike) -> pd.DataFrame:
    """Read an NGSIM raw-export CSV: parse numbers, sort, drop duplicate rows, check the columns.

    Args:
        path: the CSV file (BOM, thousands separators and unsorted rows are accepted; ``.gz``/``.xz``/``.bz2``/
            ``.zip`` compression is inferred from the name).

    Returns:
        The raw columns (feet, ft/s, ft/s^2 unchanged), ``Vehicle_ID``, ``Frame_ID``, ``v_Class``, ``Lane_ID``
        as int64, ids and counts such as ``Preceding``/``Global_Time`` as nullable Int64, other numeric
        columns as float64 (blank -> NaN), ``Location`` as str when present; sorted by
        (Location,) Vehicle_ID, Frame_ID; exact duplicate rows dropped; index 0..n-1.

    Raises:
        UserError: unreadable file, missing column, a bad value, or one (vehicle, frame) with two different
            rows (e.g. two recording periods mixed in one file).
    """
    raw = read_csv_text(path, "an NGSIM raw-export CSV")
    require_columns(raw, REQUIRED_COLUMNS, path, "NGSIM")
    out = pd.DataFrame(index=raw.index)
    for column in raw.columns:
        if column in REQUIRED_COLUMNS:
            out[column] = numeric_column(raw, column, path, required=True)
        elif column in OPTIONAL_NUMERIC:
            out[column] = numeric_column(raw, column, path, required=False)
        else:
            out[column] = raw[column].astype(str).str.strip()
    for column in _INT_COLUMNS:
        out[column] = integer_values(out[column], column, path)
    for column in _OPTIONAL_INT:
        if column in out.columns:
            values = out[column].to_numpy()
            known = ~np.isnan(values)
            if np.all(values[known] == np.round(values[known])):
                out[column] = out[column].astype("Int64")
    for column in ("v_length", "v_Width"):
        bad = out[column].to_numpy() <= 0
        if bad.any():
            raise UserError(f"{path}: column {column!r} has a non-positive value {out[column].iloc[np.argmax(bad)]}")
    keys = (["Location"] if "Location" in out.columns else []) + ["Vehicle_ID", "Frame_ID"]
    out = out.sort_values(keys, kind="stable").drop_duplicates().reset_index(drop=True)
    clash = out.duplicated(keys).to_numpy()
    if clash.any():
        row = out.iloc[int(np.argmax(clash))]
        raise UserError(
            f"{path}: two different rows for Vehicle_ID={row['Vehicle_ID']} Frame_ID={row['Frame_ID']} "
            "(several recording periods in one file? split it by Global_Time first)"
        )
    return out


def ngsim_to_trajectories(raw: pd.DataFrame, location: str | None = None) -> pd.DataFrame:
    """Convert :func:`load_ngsim_raw` output to the trajectory table (SI, geometric centre).

    Args:
        raw: the raw NGSIM frame.
        location: keep only rows whose ``Location`` equals it (case-insensitive); when the frame has no
            ``Location`` column it names the rows instead (default ``"ngsim"``).

    Returns:
        The trajectory table with ``track_id = "<Location>:<Vehicle_ID>"``, ``lane = str(Lane_ID)``,
        ``vclass`` from ``v_Class`` (1 motorcycle, 2 car, 3 truck), ``z_m = 0``.

    Raises:
        UserError: no rows for ``location`` or an unknown ``v_Class`` code.
    """
    if "Location" in raw.columns:
        loc = raw["Location"].astype(str)
        if location is not None:
            keep = (loc.str.lower() == location.lower()).to_numpy()
            if not keep.any():
                raise UserError(f"NGSIM: no rows for Location {location!r} (have {sorted(loc.unique())})")
            raw, loc = raw[keep], loc[keep]
    else:
        loc = pd.Series(location or "ngsim", index=raw.index)
    known = raw["v_Class"].isin(list(V_CLASS)).to_numpy()
    if not known.all():
        raise UserError(f"NGSIM: unknown v_Class {raw['v_Class'].iloc[int(np.argmin(known))]} (expected 1, 2, 3)")
    length_m = raw["v_length"].to_numpy(np.float64) * FT_TO_M
    table = pd.DataFrame({
        "track_id": loc.to_numpy().astype(str) + ":" + raw["Vehicle_ID"].astype(str).to_numpy(),
        "frame": raw["Frame_ID"].to_numpy(np.int64),
        "x_m": raw["Local_Y"].to_numpy(np.float64) * FT_TO_M - length_m / 2.0,
        "y_m": -raw["Local_X"].to_numpy(np.float64) * FT_TO_M,
        "speed_mps": raw["v_Vel"].to_numpy(np.float64) * FT_TO_M,
        "accel_mps2": raw["v_Acc"].to_numpy(np.float64) * FT_TO_M,
        "length_m": length_m,
        "width_m": raw["v_Width"].to_numpy(np.float64) * FT_TO_M,
        "lane": raw["Lane_ID"].astype(str).to_numpy(),
        "vclass": raw["v_Class"].map({k: v.value for k, v in V_CLASS.items()}).to_numpy(),
    })
    table = table.sort_values(["track_id", "frame"], kind="stable").reset_index(drop=True)
    table["t_s"] = table["frame"].to_numpy() * DT_S
    table["z_m"] = 0.0
    codes = pd.factorize(table["track_id"])[0]
    table["heading_rad"] = heading_from_positions(
        codes, table["frame"].to_numpy(), table["x_m"].to_numpy(), table["y_m"].to_numpy(), dt_s=DT_S
    )
    return finalize(table)


def load_ngsim(path: str | os.PathLike, location: str | None = None) -> pd.DataFrame:
    """:func:`load_ngsim_raw` then :func:`ngsim_to_trajectories`."""
    return ngsim_to_trajectories(load_ngsim_raw(path), location)


def leaders_without_leader(raw: pd.DataFrame) -> np.ndarray:
    """Vehicle_IDs that are some vehicle's ``Preceding`` but never have a preceding vehicle themselves.

    In the shipped I-80 dev subset these are the leaders that are not tracked themselves (their lateral
    position is their follower's); a third of the dev windows belong to them.

    Args:
        raw: :func:`load_ngsim_raw` output with a ``Preceding`` column (0 = none).

    Returns:
        Sorted int64 array of Vehicle_IDs.
    """
    if "Preceding" not in raw.columns:
        raise UserError("NGSIM: column 'Preceding' is needed to find leaders")
    preceding = raw["Preceding"].fillna(0).to_numpy(np.int64)
    leaders = np.unique(preceding[preceding > 0])
    has_leader = np.unique(raw["Vehicle_ID"].to_numpy()[preceding > 0])
    return np.setdiff1d(leaders, has_leader).astype(np.int64)
