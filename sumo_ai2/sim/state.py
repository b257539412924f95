"""Every vehicle's state at one step, in the package's conventions.

SUMO reports the front-bumper centre and a compass angle in degrees (0 = north, clockwise). The package uses
the geometric centre and a math heading in radians (0 = +x, counter-clockwise); the conversion happens here
and nowhere else:

    heading = radians(90 - angle_deg)                  (wrapped to [-pi, pi))
    centre_xy = front_xy - length / 2 * (cos heading, sin heading)
    centre_z = front_z

The shift is horizontal only: on a grade alpha the true centre lies a further length/2 * (1 - cos alpha) back
and length/2 * sin alpha lower (0.2 mm and 0.1 m for a 5 m car on a 4 % grade); ``z_m`` is the front's.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from itertools import chain

import numpy as np

from sumo_ai2.arrays import wrap_angle

from sumo_ai2.sim._libsumo import libsumo, vehicle_getter


def state_time_s() -> float:
    """Time [s] of the vehicle states libsumo reports now, as SUMO's outputs (FCD, SSM) label it.

    In the step of time t SUMO moves the vehicles to their state at t, inserts departures, writes outputs
    labelled t and only then advances its clock: after ``simulationStep()``, ``simulation.getTime()`` is
    t + dt while every getter reports the state at t. So: ``getTime() - getDeltaT()``.
    """
    sim = libsumo().simulation
    return round(float(sim.getTime() - sim.getDeltaT()), 9)


def sumo_to_package(
    front_xyz: np.ndarray, angle_deg: np.ndarray, length_m: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Convert SUMO's front-bumper position and compass angle to centre position and math heading.

    Args:
        front_xyz: (..., 3) front-bumper centre [m].
        angle_deg: (...,) SUMO angle [deg], 0 = north, clockwise.
        length_m: (...,) vehicle length [m].

    Returns:
        centre_xyz (..., 3) [m] (horizontal shift only, see the module docstring) and heading_rad (...,) in
        [-pi, pi).
    """
    front_xyz = np.asarray(front_xyz, dtype=np.float64)
    heading_rad = np.radians(90.0 - np.asarray(angle_deg, dtype=np.float64))
    heading_rad = wrap_angle(heading_rad)
    half = 0.5 * np.asarray(length_m, dtype=np.float64)
    centre = front_xyz.copy()
    centre[..., 0] -= half * np.cos(heading_rad)
    centre[..., 1] -= half * np.sin(heading_rad)
    return centre, heading_rad


@dataclass(frozen=True)
class VehicleFrame:
    """All vehicles in the network at one simulation time (N vehicles, SUMO's id order).

    Attributes:
        ids: (N,) SUMO vehicle ids.
        time_s: time of these states [s], as SUMO's outputs label it (see :func:`state_time_s`).
        xyz_m: (N, 3) geometric centre [m] (see :func:`sumo_to_package`).
        heading_rad: (N,) math heading [rad], 0 = +x, counter-clockwise, in [-pi, pi).
        speed_mps: (N,) speed [m/s].
        accel_mps2: (N,) longitudinal acceleration [m/s^2].
        slope_rad: (N,) road slope under the vehicle [rad], positive uphill.
        length_m: (N,) vehicle length [m].
        width_m: (N,) vehicle width [m].
        lane_pos_m: (N,) front-bumper position along the lane [m] (SUMO's, along the 3-D lane).
        lat_pos_m: (N,) lateral offset from the lane centre line [m], positive left.
        edge_id: (N,) edge ids (internal junction edges start with ':').
        lane_id: (N,) lane ids (``<edge>_<index>``).
        vclass: (N,) SUMO vehicle classes (``passenger``, ``truck``, ...).
        lane_index: (N,) lane index on the edge, 0 = rightmost.
    """

    ids: tuple[str, ...]
    time_s: float
    xyz_m: np.ndarray
    heading_rad: np.ndarray
    speed_mps: np.ndarray
    accel_mps2: np.ndarray
    slope_rad: np.ndarray
    length_m: np.ndarray
    width_m: np.ndarray
    lane_pos_m: np.ndarray
    lat_pos_m: np.ndarray
    edge_id: tuple[str, ...]
    lane_id: tuple[str, ...]
    vclass: tuple[str, ...]
    lane_index: np.ndarray

    def __len__(self) -> int:
        return len(self.ids)

    @cached_property
    def lane_array(self) -> np.ndarray:
        """(N,) object array of ``lane_id``, built once per frame."""
        return np.asarray(self.lane_id, dtype=object)

    @cached_property
    def edge_array(self) -> np.ndarray:
        """(N,) object array of ``edge_id``, built once per frame."""
        return np.asarray(self.edge_id, dtype=object)


#: libsumo vehicle getters that return one float, in the order :class:`FramePuller` unpacks them.
_FLOAT_GETTERS = (
    "getAngle", "getSpeed", "getAcceleration", "getSlope", "getLanePosition", "getLateralLanePosition"
)
_GETTERS = _FLOAT_GETTERS + ("getIDList", "getPosition3D", "getLaneID", "getLength", "getWidth",
                             "getVehicleClass")


class FramePuller:
    """Pulls :class:`VehicleFrame` s with libsumo getters (the fastest way with libsumo).

    Length, width and class are read once per vehicle and cached (dropped when the vehicle leaves); edge and
    lane index come from the lane id (``<edge>_<index>``) through a per-lane cache. Use one puller per run;
    a vehicle's later ``setLength``/``setWidth``/``setType`` through TraCI is not seen.
    """

    def __init__(self) -> None:
        self._static: dict[str, tuple[float, float, str]] = {}
        self._lanes: dict[str, tuple[str, int]] = {}
        self._get = {name: vehicle_getter(name) for name in _GETTERS}

    def _static_of(self, vid: str) -> tuple[float, float, str]:
        get = self._get
        entry = (get["getLength"](vid), get["getWidth"](vid), get["getVehicleClass"](vid))
        self._static[vid] = entry
        return entry

    def _lane_of(self, lane_id: str) -> tuple[str, int]:
        edge, _, index = lane_id.rpartition("_")
        entry = (edge, int(index)) if index.isdigit() else (lane_id, -1)
        self._lanes[lane_id] = entry
        return entry

    def __call__(self) -> VehicleFrame:
        get = self._get
        ids = get["getIDList"]()
        n = len(ids)
        if len(self._static) > 2 * n + 64:  # forget vehicles that left
            self._static = {k: self._static[k] for k in ids if k in self._static}
        get_static, get_lane = self._static.get, self._lanes.get
        static = [get_static(k) or self._static_of(k) for k in ids]
        lane_id = tuple(map(get["getLaneID"], ids))
        lanes = [get_lane(k) or self._lane_of(k) for k in lane_id]
        front = np.fromiter(chain.from_iterable(map(get["getPosition3D"], ids)), np.float64, 3 * n)
        dynamic = [np.fromiter(map(get[name], ids), np.float64, n) for name in _FLOAT_GETTERS]
        angle, speed, accel, slope_deg, lane_pos, lat_pos = dynamic
        length, width, vclass = zip(*static) if n else ((), (), ())
        edge_id, lane_index = zip(*lanes) if n else ((), ())
        length_m = np.array(length, dtype=np.float64)
        centre, heading = sumo_to_package(front.reshape(n, 3), angle, length_m)
        return VehicleFrame(
            ids=tuple(ids),
            time_s=state_time_s(),
            xyz_m=centre,
            heading_rad=heading,
            speed_mps=speed,
            accel_mps2=accel,
            slope_rad=np.radians(slope_deg),
            length_m=length_m,
            width_m=np.array(width, dtype=np.float64),
            lane_pos_m=lane_pos,
            lat_pos_m=lat_pos,
            edge_id=edge_id,
            lane_id=lane_id,
            vclass=vclass,
            lane_index=np.array(lane_index, dtype=np.int64),
        )
