"""The hosts of a counterfactual-branch table (written by :mod:`sumo_ai2.sim.branches`).

A branch table holds, for each branch host, two arms of the same 8 s window: ``brake`` (the host brakes at
t0) and ``keep`` (it drives on), with track ids ``<id>#b<k>`` / ``<id>#k<k>`` and arm ``keep`` shifted by
``keep_frame_offset`` frames. Its Parquet metadata ``sumo_ai2_branches`` lists the hosts.
"""

from __future__ import annotations

import json
import os

import pandas as pd

from sumo_ai2.data.simulated import read_metadata
from sumo_ai2.errors import UserError

BRANCHES_KEY = "sumo_ai2_branches"
HOST_COLUMNS = ("branch", "t0_frame", "brake_id", "keep_id", "speed_mps", "target_mps", "duration_s")


def read_branch_hosts(path: str | os.PathLike) -> pd.DataFrame | None:
    """One row per branch host (columns :data:`HOST_COLUMNS`), or None when ``path`` is not a branch table."""
    text = read_metadata(path).get(BRANCHES_KEY)
    if text is None:
        return None
    try:
        hosts = pd.DataFrame(json.loads(text)["hosts"], columns=list(HOST_COLUMNS))
    except (ValueError, KeyError, TypeError) as exc:
        raise UserError(f"{path}: bad {BRANCHES_KEY} metadata ({exc})") from None
    return hosts


def arm_suffixes(branch: int) -> tuple[str, str]:
    """The track-id suffixes of the ``brake`` and ``keep`` arms of branch ``branch``: ``#b<k>``, ``#k<k>``."""
    return f"#b{branch}", f"#k{branch}"


def keep_twin(track_id: str) -> str | None:
    """The ``keep``-arm id of a ``brake``-arm track id (``<id>#b<k>`` -> ``<id>#k<k>``); None for other ids."""
    base, _, arm = str(track_id).rpartition("#")
    return f"{base}#k{arm[1:]}" if base and arm[:1] == "b" and arm[1:].isdigit() else None


def branch_host_ids(hosts: pd.DataFrame, frames: tuple[int, int] | None) -> list[str]:
    """Track ids of both arms of the hosts whose t0 frame lies in [first, end) (all hosts when None)."""
    if frames is not None:
        hosts = hosts[(hosts["t0_frame"] >= frames[0]) & (hosts["t0_frame"] < frames[1])]
    return list(hosts["brake_id"]) + list(hosts["keep_id"])
