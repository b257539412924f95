"""Stimulus-matched replay of car-following pairs and platoons in SUMO (libsumo) on a calibration test track.

One pair (:class:`~sumo_ai2.data.pairs.Pair`) is replayed on a straight, flat, single-lane track
(``networks/calibration``: several identical unconnected tracks, so that many pairs run in one libsumo
simulation): the leader is driven by its record (speed mode 0, ``setSpeed((x[k] - x[k-1]) / dt)``, which SUMO's
Euler update turns back into exactly the recorded position), the follower is inserted at its recorded position
and speed in the first frame and then driven by SUMO with the job's :class:`Driver` (any car-following model,
its attributes and ``<param>`` children, e.g. the driver-state device). A platoon
(:class:`~sumo_ai2.data.platoons.Platoon`) is replayed the same way with all its followers inserted at their
recorded positions and speeds and then simulated, each behind the simulated car ahead of it.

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
from sumo_ai2.data.platoons import Platoon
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


def track_network(directory: str | os.PathLike, n_tracks: int = N_TRACKS, speed_mps: float = TRACK_SPEED_MPS) -> Path:
    """The calibration net in ``directory``, built with netconvert when missing: ``n_tracks`` parallel,
    unconnected, straight, flat one-lane edges ``track<i>`` of :data:`TRACK_LENGTH_M` with speed limit
    ``speed_mps`` (plain XML beside it). ``calibration.net.xml`` at the I-80 limit, else
    ``calibration_<speed>mps.net.xml``."""
    directory = Path(directory)
    stem = "calibration" if speed_mps == TRACK_SPEED_MPS else f"calibration_{speed_mps:g}mps"
    net = directory / f"{stem}.net.xml"
    if net.is_file():
        return net
    directory.mkdir(parents=True, exist_ok=True)
    nodes, edges = etree.Element("nodes"), etree.Element("edges")
    for i in range(n_tracks):
        y = f"{-TRACK_SPACING_M * i:g}"
        etree.SubElement(nodes, "node", id=f"t{i}a", x="0", y=y, z="0")
        etree.SubElement(nodes, "node", id=f"t{i}b", x=f"{TRACK_LENGTH_M:g}", y=y, z="0")
        etree.SubElement(edges, "edge", id=f"track{i}", attrib={"from": f"t{i}a", "to": f"t{i}b"},
                         numLanes="1", speed=f"{speed_mps:g}")
    for tree, name in ((nodes, f"{stem}.nod.xml"), (edges, f"{stem}.edg.xml")):
        etree.ElementTree(tree).write(str(directory / name), pretty_print=True, xml_declaration=True,
                                      encoding="UTF-8")
    done = subprocess.run(
        [str(sumo_binary("netconvert")), "-n", f"{stem}.nod.xml", "-e", f"{stem}.edg.xml", "-o", "stdout",
         "--offset.disable-normalization", "--no-turnarounds"], cwd=directory, capture_output=True, text=True)
    if done.returncode != 0:
        raise RuntimeError(f"netconvert failed: {done.stderr.strip()}")
    with atomic_path(net) as tmp:
        tmp.write_text(done.stdout[:done.stdout.rindex("</net>")] + "</net>\n")  # drop "Success."
    return net


# ----------------------------------------------------------------------------------------------- simulation


@dataclass(frozen=True)
class PlatoonReplay:
    """One simulated platoon; column k of the arrays matches frame k of the record.

    Attributes:
        front_m: front positions, shape ``(k + 1, T)`` [m] (record frame, track offset removed); row 0 the
            replayed leader, row i simulated follower i.
        speed_mps: speeds as SUMO reports them, shape ``(k + 1, T)`` [m/s].
        collided: SUMO reported a collision of follower i in some step, shape ``(k,)`` bool.
    """

    front_m: np.ndarray
    speed_mps: np.ndarray
    collided: np.ndarray

    def link(self, i: int) -> Replay:
        """Follower ``i`` (1-based) behind the vehicle ahead of it (replayed leader or simulated follower)."""
        return Replay(self.front_m[i - 1], self.front_m[i], self.speed_mps[i], bool(self.collided[i - 1]))


def _vehicle_id(j: int, i: int) -> str:
    """SUMO id of vehicle ``i`` (0 the leader) of job ``j``; a pair's follower is ``F<j>`` as ever."""
    return f"L{j}" if i == 0 else f"F{j}" if i == 1 else f"F{j}_{i}"


def _offset_m(platoon: Platoon) -> float:
    """Track position minus record position (the last follower's rear starts at the margin)."""
    return float(platoon.length_m[-1] + START_MARGIN_M - platoon.front_m[-1, 0])


def _batch_routes(jobs: Sequence[tuple[Platoon, Sequence[Driver]]]) -> etree._Element:
    root = etree.Element("routes")
    for j, (platoon, drivers) in enumerate(jobs):
        root.append(drivers[0].vtype(_vehicle_id(j, 0), platoon.length_m[0], devices=False))
        for i, driver in enumerate(drivers, start=1):
            root.append(driver.vtype(_vehicle_id(j, i), platoon.length_m[i]))
        etree.SubElement(root, "route", id=f"r{j}", edges=f"track{j}")
    for j, (platoon, _) in enumerate(jobs):
        offset = _offset_m(platoon)
        for i in range(platoon.n_followers + 1):
            vid = _vehicle_id(j, i)
            etree.SubElement(root, "vehicle", id=vid, type=vid, route=f"r{j}", depart="0",
                             departPos=f"{platoon.front_m[i, 0] + offset:.4f}",
                             departSpeed=f"{platoon.speed_mps[i, 0]:.4f}", departLane="0", insertionChecks="none")
    return root


def _run_batch(jobs: Sequence[tuple[Platoon, Sequence[Driver]]], net: Path, seed: int) -> list[PlatoonReplay]:
    """All ``jobs`` at once, job j on ``track<j>``; one libsumo start/close."""
    ls = libsumo()
    n_steps = max(p.n_frames for p, _ in jobs)
    ids = [[_vehicle_id(j, i) for i in range(p.n_followers + 1)] for j, (p, _) in enumerate(jobs)]
    front = [np.full((p.n_followers + 1, p.n_frames), np.nan) for p, _ in jobs]
    speed = [x.copy() for x in front]
    collided = [np.zeros(p.n_followers, dtype=bool) for p, _ in jobs]
    with tempfile.TemporaryDirectory(prefix="sumo_ai2_replay_") as tmp:
        routes = Path(tmp) / "pairs.rou.xml"
        etree.ElementTree(_batch_routes(jobs)).write(str(routes), encoding="UTF-8")
        ls.start([str(sumo_binary("sumo")), "-n", str(net), "-r", str(routes), "--step-length", f"{DT_S}",
                  "--begin", "0", "--no-step-log", "--no-warnings", "--collision.action", "warn",
                  "--time-to-teleport", "-1", "--seed", str(seed)])
        try:
            ls.simulationStep()  # inserts every vehicle at its departPos / departSpeed (frame 0)
            for j in range(len(jobs)):
                ls.vehicle.setSpeedMode(ids[j][0], 0)
            for k in range(n_steps):
                live = [j for j, (p, _) in enumerate(jobs) if k < p.n_frames]
                if k > 0:
                    for j in live:
                        x = jobs[j][0].front_m[0]
                        ls.vehicle.setSpeed(ids[j][0], (x[k] - x[k - 1]) / DT_S)
                    ls.simulationStep()
                    hit = set(ls.simulation.getCollidingVehiclesIDList())
                    for j in live:
                        collided[j] |= [vid in hit for vid in ids[j][1:]]
                for j in live:
                    for i, vid in enumerate(ids[j]):
                        front[j][i, k] = ls.vehicle.getLanePosition(vid)
                        speed[j][i, k] = ls.vehicle.getSpeed(vid)
                for j, (p, _) in enumerate(jobs):
                    if p.n_frames == k + 1:
                        for vid in ids[j]:
                            ls.vehicle.remove(vid)
        finally:
            ls.close()
    return [PlatoonReplay(front[j] - _offset_m(p), speed[j], collided[j]) for j, (p, _) in enumerate(jobs)]


def simulate_platoons(jobs: Sequence[tuple[Platoon, Sequence[Driver]]], net: str | os.PathLike, seed: int = 0,
                      progress: Callable[[int], None] | None = None) -> list[PlatoonReplay]:
    """Replay every (platoon, one driver per follower) job; as many jobs per libsumo run as the net has tracks.

    libsumo holds one simulation per process: this starts and closes its own, so never call it while another
    libsumo simulation of the same process is running.

    Jobs are packed longest first so each run's length matches its jobs; run ``i`` gets SUMO seed
    ``seed + i``. ``progress(n)`` is called after each run with the number of jobs it finished.
    """
    net = Path(net)
    speeds = _track_speeds_mps(net)
    per_run, limit_mps = len(speeds), min(speeds)
    for platoon, drivers in jobs:
        if len(drivers) != platoon.n_followers:
            raise ValueError(f"platoon of {platoon.n_followers} followers given {len(drivers)} drivers")
        fastest = float(platoon.speed_mps[:, 0].max())  # SUMO refuses (fatally) a departure faster than allowed
        if fastest > limit_mps:
            raise UserError(f"pair follower {platoon.vehicle_ids[1]} at frame {platoon.first_frame}: speed "
                            f"{fastest:.2f} m/s exceeds the calibration track's limit {limit_mps:.2f} m/s")
    order = sorted(range(len(jobs)), key=lambda i: -jobs[i][0].n_frames)
    out: list[PlatoonReplay | None] = [None] * len(jobs)
    for run, start in enumerate(range(0, len(order), per_run)):
        chunk = order[start:start + per_run]
        for i, replay in zip(chunk, _run_batch([jobs[i] for i in chunk], net, seed + run)):
            out[i] = replay
        if progress is not None:
            progress(len(chunk))
    return out  # type: ignore[return-value]


def simulate(jobs: Sequence[tuple[Pair, Driver]], net: str | os.PathLike, seed: int = 0,
             progress: Callable[[int], None] | None = None) -> list[Replay]:
    """Replay every (pair, driver) job: :func:`simulate_platoons` with platoons of one follower."""
    replays = simulate_platoons([(Platoon.of_pair(p), (d,)) for p, d in jobs], net, seed, progress)
    return [r.link(1) for r in replays]
