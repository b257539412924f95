"""Counterfactual branches: the same simulation state continued with and without a host's braking.

Why: on recorded traffic a host's future follows from its history, so a predictor conditioned on the host plan
learns nothing from the plan (``sumo-ai2 tables``, host-plan response). A branch pair shows what the plan
changes: from one saved state, arm ``brake`` sends each chosen host into a braking manoeuvre and arm ``keep``
lets it drive on; every other vehicle reacts as SUMO's car-following model makes it. The two arms share history
and start from the same random-number state (``--save-state.rng``); SUMO draws driver noise per lane, so the
streams part once a host's braking changes the draws on its lane, and vehicles it cannot influence differ
between the arms by driver noise only.

``record_branches`` runs the scenario once; every ``every_s`` seconds from ``first_s`` it saves the state,
picks up to ``hosts`` vehicles at least ``spacing_m`` apart (moving faster than ``min_speed_mps``, with 3 s
of history), runs the two arms for 5 s each, and reloads the state to go on. A brake-arm host slows down
with a deceleration drawn from ``decel_mps2`` for a duration drawn from ``duration_s`` (SUMO ``slowDown``;
it drives normally again afterwards, a stop ends it early).

Output: one trajectory table (``trajectories/1``). Arm ``brake`` keeps the original frames, arm ``keep`` is
shifted by :data:`KEEP_FRAME_OFFSET` frames, and track ids carry the arm and branch (``<id>#b<k>`` /
``<id>#k<k>``), so scenes of different arms and branches never see each other (branches are more than 5 s
apart, so no branch has rows at another's t0). Vehicles within
``window_radius_m`` of a host at t0 keep their whole 8 s window (30 history + 50 future frames); vehicles
within ``context_radius_m`` keep only frames t0 - 10 and t0, which the leader-chain features read. The file
metadata ``sumo_ai2_branches`` lists the hosts (JSON: arm ids, t0 frame, speed, target speed, duration); read it
with :func:`sumo_ai2.data.branches.read_branch_hosts`.

SUMO cannot reload a state whose vehicles come from ``from``/``to`` flows, so the demand is first expanded into
explicit routes with ``duarouter`` (:func:`expand_routes`; same flows, seeded). After a reload SUMO freezes a
few vehicles in place while they report their speed (:func:`_drop_frozen`); they are removed from the simulation
as soon as they stop moving, in the arms and in the main run alike, and the metadata counts them
(``frozen_removed``). A host removed so in either arm is dropped from the host list.
"""

from __future__ import annotations

import collections
import dataclasses
import json
import re
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
from lxml import etree
from tqdm import tqdm

from sumo_ai2.data.branches import BRANCHES_KEY, arm_suffixes
from sumo_ai2.errors import UserError
from sumo_ai2.sim._libsumo import libsumo, sumo_binary
from sumo_ai2.clock import DT_S
from sumo_ai2.sim.recorder import TrajectoryRecorder
from sumo_ai2.sim.session import SumoSession
from sumo_ai2.sim.state import FramePuller, VehicleFrame

KEEP_FRAME_OFFSET = 1_000_000  #: frames added to arm ``keep`` (10^5 s later than any recording)
HISTORY_FRAMES, FUTURE_FRAMES, LEAD_LAG_FRAMES = 30, 50, 10


@dataclasses.dataclass(frozen=True)
class BranchConfig:
    """How branches are drawn (see the module docstring); times [s], distances [m], accelerations [m/s^2]."""

    every_s: float = 6.0
    first_s: float = 60.0
    hosts: int = 25
    spacing_m: float = 150.0
    min_speed_mps: float = 5.0
    decel_mps2: tuple[float, float] = (1.0, 4.0)
    duration_s: tuple[float, float] = (2.0, 5.0)
    window_radius_m: float = 45.0
    context_radius_m: float = 200.0
    x_range_m: tuple[float, float] = (300.0, 4700.0)  # hosts away from the network's ends and the overpass

    def __post_init__(self) -> None:
        if not self.every_s > FUTURE_FRAMES * DT_S:
            raise ValueError(f"BranchConfig.every_s must exceed the 5 s future, got {self.every_s}")


def expand_routes(sumocfg: Path, out_dir: Path, seed: int) -> tuple[Path, Path, list[Path]]:
    """Flows with from/to -> vehicles with explicit routes. Returns (net, routed file, additional files)."""
    root = etree.parse(str(sumocfg)).getroot()

    def files(tag: str) -> list[Path]:
        return [sumocfg.parent / v.strip() for e in root.iter(tag) for v in (e.get("value") or "").split(",") if v.strip()]

    net, routes, additional = files("net-file"), files("route-files"), files("additional-files")
    if not net or not routes:
        raise UserError(f"configuration file {sumocfg}: needs a net-file and route-files")
    out = out_dir / "routed.rou.xml"
    cmd = [str(sumo_binary("duarouter")), "-n", str(net[0]), "-r", ",".join(map(str, routes)), "-o", str(out),
           "--seed", str(seed), "--no-step-log", "true", "--no-warnings", "true"]
    if additional:
        cmd += ["--additional-files", ",".join(map(str, additional))]
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode != 0:
        raise UserError(f"duarouter failed on {sumocfg}: {' '.join(done.stderr.split())[:300]}")
    known = {e.get("id") for path in additional for e in etree.parse(str(path)).getroot().iter("vType", "vTypeDistribution")}
    tree = etree.parse(str(out))
    for element in list(tree.getroot().iter("vType", "vTypeDistribution")):
        if element.get("id") in known:  # defined in the additional files already; SUMO refuses a second one
            element.getparent().remove(element)
    tree.write(str(out))
    return net[0], out, additional


def _subset(frame: VehicleFrame, keep: np.ndarray, suffix: str, frame_shift: int) -> VehicleFrame:
    """The vehicles ``keep`` (bool (N,)) of ``frame`` with ids + ``suffix`` and time shifted by whole frames."""
    idx = np.nonzero(keep)[0]
    fields = {}
    for f in dataclasses.fields(VehicleFrame):
        value = getattr(frame, f.name)
        if f.name == "time_s":
            fields[f.name] = value + frame_shift * DT_S
        elif f.name == "ids":
            fields[f.name] = tuple(frame.ids[i] + suffix for i in idx)
        elif isinstance(value, tuple):
            fields[f.name] = tuple(value[i] for i in idx)
        else:
            fields[f.name] = value[idx]
    return VehicleFrame(**fields)


def _pick_hosts(frame: VehicleFrame, history: set, cfg: BranchConfig, rng: np.random.Generator) -> list[int]:
    """Indices of hosts: moving, with full history, in the x range, pairwise >= spacing apart (random order)."""
    x, y = frame.xyz_m[:, 0], frame.xyz_m[:, 1]
    ok = ((frame.speed_mps > cfg.min_speed_mps) & (x > cfg.x_range_m[0]) & (x < cfg.x_range_m[1])
          & np.array([v in history for v in frame.ids]) & np.array([not e.startswith(":") for e in frame.edge_id]))
    chosen: list[int] = []
    for i in rng.permutation(np.nonzero(ok)[0]):
        if all(np.hypot(x[i] - x[j], y[i] - y[j]) >= cfg.spacing_m for j in chosen):
            chosen.append(int(i))
            if len(chosen) == cfg.hosts:
                break
    return chosen


_LC_STATE = re.compile(r'lcStateBase="([^"]*)"')


def _trim_lane_change_state(state: Path) -> None:
    """Work around a SUMO state round-trip bug: a vehicle's ``lcStateBase`` (normally 1-3 numbers) can double
    in length with every save/load cycle (seen on vehicles in a standing collision), which makes the state file
    grow without bound (377 MB after 35 branches). Keep its first 3 numbers."""
    text = state.read_text()
    fixed = _LC_STATE.sub(lambda m: 'lcStateBase="%s"' % " ".join(m.group(1).split()[:3]), text)
    if fixed != text:
        state.write_text(fixed)


FROZEN_MIN_SPEED_MPS = 0.5


def _drop_frozen(prev: VehicleFrame, frame: VehicleFrame) -> tuple[VehicleFrame, list[str]]:
    """Work around a SUMO ``loadState`` defect (SUMO 1.28; continuous lane changes): some time after a state is
    reloaded a few vehicles stop moving while they keep reporting their speed (up to 37 m/s) and stay so for
    good, and the drivers behind them queue behind a phantom. On the highway branch recording before this guard
    982 of 76,792 tracks (1.3 %) froze, mostly on the outflow edges and just past the on-ramp merges; never in
    an unbranched run. A vehicle that reports more than :data:`FROZEN_MIN_SPEED_MPS` in both frames but sits at
    exactly the same position (a moving vehicle covers 0.05 m or more per step) is removed from the simulation
    and from ``frame``. Returns the cleaned frame and the removed ids."""
    where = {v: i for i, v in enumerate(prev.ids)}
    pairs = [(j, where[v]) for j, v in enumerate(frame.ids) if v in where]
    if not pairs:
        return frame, []
    j, i = np.array(pairs).T
    still = np.all(frame.xyz_m[j] == prev.xyz_m[i], axis=1)
    frozen = j[still & (frame.speed_mps[j] > FROZEN_MIN_SPEED_MPS) & (prev.speed_mps[i] > FROZEN_MIN_SPEED_MPS)]
    if len(frozen) == 0:
        return frame, []
    removed = [frame.ids[k] for k in frozen]
    for vid in removed:
        libsumo().vehicle.remove(vid)
    keep = np.ones(len(frame.ids), dtype=bool)
    keep[frozen] = False
    return _subset(frame, keep, "", 0), removed


def _step_and_pull(session: SumoSession, puller: FramePuller,
                   prev: VehicleFrame | None) -> tuple[VehicleFrame, list[str]]:
    """One step; the new frame without the vehicles :func:`_drop_frozen` removes against ``prev`` (none on the
    first step), and their ids."""
    session.step()  # SUMO's refusals become a one-line UserError, as in the main run
    frame = puller()
    return (frame, []) if prev is None else _drop_frozen(prev, frame)


def _run_arm(session: SumoSession, puller: FramePuller, state: str, start: VehicleFrame,
             actions: list[tuple[str, float, float]]) -> tuple[list[VehicleFrame], set[str]]:
    """Reload ``state`` (whose last frame is ``start``), apply ``actions`` (id, target speed, duration) and
    return the next 50 frames and the ids of the frozen vehicles removed on the way."""
    ls = libsumo()
    ls.simulation.loadState(state)
    for vid, target, duration in actions:
        ls.vehicle.slowDown(vid, target, duration)
    frames, removed, prev = [], set(), start
    for _ in range(FUTURE_FRAMES):
        prev, gone = _step_and_pull(session, puller, prev)
        frames.append(prev)
        removed.update(gone)
    return frames, removed


def _write_branch(rec: TrajectoryRecorder, past: list[VehicleFrame], arms: dict, hosts: list[int], k: int,
                  cfg: BranchConfig) -> None:
    """Append both arms of branch ``k``: windows of the vehicles near a host, context frames of the others."""
    now = past[-1]
    hx, hy = now.xyz_m[hosts, 0], now.xyz_m[hosts, 1]
    dist = np.hypot(now.xyz_m[:, 0, None] - hx, now.xyz_m[:, 1, None] - hy).min(axis=1)
    window = {now.ids[i] for i in np.nonzero(dist <= cfg.window_radius_m)[0]}
    context = {now.ids[i] for i in np.nonzero(dist <= cfg.context_radius_m)[0]}
    brake_sfx, keep_sfx = arm_suffixes(k)
    for arm, (suffix, shift) in {"brake": (brake_sfx, 0), "keep": (keep_sfx, KEEP_FRAME_OFFSET)}.items():
        for lag, frame in enumerate(reversed(past)):
            wanted = context if lag in (0, LEAD_LAG_FRAMES) else window
            rec.append(_subset(frame, np.array([v in wanted for v in frame.ids]), suffix, shift))
        for frame in arms[arm]:
            rec.append(_subset(frame, np.array([v in window for v in frame.ids]), suffix, shift))


def _branch(session: SumoSession, rec: TrajectoryRecorder, past: list[VehicleFrame], puller: FramePuller,
            state: str, k: int, cfg: BranchConfig, rng: np.random.Generator) -> tuple[list[dict], int]:
    """Branch ``k`` at the last frame of ``past``: pick hosts, draw their braking, run and record both arms,
    reload the state. Returns the hosts' metadata (none when no vehicle qualifies) and the number of frozen
    vehicles removed in the arms."""
    now = past[-1]
    hosts = _pick_hosts(now, set(past[0].ids), cfg, rng)
    if not hosts:
        return [], 0
    actions = []
    for i in hosts:
        v, a, d = float(now.speed_mps[i]), float(rng.uniform(*cfg.decel_mps2)), float(rng.uniform(*cfg.duration_s))
        target = max(v - a * d, 0.0)
        actions.append((now.ids[i], target, (v - target) / a))  # a stop ends the manoeuvre early
    libsumo().simulation.saveState(state)
    _trim_lane_change_state(Path(state))
    (brake, gone_b), (keep, gone_k) = (_run_arm(session, puller, state, now, a) for a in (actions, []))
    libsumo().simulation.loadState(state)
    _write_branch(rec, past, {"brake": brake, "keep": keep}, hosts, k, cfg)
    t0 = int(round(now.time_s / DT_S))
    gone, (brake_sfx, keep_sfx) = gone_b | gone_k, arm_suffixes(k)
    meta = [{"branch": k, "t0_frame": t0, "brake_id": vid + brake_sfx, "keep_id": vid + keep_sfx,
             "speed_mps": float(now.speed_mps[i]), "target_mps": target, "duration_s": dur}
            for (vid, target, dur), i in zip(actions, hosts) if vid not in gone]  # a frozen host: no pair
    return meta, len(gone_b) + len(gone_k)


def record_branches(sumocfg: Path, duration_s: float, seed: int, out: Path, cfg: BranchConfig = BranchConfig(),
                    progress: bool = True) -> int:
    """Record the branches of ``duration_s`` seconds of ``sumocfg`` into ``out``; returns the number of hosts.

    Ctrl-C publishes the branches finished so far (see :class:`TrajectoryRecorder`). The recording is the same
    from process to process for a seed; a second one in the same process differs (libsumo keeps some state
    across ``loadState`` and ``close``), so record once per process for a reproducible file. Vehicles in a collision
    are removed (``--collision.action remove``): under ``warn`` a standing collision leaves cars that report a
    speed but do not move, which no predictor should learn.
    """
    rng = np.random.default_rng(seed)
    tmp = tempfile.TemporaryDirectory(prefix="sumo_ai2_branches_")
    net, routed, additional = expand_routes(Path(sumocfg), Path(tmp.name), seed)
    session = SumoSession(sumocfg=sumocfg, net=net, routes=[routed], additional=additional, seed=seed,
                          extra_args=["--save-state.rng", "true", "--collision.action", "remove"])
    state = str(Path(tmp.name) / "state.xml")
    steps = int(round(duration_s / DT_S))
    every = int(round(cfg.every_s / DT_S))
    first = int(round(cfg.first_s / DT_S))
    puller, past = FramePuller(), collections.deque(maxlen=HISTORY_FRAMES)
    hosts_meta: list[dict] = []
    k = frozen = 0
    try:
        with session, TrajectoryRecorder(out, f"sumo:{Path(sumocfg).resolve()} seed={seed} branches") as rec:
            for step in tqdm(range(1, steps + 1), unit="step", file=sys.stderr, desc="branches", disable=not progress):
                frame, gone = _step_and_pull(session, puller, past[-1] if past else None)
                past.append(frame)
                frozen += len(gone)
                if step < first or (step - first) % every or len(past) < HISTORY_FRAMES:
                    continue
                meta, gone_in_arms = _branch(session, rec, list(past), puller, state, k, cfg, rng)
                hosts_meta, frozen, k = hosts_meta + meta, frozen + gone_in_arms, k + 1  # k: a branch may lose all hosts
                # kept current after every branch, so a Ctrl-C'd recording still lists its hosts
                rec.metadata[BRANCHES_KEY] = json.dumps({"keep_frame_offset": KEEP_FRAME_OFFSET, "hosts": hosts_meta,
                                                         "frozen_removed": frozen})
            if not hosts_meta:  # raised inside: the recorder discards the file and an older one stays
                raise UserError(f"{sumocfg}: no branch host in {duration_s:g} s (branches start at {cfg.first_s:g} s, "
                                f"every {cfg.every_s:g} s, hosts faster than {cfg.min_speed_mps:g} m/s with x in "
                                f"{cfg.x_range_m})")
    finally:
        tmp.cleanup()
    return len(hosts_meta)
