"""Calibrate SUMO's car-following model (KraussPS) against recorded NGSIM car-following pairs.

A *pair* is a follower that keeps the same leader (``Preceding``) for a continuous stretch of at least 30 s
with both vehicles recorded in every frame. One pair is replayed on a straight, flat, single-lane test track
(``networks/calibration``, several identical unconnected tracks so that many pairs run in one libsumo
simulation): the leader is driven by its record (speed mode 0, ``setSpeed((x[k] - x[k-1]) / dt)``, which SUMO's
Euler update turns back into exactly the recorded position), the follower is inserted at its recorded position
and speed in the first frame and then driven by SUMO's model with the candidate parameters.

Goodness of fit over the pooled frames k of all pairs, with spacing ``s = x_leader_front - x_follower_front``
(NGSIM's ``Space_Headway``) and ``N`` samples (RMSPE as in Punzo, Ciuffo & Montanino 2012)::

    RMSPE_s = sqrt( 1/N * sum_k ((s_sim[k] - s_obs[k]) / s_obs[k])^2 )
    RMSE_s  = sqrt( 1/N * sum_k (s_sim[k] - s_obs[k])^2 )          [m]
    RMSE_v  = sqrt( 1/N * sum_k (v_sim[k] - v_obs[k])^2 )          [m/s]

The objective is ``RMSPE_s``; it is minimised with :func:`scipy.optimize.differential_evolution` over accel,
decel, tau and minGap (bounded). ``sigma`` is fixed to 0 so every evaluation is deterministic; the model is
``KraussPS`` (gradient-aware; on the flat track it equals Krauss). The leader uses the same vType as the
follower (homogeneous traffic: a calibrated type drives with others of its type, so the follower's assumed
leader deceleration equals its own).
"""

from __future__ import annotations

import os
import tempfile
from collections.abc import Callable, Sequence
from dataclasses import dataclass, fields
from pathlib import Path

import numpy as np
import pandas as pd
from lxml import etree

from sumo_ai2.clock import DT_S
from sumo_ai2.data.ngsim import FT_TO_M, load_ngsim_raw
from sumo_ai2.errors import UserError
from sumo_ai2.sim._libsumo import libsumo, sumo_binary

START_MARGIN_M = 1.0
"""Gap between the track start and the follower's rear at insertion [m]."""
NGSIM_CAR_CLASS = 2
"""NGSIM ``v_Class`` of passenger cars: only cars are calibrated as followers."""


@dataclass(frozen=True)
class CarFollowingParams:
    """Parameters of SUMO's Krauss/KraussPS model that the calibration fits (sigma is always 0).

    Attributes:
        accel_mps2: maximum acceleration ``accel`` [m/s^2].
        decel_mps2: comfortable deceleration ``decel`` (also ``apparentDecel``) [m/s^2].
        tau_s: desired time headway ``tau`` [s].
        min_gap_m: standstill gap ``minGap`` [m].
    """

    accel_mps2: float = 2.6
    decel_mps2: float = 4.5
    tau_s: float = 1.0
    min_gap_m: float = 2.5

    def as_array(self) -> np.ndarray:
        """The parameters in field order, shape ``(4,)``."""
        return np.array([getattr(self, f.name) for f in fields(self)], dtype=np.float64)

    @classmethod
    def from_array(cls, values: Sequence[float]) -> CarFollowingParams:
        """Inverse of :meth:`as_array`."""
        return cls(*(float(v) for v in values))


SUMO_DEFAULTS = CarFollowingParams()
"""SUMO's passenger-car Krauss defaults (accel 2.6, decel 4.5, tau 1.0, minGap 2.5), compared with sigma 0."""

DEFAULT_BOUNDS: dict[str, tuple[float, float]] = {
    "accel_mps2": (0.5, 4.0), "decel_mps2": (1.0, 6.0), "tau_s": (0.3, 3.0), "min_gap_m": (0.5, 5.0),
}
"""Search box of the calibration: field of :class:`CarFollowingParams` -> ``(low, high)``; emergencyDecel stays 9."""


@dataclass(frozen=True)
class Pair:
    """One recorded car-following stretch, SI units, positions of the FRONT bumpers along the road.

    Attributes:
        follower_id: NGSIM ``Vehicle_ID`` of the follower.
        leader_id: NGSIM ``Vehicle_ID`` of the leader.
        first_frame: NGSIM ``Frame_ID`` of the first sample.
        leader_front_m: leader front position, shape ``(T,)`` [m].
        leader_speed_mps: leader speed, shape ``(T,)`` [m/s].
        follower_front_m: follower front position, shape ``(T,)`` [m].
        follower_speed_mps: follower speed, shape ``(T,)`` [m/s].
        leader_length_m: leader length [m].
        follower_length_m: follower length [m].
    """

    follower_id: int
    leader_id: int
    first_frame: int
    leader_front_m: np.ndarray
    leader_speed_mps: np.ndarray
    follower_front_m: np.ndarray
    follower_speed_mps: np.ndarray
    leader_length_m: float
    follower_length_m: float

    @property
    def n_frames(self) -> int:
        return int(self.leader_front_m.shape[0])

    @property
    def spacing_m(self) -> np.ndarray:
        """Recorded front-to-front spacing, shape ``(T,)`` [m]."""
        return self.leader_front_m - self.follower_front_m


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


# ----------------------------------------------------------------------------------------------- pairs


def read_pairs(path: str | os.PathLike, min_duration_s: float = 30.0) -> list[Pair]:
    """Read an NGSIM raw-export CSV and extract its car-following pairs (see :func:`extract_pairs`).

    Raises:
        UserError: unreadable file, missing/bad column (the ``Preceding`` column is required here).
    """
    raw = load_ngsim_raw(path)
    if "Preceding" not in raw.columns:
        raise UserError(f"{path}: missing NGSIM column 'Preceding' (needed for car-following pairs)")
    if raw["Preceding"].isna().any():
        raise UserError(f"{path}: column 'Preceding' has a blank value")
    return extract_pairs(raw, min_duration_s)


def extract_pairs(raw: pd.DataFrame, min_duration_s: float = 30.0) -> list[Pair]:
    """Car-following pairs of a raw NGSIM frame (:func:`~sumo_ai2.data.ngsim.load_ngsim_raw` output).

    A pair is a maximal run of consecutive frames in which a car (``v_Class`` 2) has the same ``Preceding``
    vehicle and that leader is recorded too; runs shorter than ``min_duration_s`` (``n_frames * 0.1 s``) are
    dropped. Sorted by (first frame, follower id).
    """
    site = ["Location"] if "Location" in raw.columns else []  # ids repeat across NGSIM sites
    cols = site + ["Vehicle_ID", "Frame_ID", "Local_Y", "v_Vel", "v_length"]
    follow = raw.loc[(raw["Preceding"] > 0) & (raw["v_Class"] == NGSIM_CAR_CLASS), cols + ["Preceding"]]
    lead = raw[cols].rename(columns={c: f"lead_{c}" for c in cols})
    both = follow.astype({"Preceding": np.int64}).merge(
        lead, left_on=site + ["Preceding", "Frame_ID"],
        right_on=[f"lead_{c}" for c in site] + ["lead_Vehicle_ID", "lead_Frame_ID"],
    ).sort_values(site + ["Vehicle_ID", "Frame_ID"], kind="stable")
    new_run = (
        (both["Vehicle_ID"].diff() != 0) | (both["Preceding"].diff() != 0) | (both["Frame_ID"].diff() != 1)
    ).to_numpy(copy=True)
    if site:
        loc = both["Location"].to_numpy()
        new_run[1:] |= loc[1:] != loc[:-1]
    pairs = []
    for _, run in both.groupby(np.cumsum(new_run), sort=False):
        if len(run) * DT_S < min_duration_s - 1e-9:
            continue
        pairs.append(Pair(
            follower_id=int(run["Vehicle_ID"].iloc[0]),
            leader_id=int(run["Preceding"].iloc[0]),
            first_frame=int(run["Frame_ID"].iloc[0]),
            leader_front_m=run["lead_Local_Y"].to_numpy(np.float64) * FT_TO_M,
            leader_speed_mps=run["lead_v_Vel"].to_numpy(np.float64) * FT_TO_M,
            follower_front_m=run["Local_Y"].to_numpy(np.float64) * FT_TO_M,
            follower_speed_mps=run["v_Vel"].to_numpy(np.float64) * FT_TO_M,
            leader_length_m=float(run["lead_v_length"].iloc[0]) * FT_TO_M,
            follower_length_m=float(run["v_length"].iloc[0]) * FT_TO_M,
        ))
    return sorted(pairs, key=lambda p: (p.first_frame, p.follower_id))


def split_pairs(pairs: Sequence[Pair], split_frame: int) -> tuple[list[Pair], list[Pair]]:
    """Split by time: ``(pairs starting before split_frame, the others)`` = (calibration, validation)."""
    return [p for p in pairs if p.first_frame < split_frame], [p for p in pairs if p.first_frame >= split_frame]


def subsample(pairs: Sequence[Pair], max_pairs: int | None, seed: int) -> list[Pair]:
    """At most ``max_pairs`` pairs drawn without replacement (seeded), in their original order."""
    if max_pairs is None or len(pairs) <= max_pairs:
        return list(pairs)
    keep = np.sort(np.random.default_rng(seed).choice(len(pairs), size=max_pairs, replace=False))
    return [pairs[i] for i in keep]


# ----------------------------------------------------------------------------------------------- network


def n_tracks_of(net: str | os.PathLike) -> int:
    """Number of ``track<i>`` edges in a calibration net file."""
    return len(_track_speeds_mps(net))


def _track_speeds_mps(net: str | os.PathLike) -> list[float]:
    root = etree.parse(str(net)).getroot()
    return [float(e.find("lane").get("speed")) for e in root.iter("edge") if e.get("id", "").startswith("track")]


# ----------------------------------------------------------------------------------------------- simulation


def vtype_element(params: CarFollowingParams, vtype_id: str, length_m: float | None = None) -> etree._Element:
    """A SUMO ``<vType>`` for KraussPS with ``params``, sigma 0, speedFactor 1 (no deviation)."""
    attrib = {
        "id": vtype_id, "vClass": "passenger", "carFollowModel": "KraussPS",
        "accel": f"{params.accel_mps2:.4f}", "decel": f"{params.decel_mps2:.4f}",
        "apparentDecel": f"{params.decel_mps2:.4f}", "emergencyDecel": "9.0",
        "tau": f"{params.tau_s:.4f}", "minGap": f"{params.min_gap_m:.4f}", "sigma": "0",
        "speedFactor": "1", "speedDev": "0", "maxSpeed": "50",
    }
    if length_m is not None:
        attrib["length"] = f"{length_m:.4f}"
    return etree.Element("vType", attrib)


def _batch_routes(jobs: Sequence[tuple[Pair, CarFollowingParams]]) -> etree._Element:
    root = etree.Element("routes")
    for j, (pair, params) in enumerate(jobs):
        root.append(vtype_element(params, f"L{j}", pair.leader_length_m))
        root.append(vtype_element(params, f"F{j}", pair.follower_length_m))
        etree.SubElement(root, "route", id=f"r{j}", edges=f"track{j}")
    for j, (pair, _) in enumerate(jobs):
        offset = pair.follower_length_m + START_MARGIN_M - pair.follower_front_m[0]
        for who, front, speed in (("L", pair.leader_front_m, pair.leader_speed_mps),
                                  ("F", pair.follower_front_m, pair.follower_speed_mps)):
            etree.SubElement(root, "vehicle", id=f"{who}{j}", type=f"{who}{j}", route=f"r{j}", depart="0",
                             departPos=f"{front[0] + offset:.4f}", departSpeed=f"{speed[0]:.4f}",
                             departLane="0", insertionChecks="none")
    return root


def _run_batch(jobs: Sequence[tuple[Pair, CarFollowingParams]], net: Path) -> list[Replay]:
    """All ``jobs`` at once, job j on ``track<j>``; one libsumo start/close."""
    ls = libsumo()
    n_steps = max(p.n_frames for p, _ in jobs)
    leader_x = np.full((len(jobs), n_steps), np.nan)
    follower_x, follower_v = leader_x.copy(), leader_x.copy()
    collided = np.zeros(len(jobs), dtype=bool)
    with tempfile.TemporaryDirectory(prefix="sumo_ai2_calib_") as tmp:
        routes = Path(tmp) / "pairs.rou.xml"
        etree.ElementTree(_batch_routes(jobs)).write(str(routes), encoding="UTF-8")
        ls.start([str(sumo_binary("sumo")), "-n", str(net), "-r", str(routes), "--step-length", f"{DT_S}",
                  "--begin", "0", "--no-step-log", "--no-warnings", "--collision.action", "warn",
                  "--time-to-teleport", "-1", "--seed", "0"])
        try:
            ls.simulationStep()  # inserts every vehicle at its departPos / departSpeed (frame 0)
            for j, (pair, _) in enumerate(jobs):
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
        offset = pair.follower_length_m + START_MARGIN_M - pair.follower_front_m[0]
        t = pair.n_frames
        out.append(Replay(leader_x[j, :t] - offset, follower_x[j, :t] - offset, follower_v[j, :t].copy(),
                          bool(collided[j])))
    return out


def simulate(jobs: Sequence[tuple[Pair, CarFollowingParams]], net: str | os.PathLike,
             progress: Callable[[int], None] | None = None) -> list[Replay]:
    """Replay every (pair, parameters) job; as many jobs per libsumo run as the net has tracks.

    libsumo holds one simulation per process: this starts and closes its own, so never call it while another
    libsumo simulation of the same process is running.

    Jobs are packed longest first so each run's length matches its jobs. ``progress(n)`` is called after each
    run with the number of jobs it finished.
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
    for start in range(0, len(order), per_run):
        chunk = order[start:start + per_run]
        for i, replay in zip(chunk, _run_batch([jobs[i] for i in chunk], net)):
            out[i] = replay
        if progress is not None:
            progress(len(chunk))
    return out  # type: ignore[return-value]


# ----------------------------------------------------------------------------------------------- fit


@dataclass(frozen=True)
class GoodnessOfFit:
    """Pooled errors of simulated followers against the record (see the module docstring).

    Attributes:
        rmspe_spacing: RMSPE of spacing [-] (0.1 = 10 %).
        rmse_spacing_m: RMSE of spacing [m].
        rmse_speed_mps: RMSE of follower speed [m/s].
        n_pairs: pairs pooled.
        n_samples: frames pooled.
        n_collisions: pairs whose simulated follower collided with its leader.
    """

    rmspe_spacing: float
    rmse_spacing_m: float
    rmse_speed_mps: float
    n_pairs: int
    n_samples: int
    n_collisions: int


def rmspe(simulated: np.ndarray, observed: np.ndarray) -> float:
    """Root mean square percentage error ``sqrt(mean(((sim - obs) / obs)^2))`` over all elements (any shape)."""
    return float(np.sqrt(np.mean(((simulated - observed) / observed) ** 2)))


def goodness_of_fit(pairs: Sequence[Pair], replays: Sequence[Replay]) -> GoodnessOfFit:
    """Pool the frames of all pairs and compute :class:`GoodnessOfFit`."""
    s_obs = np.concatenate([p.spacing_m for p in pairs])
    s_sim = np.concatenate([r.spacing_m for r in replays])
    v_obs = np.concatenate([p.follower_speed_mps for p in pairs])
    v_sim = np.concatenate([r.follower_speed_mps for r in replays])
    return GoodnessOfFit(
        rmspe_spacing=rmspe(s_sim, s_obs),
        rmse_spacing_m=float(np.sqrt(np.mean((s_sim - s_obs) ** 2))),
        rmse_speed_mps=float(np.sqrt(np.mean((v_sim - v_obs) ** 2))),
        n_pairs=len(pairs), n_samples=int(s_obs.size), n_collisions=sum(r.collided for r in replays),
    )


def evaluate(pairs: Sequence[Pair], params: CarFollowingParams, net: str | os.PathLike) -> GoodnessOfFit:
    """Simulate every pair with ``params`` and return the pooled goodness of fit."""
    return goodness_of_fit(pairs, simulate([(p, params) for p in pairs], net))
