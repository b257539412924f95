"""SSAM trajectory files (``.trj``, versions 1.04 and 3.0): written from vehicle frames, and read back.

Layout (FHWA's specification; ``../shared/notes/ssam-trj.md``): records without padding or length fields, each
starting with a type byte; Integer = int32 and Float = float32 in the byte order of the FORMAT record:

=========== ==== ==========================================================================================
FORMAT      0    endian Byte (``L``/``B``), version Float (1.04 or 3.0), 3.0 only: z option Byte
DIMENSIONS  1    units Byte (1 = metres), scale Float, min x, min y, max x, max y Integer
TIMESTEP    2    time Float [s]
VEHICLE     3    id Integer, link Integer, lane Byte, front x, front y, rear x, rear y, length, width, speed,
                 acceleration Float; 3.0 with z: front z, rear z Float
=========== ==== ==========================================================================================

Our writer (documented choices): version 3.0 with z by default, metric units, scale 1.0, coordinates as the
network has them (netconvert moves networks near the origin, so float32 keeps millimetres over the 5 km
highway); the observation rectangle is the network's bounding box, rounded outwards to whole metres. Vehicle
ids are numbered from 1 in order of first appearance, links (SUMO edges, internal junction edges included)
from 1 (SSAM reads 0 as unknown), lanes are SUMO's lane index + 1 (one byte); a side table
``<file>.ids.csv`` (``kind,sumo_id,trj_id``) maps them back. Front and rear are the bumper centres from the
geometric centre and heading; the front z is SUMO's (its position is the front bumper's) and the rear z is
``z - length * sin(slope)``. Frames go in one TIMESTEP each, every 0.1 s step of the analysed window.
The file is written to a hidden temporary name and renamed on close; a run that stops early still gets a
complete, readable file up to its last step.
"""

from __future__ import annotations

import csv
import math
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from sumo_ai2.atomic import temp_path_for
from sumo_ai2.errors import UserError

FORMAT, DIMENSIONS, TIMESTEP, VEHICLE = 0, 1, 2, 3


def _vehicle_dtype(order: str, z: bool) -> np.dtype:
    fields = [("type", "u1"), ("id", f"{order}i4"), ("link", f"{order}i4"), ("lane", "u1")]
    fields += [(n, f"{order}f4") for n in ("front_x", "front_y", "rear_x", "rear_y", "length", "width", "speed",
                                            "accel")]
    if z:
        fields += [("front_z", f"{order}f4"), ("rear_z", f"{order}f4")]
    return np.dtype(fields)  # packed: numpy structured dtypes have no padding unless asked for


class TrjWriter:
    """Stream frames (:class:`~sumo_ai2.sim.state.VehicleFrame`) into a ``.trj`` (module docstring)."""

    def __init__(self, path: str | os.PathLike, bounds_m: tuple[float, float, float, float],
                 version: float = 3.0, with_z: bool = True, byte_order: str = "little") -> None:
        if version not in (1.04, 3.0):
            raise ValueError(f"version must be 1.04 or 3.0, got {version!r}")
        if byte_order not in ("little", "big"):
            raise ValueError(f"byte_order must be 'little' or 'big', got {byte_order!r}")
        self.path = Path(path)
        self.version, self.with_z = float(version), bool(with_z and version == 3.0)
        self._o = "<" if byte_order == "little" else ">"
        self._bounds = (math.floor(bounds_m[0]), math.floor(bounds_m[1]), math.ceil(bounds_m[2]),
                        math.ceil(bounds_m[3]))
        self._dtype = _vehicle_dtype(self._o, self.with_z)
        self._vehicles: dict[str, int] = {}
        self._links: dict[str, int] = {}
        self._tmp: Path | None = None
        self._file = None
        self.steps = 0

    def open(self) -> TrjWriter:
        self._tmp = temp_path_for(self.path)
        self._file = open(self._tmp, "wb")
        o = self._o
        head = np.array([(FORMAT, b"L" if o == "<" else b"B", self.version)],
                        dtype=[("t", "u1"), ("e", "S1"), ("v", f"{o}f4")]).tobytes()
        if self.version == 3.0:
            head += np.array([1 if self.with_z else 0], dtype="u1").tobytes()
        head += np.array([(DIMENSIONS, 1, 1.0, *self._bounds)],
                         dtype=[("t", "u1"), ("u", "u1"), ("s", f"{o}f4"), ("x0", f"{o}i4"), ("y0", f"{o}i4"),
                                ("x1", f"{o}i4"), ("y1", f"{o}i4")]).tobytes()
        self._file.write(head)
        return self

    def _ids(self, keys, table: dict[str, int]) -> np.ndarray:
        return np.fromiter((table.setdefault(k, len(table) + 1) for k in keys), np.int32, len(keys))

    def write(self, frame) -> None:
        """One TIMESTEP record and a VEHICLE record per vehicle of ``frame``."""
        n = len(frame.ids)
        self._file.write(np.array([(TIMESTEP, frame.time_s)], dtype=[("t", "u1"), ("v", f"{self._o}f4")]).tobytes())
        self.steps += 1
        if not n:
            return
        rec = np.zeros(n, dtype=self._dtype)
        rec["type"] = VEHICLE
        rec["id"] = self._ids(frame.ids, self._vehicles)
        rec["link"] = self._ids(frame.edge_id, self._links)
        rec["lane"] = np.clip(np.asarray(frame.lane_index) + 1, 0, 255)
        u = np.column_stack([np.cos(frame.heading_rad), np.sin(frame.heading_rad)])
        half = 0.5 * np.asarray(frame.length_m)[:, None]
        front, rear = frame.xyz_m[:, :2] + half * u, frame.xyz_m[:, :2] - half * u
        rec["front_x"], rec["front_y"], rec["rear_x"], rec["rear_y"] = front[:, 0], front[:, 1], rear[:, 0], rear[:, 1]
        rec["length"], rec["width"] = frame.length_m, frame.width_m
        rec["speed"], rec["accel"] = frame.speed_mps, frame.accel_mps2
        if self.with_z:
            rec["front_z"] = frame.xyz_m[:, 2]
            rec["rear_z"] = frame.xyz_m[:, 2] - frame.length_m * np.sin(frame.slope_rad)
        self._file.write(rec.tobytes())

    def close(self) -> None:
        """Close the file, rename it into place and write the id side table beside it."""
        if self._file is None:
            return
        self._file.close()
        self._file = None
        os.replace(self._tmp, self.path)
        table = self.path.with_name(self.path.name + ".ids.csv")
        tmp = temp_path_for(table)
        with open(tmp, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["kind", "sumo_id", "trj_id"])
            w.writerows(("vehicle", k, v) for k, v in self._vehicles.items())
            w.writerows(("link", k, v) for k, v in self._links.items())
        os.replace(tmp, table)

    def discard(self) -> None:
        """Close and delete the temporary file: nothing is left under the final name."""
        if self._file is not None:
            self._file.close()
            self._file = None
            self._tmp.unlink(missing_ok=True)

    def __enter__(self) -> TrjWriter:
        return self.open()

    def __exit__(self, exc_type, exc, tb) -> None:
        """A ``with`` block that raises leaves no file (a converter's bad input); a run closes explicitly, so
        an interrupted run keeps its steps so far."""
        if exc_type is None:
            self.close()
        else:
            self.discard()


@dataclass(frozen=True)
class TrjFile:
    """A ``.trj`` read whole: header fields, and the vehicles of every time step."""

    byte_order: str
    version: float
    with_z: bool
    units: int
    scale: float
    bounds: tuple[int, int, int, int]
    times_s: np.ndarray  # (K,) float32
    vehicles: list[np.ndarray]  # per time step, a structured array of VEHICLE records


def read_trj(path: str | os.PathLike) -> TrjFile:
    """Parse a ``.trj`` (1.04 or 3.0, either byte order); a malformed file is a one-line error naming it."""
    data = Path(path).read_bytes()
    try:
        if not data or data[0] != FORMAT or data[1:2] not in (b"L", b"B"):
            raise ValueError("no FORMAT record at the start")
        o = "<" if data[1:2] == b"L" else ">"
        version = float(np.frombuffer(data, f"{o}f4", 1, 2)[0])
        pos = 6
        with_z = False
        if abs(version - 3.0) < 1e-6:
            with_z, pos = bool(data[6]), 7
        elif abs(version - 1.04) > 1e-6:
            raise ValueError(f"version {version:g} (expected 1.04 or 3.0)")
        if data[pos] != DIMENSIONS:
            raise ValueError("no DIMENSIONS record after FORMAT")
        units = data[pos + 1]
        scale = float(np.frombuffer(data, f"{o}f4", 1, pos + 2)[0])
        bounds = tuple(int(v) for v in np.frombuffer(data, f"{o}i4", 4, pos + 6))
        pos += 22
        dtype = _vehicle_dtype(o, with_z)
        times, vehicles = [], []
        while pos < len(data):
            kind = data[pos]
            if kind == TIMESTEP:
                times.append(np.frombuffer(data, f"{o}f4", 1, pos + 1)[0])
                pos += 5
                n = 0
                while pos + n * dtype.itemsize < len(data) and data[pos + n * dtype.itemsize] == VEHICLE:
                    n += 1
                if pos + n * dtype.itemsize > len(data):
                    raise ValueError(f"truncated VEHICLE record at byte {pos}")
                vehicles.append(np.frombuffer(data, dtype, n, pos).copy())
                pos += n * dtype.itemsize
            else:
                raise ValueError(f"unexpected record type {kind} at byte {pos}")
    except (ValueError, IndexError) as exc:
        raise UserError(f"{path}: not a valid SSAM .trj file: {exc}") from None
    return TrjFile("little" if o == "<" else "big", version, with_z, units, scale, bounds,
                   np.asarray(times, np.float32), vehicles)


FT_M = 0.3048


def trj_names(path: str | os.PathLike) -> tuple[dict[int, str], dict[int, str]]:
    """The side table ``<file>.ids.csv`` our writer leaves beside a ``.trj`` (vehicle and link names by their
    integer ids), or two empty maps when there is none or it cannot be read."""
    table = Path(f"{path}.ids.csv")
    vehicles: dict[int, str] = {}
    links: dict[int, str] = {}
    try:
        with open(table, newline="") as f:
            for row in csv.DictReader(f):
                (vehicles if row["kind"] == "vehicle" else links)[int(row["trj_id"])] = row["sumo_id"]
    except (OSError, KeyError, ValueError, TypeError):
        return {}, {}
    return vehicles, links


def trj_frames(trj: TrjFile, path: str | os.PathLike = "", step_s: float = 0.1, names=None):
    """The frames (:class:`~sumo_ai2.sim.state.VehicleFrame`) of a read ``.trj``, in SI units: centre = the
    middle of the front and rear bumper points, heading from rear to front, x/y times ``scale`` (and feet to
    metres for units 0), z the front's. No network: edge = ``link<id>``, lane = ``link<id>_<lane>``, lane
    position = the front's x (the format has none); vehicle class from the length (over 7 m: ``truck``, else ``passenger``; the format has no class). Times must
    be ``step_s`` apart: otherwise a one-line error naming the file and the time step. ``names``: the
    (vehicles, links) maps of :func:`trj_names`, whose names replace the integer ids (a round trip of our own
    files: lane ``<link name>_<lane - 1>`` as SUMO numbers lanes)."""
    from sumo_ai2.sim.state import VehicleFrame

    vehicle_names, link_names = names or ({}, {})

    unit = FT_M if trj.units == 0 else 1.0
    xy_scale = unit * (trj.scale or 1.0)
    prev = None
    for k, (t, rec) in enumerate(zip(trj.times_s, trj.vehicles)):
        t = round(float(t), 4)
        if prev is not None and abs(t - prev - step_s) > 1e-3:
            raise UserError(f"{path}: time step {k} at {t:g} s follows {prev:g} s; the analysis needs {step_s:g} s "
                            "steps")
        prev = t
        front = np.column_stack([rec["front_x"], rec["front_y"]]).astype(np.float64) * xy_scale
        rear = np.column_stack([rec["rear_x"], rec["rear_y"]]).astype(np.float64) * xy_scale
        d = front - rear
        length = rec["length"].astype(np.float64) * unit
        z = rec["front_z"].astype(np.float64) * unit if trj.with_z else np.zeros(len(rec))
        rz = rec["rear_z"].astype(np.float64) * unit if trj.with_z else z
        run = np.maximum(np.hypot(d[:, 0], d[:, 1]), 1e-9)
        named = bool(link_names)
        link = [link_names.get(int(v), f"link{int(v)}") for v in rec["link"]]
        yield VehicleFrame(
            ids=tuple(vehicle_names.get(int(v), str(int(v))) for v in rec["id"]), time_s=t,
            xyz_m=np.column_stack([0.5 * (front + rear), z]), heading_rad=np.arctan2(d[:, 1], d[:, 0]),
            speed_mps=rec["speed"].astype(np.float64) * unit, accel_mps2=rec["accel"].astype(np.float64) * unit,
            slope_rad=np.arctan2(z - rz, run), length_m=length, width_m=rec["width"].astype(np.float64) * unit,
            lane_pos_m=front[:, 0], lat_pos_m=np.zeros(len(rec)), edge_id=tuple(link),
            lane_id=tuple(f"{e}_{int(n) - named}" for e, n in zip(link, rec["lane"])),
            vclass=tuple("truck" if v > 7.0 else "passenger" for v in length),
            lane_index=rec["lane"].astype(np.int64) - named)
