"""Car-following pairs of a trajectory recording: the stimulus of a car-following calibration.

A *pair* is a follower that keeps the same leader (NGSIM ``Preceding``) for a continuous stretch of at least
30 s with both vehicles recorded in every frame. Pairs are what :mod:`sumo_ai2.sim.replay` replays (the
leader by its record, the follower by SUMO's model) and what :mod:`sumo_ai2.calibration` scores.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import pandas as pd

from sumo_ai2.clock import DT_S
from sumo_ai2.data.ngsim import FT_TO_M, load_ngsim_raw
from sumo_ai2.errors import UserError

NGSIM_CAR_CLASS = 2
"""NGSIM ``v_Class`` of passenger cars: only cars are calibrated as followers."""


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


def drop_overlapping(pairs: Sequence[Pair]) -> tuple[list[Pair], list[Pair]]:
    """``(kept, dropped)``: pairs whose recorded bumper gap (spacing - leader length) ever reaches 0 are
    dropped: overlapping boxes are a recording artefact (NGSIM records no collision), and a follower inserted
    inside its leader would collide at once in SUMO."""
    kept, dropped = [], []
    for p in pairs:
        (dropped if (p.spacing_m - p.leader_length_m <= 0).any() else kept).append(p)
    return kept, dropped
