"""Stimulus-matched replay of car-following pairs in SUMO (libsumo) on a calibration test track.

One pair (:class:`~sumo_ai2.data.pairs.Pair`) is replayed on a straight, flat, single-lane track
(``networks/calibration``: several identical unconnected tracks, so that many pairs run in one libsumo
simulation): the leader is driven by its record (speed mode 0, ``setSpeed((x[k] - x[k-1]) / dt)``, which SUMO's
Euler update turns back into exactly the recorded position), the follower is inserted at its recorded position
and speed in the first frame and then driven by SUMO with the job's :class:`Driver` (any car-following model,
its attributes and ``<param>`` children, e.g. the driver-state device).

The leader gets the follower's attributes (with its own length, and no device): a driver of a type drives among
drivers of its type, so a Krauss follower's assumed leader deceleration (``apparentDecel``) is its own.
Randomness (Krauss ``sigma``, EIDM's and the driver-state device's error processes) comes from SUMO's ``--seed``;
a replay is deterministic for the same jobs, order and seed.
"""

from __future__ import annotations

import os
import subprocess
import tempfile
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from lxml import etree

from sumo_ai2.atomic import atomic_path
from sumo_ai2.clock import DT_S
from sumo_ai2.data.pairs import Pair
from sumo_ai2.errors import UserError
from sumo_ai2.sim._libsumo import libsumo, sumo_binary

START_MARGIN_M = 1.0
"""Gap between the track start and the follower's rear at insertion [m]."""
TRACK_LENGTH_M = 3000.0
"""Length of each calibration track [m] (an I-80 pair travels at most ~0.5 km)."""
TRACK_SPEED_MPS = 29.06
"""Speed limit of the calibration tracks: 65 mph, the I-80 limit [m/s]."""
TRACK_SPACING_M = 20.0
"""Lateral distance between the parallel tracks [m]."""
N_TRACKS = 128
"""Parallel tracks in the calibration network = pairs per libsumo run."""
DEVICE_PARAM_PREFIXES = ("device.", "has.")
"""``<param>`` keys that configure or equip a device (not given to the replayed leader)."""
REPLAY_FIXED = {"speedFactor": "1", "speedDev": "0", "maxSpeed": "50"}
"""Attributes of every replayed vehicle unless its driver sets them: the desired speed is the track's limit."""


@dataclass(frozen=True)
class Driver:
    """One simulated driver: a SUMO ``<vType>``'s attributes and ``<param>`` children, as SUMO reads them.

    Attributes:
        attributes: ``(name, value)`` pairs of the ``<vType>`` (``carFollowModel``, ``tau``, ...; no ``id``,
            ``length`` or ``vClass``, which the replay sets).
        params: ``(key, value)`` pairs of its ``<param>`` children (``has.driverstate.device``, ...).
    """

    attributes: tuple[tuple[str, str], ...]
    params: tuple[tuple[str, str], ...] = ()

    @classmethod
    def of(cls, attributes: Mapping[str, object], params: Mapping[str, object] | None = None) -> Driver:
        """From mappings; numbers are written with 4 decimals (the precision SUMO files of this package use)."""
        def text(v: object) -> str:
            return f"{v:.4f}" if isinstance(v, float) else str(v)
        return cls(tuple((k, text(v)) for k, v in attributes.items()),
                   tuple((k, text(v)) for k, v in (params or {}).items()))

    def vtype(self, vtype_id: str, length_m: float | None = None, devices: bool = True) -> etree._Element:
        """The ``<vType>`` element (vClass passenger), with ``length`` and the device params if asked."""
        attrib = {"id": vtype_id, "vClass": "passenger", **REPLAY_FIXED, **dict(self.attributes)}
        if length_m is not None:
            attrib["length"] = f"{length_m:.4f}"
        element = etree.Element("vType", attrib)
        for key, value in self.params:
            if devices or not key.startswith(DEVICE_PARAM_PREFIXES):
                etree.SubElement(element, "param", key=key, value=value)
        return element


@dataclass(frozen=True)
class Replay:
    """One simulated pair; frame k of the arrays matches frame k of the record.

    Attributes:
        leader_front_m: replayed leader front position, shape ``(T,)`` [m] (record frame, track offset removed).
        follower_front_m: simulated follower front position, shape ``(T,)`` [m].
        follower_speed_mps: simulated follower speed, shape ``(T,)`` [m/s].
        collided: SUMO reported a collision of the follower in some step.
    """

    leader_front_m: np.ndarray
    follower_front_m: np.ndarray
    follower_speed_mps: np.ndarray
    collided: bool

    @property
    def spacing_m(self) -> np.ndarray:
        """Simulated front-to-front spacing, shape ``(T,)`` [m]."""
        return self.leader_front_m - self.follower_front_m


# ----------------------------------------------------------------------------------------------- network


def n_tracks_of(net: str | os.PathLike) -> int:
    """Number of ``track<i>`` edges in a calibration net file."""
    return len(_track_speeds_mps(net))


def _track_speeds_mps(net: str | os.PathLike) -> list[float]:
    root = etree.parse(str(net)).getroot()
    return [float(e.find("lane").get("speed")) for e in root.iter("edge") if e.get("id", "").startswith("track")]


def track_network(directory: str | os.PathLike, n_tracks: int = N_TRACKS) -> Path:
    """``<directory>/calibration.net.xml``, built with netconvert when missing: ``n_tracks`` parallel,
    unconnected, straight, flat one-lane edges ``track<i>`` of :data:`TRACK_LENGTH_M` (plain XML beside it)."""
    directory = Path(directory)
    net = directory / "calibration.net.xml"
    if net.is_file():
        return net
    directory.mkdir(parents=True, exist_ok=True)
    nodes, edges = etree.Element("nodes"), etree.Element("edges")
    for i in range(n_tracks):
        y = f"{-TRACK_SPACING_M * i:g}"
        etree.SubElement(nodes, "node", id=f"t{i}a", x="0", y=y, z="0")
        etree.SubElement(nodes, "node", id=f"t{i}b", x=f"{TRACK_LENGTH_M:g}", y=y, z="0")
        etree.SubElement(edges, "edge", id=f"track{i}", attrib={"from": f"t{i}a", "to": f"t{i}b"},
                         numLanes="1", speed=f"{TRACK_SPEED_MPS:g}")
    for tree, name in ((nodes, "calibration.nod.xml"), (edges, "calibration.edg.xml")):
        etree.ElementTree(tree).write(str(directory / name), pretty_print=True, xml_declaration=True,
                                      encoding="UTF-8")
    done = subprocess.run(
        [str(sumo_binary("netconvert")), "-n", "calibration.nod.xml", "-e", "calibration.edg.xml", "-o", "stdout",
         "--offset.disable-normalization", "--no-turnarounds"], cwd=directory, capture_output=True, text=True)
    if done.returncode != 0:
        raise RuntimeError(f"netconvert failed: {done.stderr.strip()}")
    with atomic_path(net) as tmp:
        tmp.write_text(done.stdout[:done.stdout.rindex("</net>")] + "</net>\n")  # drop "Success."
    return net


# ----------------------------------------------------------------------------------------------- simulation


def _offset_m(pair: Pair) -> float:
    """Track position minus record position of the follower's front (its rear starts at the margin)."""
    return pair.follower_length_m + START_MARGIN_M - pair.follower_front_m[0]


def _batch_routes(jobs: Sequence[tuple[Pair, Driver]]) -> etree._Element:
    root = etree.Element("routes")
    for j, (pair, driver) in enumerate(jobs):
        root.append(driver.vtype(f"L{j}", pair.leader_length_m, devices=False))
        root.append(driver.vtype(f"F{j}", pair.follower_length_m))
        etree.SubElement(root, "route", id=f"r{j}", edges=f"track{j}")
    for j, (pair, _) in enumerate(jobs):
        offset = _offset_m(pair)
        for who, front, speed in (("L", pair.leader_front_m, pair.leader_speed_mps),
                                  ("F", pair.follower_front_m, pair.follower_speed_mps)):
            etree.SubElement(root, "vehicle", id=f"{who}{j}", type=f"{who}{j}", route=f"r{j}", depart="0",
                             departPos=f"{front[0] + offset:.4f}", departSpeed=f"{speed[0]:.4f}",
                             departLane="0", insertionChecks="none")
    return root


def _run_batch(jobs: Sequence[tuple[Pair, Driver]], net: Path, seed: int) -> list[Replay]:
    """All ``jobs`` at once, job j on ``track<j>``; one libsumo start/close."""
    ls = libsumo()
    n_steps = max(p.n_frames for p, _ in jobs)
    leader_x = np.full((len(jobs), n_steps), np.nan)
    follower_x, follower_v = leader_x.copy(), leader_x.copy()
    collided = np.zeros(len(jobs), dtype=bool)
    with tempfile.TemporaryDirectory(prefix="sumo_ai2_replay_") as tmp:
        routes = Path(tmp) / "pairs.rou.xml"
        etree.ElementTree(_batch_routes(jobs)).write(str(routes), encoding="UTF-8")
        ls.start([str(sumo_binary("sumo")), "-n", str(net), "-r", str(routes), "--step-length", f"{DT_S}",
                  "--begin", "0", "--no-step-log", "--no-warnings", "--collision.action", "warn",
                  "--time-to-teleport", "-1", "--seed", str(seed)])
        try:
            ls.simulationStep()  # inserts every vehicle at its departPos / departSpeed (frame 0)
            for j in range(len(jobs)):
                ls.vehicle.setSpeedMode(f"L{j}", 0)
            for k in range(n_steps):
                live = [j for j, (p, _) in enumerate(jobs) if k < p.n_frames]
                if k > 0:
                    for j in live:
                        x = jobs[j][0].leader_front_m
                        ls.vehicle.setSpeed(f"L{j}", (x[k] - x[k - 1]) / DT_S)
                    ls.simulationStep()
                    hit = set(ls.simulation.getCollidingVehiclesIDList())
                    collided[[j for j in live if f"F{j}" in hit]] = True
                for j in live:
                    leader_x[j, k] = ls.vehicle.getLanePosition(f"L{j}")
                    follower_x[j, k] = ls.vehicle.getLanePosition(f"F{j}")
                    follower_v[j, k] = ls.vehicle.getSpeed(f"F{j}")
                for j, (p, _) in enumerate(jobs):
                    if p.n_frames == k + 1:
                        ls.vehicle.remove(f"L{j}")
                        ls.vehicle.remove(f"F{j}")
        finally:
            ls.close()
    out = []
    for j, (pair, _) in enumerate(jobs):
        offset, t = _offset_m(pair), pair.n_frames
        out.append(Replay(leader_x[j, :t] - offset, follower_x[j, :t] - offset, follower_v[j, :t].copy(),
                          bool(collided[j])))
    return out


def simulate(jobs: Sequence[tuple[Pair, Driver]], net: str | os.PathLike, seed: int = 0,
             progress: Callable[[int], None] | None = None) -> list[Replay]:
    """Replay every (pair, driver) job; as many jobs per libsumo run as the net has tracks.

    libsumo holds one simulation per process: this starts and closes its own, so never call it while another
    libsumo simulation of the same process is running.

    Jobs are packed longest first so each run's length matches its jobs; run ``i`` gets SUMO seed
    ``seed + i``. ``progress(n)`` is called after each run with the number of jobs it finished.
    """
    net = Path(net)
    speeds = _track_speeds_mps(net)
    per_run, limit_mps = len(speeds), min(speeds)
    for pair, _ in jobs:  # SUMO refuses (fatally) a departure faster than the lane allows
        fastest = max(pair.leader_speed_mps[0], pair.follower_speed_mps[0])
        if fastest > limit_mps:
            raise UserError(f"pair follower {pair.follower_id} at frame {pair.first_frame}: speed {fastest:.2f} m/s "
                            f"exceeds the calibration track's limit {limit_mps:.2f} m/s")
    order = sorted(range(len(jobs)), key=lambda i: -jobs[i][0].n_frames)
    out: list[Replay | None] = [None] * len(jobs)
    for run, start in enumerate(range(0, len(order), per_run)):
        chunk = order[start:start + per_run]
        for i, replay in zip(chunk, _run_batch([jobs[i] for i in chunk], net, seed + run)):
            out[i] = replay
        if progress is not None:
            progress(len(chunk))
    return out  # type: ignore[return-value]
