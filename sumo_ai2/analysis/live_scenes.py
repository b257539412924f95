"""Scenes for the live analysis: each host with its nearest ambient vehicles, from the history buffers.

The scene frame is the one of :class:`sumo_ai2.data.scene_batch.SceneBatch` (host centre at t0 = origin,
host heading = +x), so the predictor sees simulated scenes exactly as it saw its training scenes.

Selection (documented choices): ambient vehicles are those within ``radius_m`` horizontally **and** on the
host's level (|dz| <= ``dz_max_m``: a vehicle on an overpass is not an ambient vehicle of one below it), the
``max_ambient`` nearest first.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from sumo_ai2.arrays import wrap_angle
from sumo_ai2.data.leaders import leader_features
from sumo_ai2.data.scene_batch import SceneBatch
from sumo_ai2.sim.history import HistoryField
from sumo_ai2.sim.neighbours import neighbours_within


@dataclass(frozen=True)
class LiveScenes:
    """Scenes of one analysis step.

    Attributes:
        batch: the scenes (S hosts, N = 1 + max_ambient slots).
        agents: (S, N) int64 index of each slot's vehicle in the step's frame (-1 = empty slot).
        history: (S, N, T_h, F) world-frame history states (``HistoryField`` order; NaN where invalid).
    """

    batch: SceneBatch
    agents: np.ndarray
    history: np.ndarray

    @property
    def host_slope_rad(self) -> np.ndarray:
        """(S, T_h) the hosts' road slope history [rad] (NaN where invalid)."""
        return self.history[:, 0, :, HistoryField.SLOPE_RAD]


def nearest_on_level(xyz_m: np.ndarray, hosts: np.ndarray, radius_m: float, dz_max_m: float,
                     max_ambient: int, can_meet=None) -> np.ndarray:
    """(S, 1 + max_ambient) vehicle indices: the host, then its nearest same-level neighbours (-1 padded).

    ``can_meet(host_rows (P,), other_rows (P,)) -> (P,) bool`` (frame rows), when given, drops the pairs that
    cannot meet (:class:`~sumo_ai2.sim.candidates.EdgeRelations`) before the nearest are chosen."""
    nb = neighbours_within(xyz_m, hosts, radius_m)
    query = np.repeat(np.arange(len(hosts)), np.diff(nb.indptr))
    keep = np.abs(nb.dz_m) <= dz_max_m
    if can_meet is not None and keep.any():
        keep[keep] = can_meet(np.asarray(hosts)[query[keep]], nb.indices[keep])
    query, other, dist = query[keep], nb.indices[keep], nb.distance_m[keep]
    order = np.lexsort((dist, query))
    query, other = query[order], other[order]
    start = np.searchsorted(query, np.arange(len(hosts)))
    rank = np.arange(len(query)) - start[query]
    sel = rank < max_ambient
    agents = np.full((len(hosts), 1 + max_ambient), -1, dtype=np.int64)
    agents[:, 0] = hosts
    agents[query[sel], 1 + rank[sel]] = other[sel]
    return agents


def frame_leaders(history: np.ndarray, valid: np.ndarray, length_m: np.ndarray, x_i: int, y_i: int, z_i: int,
                  heading_i: int, speed_i: int) -> np.ndarray:
    """Leader-chain features (V, LEAD_WIDTH) of every vehicle of the frame, from its history buffers (the same
    definition as for the training tables, :mod:`sumo_ai2.data.leaders`)."""
    now = history[:, -1]
    lag = min(10, history.shape[1] - 1)
    before = np.where(valid[:, -1 - lag], history[:, -1 - lag, speed_i], np.nan)
    return leader_features(np.zeros(len(now), np.int64), now[:, x_i], now[:, y_i], now[:, z_i], now[:, heading_i],
                           now[:, speed_i], before, np.asarray(length_m, float))


def build_live_scenes(history: np.ndarray, valid: np.ndarray, size_m: np.ndarray, ids: tuple[str, ...],
                      agents: np.ndarray, x_i: int, y_i: int, heading_i: int, speed_i: int,
                      frame_index: int, fut_steps: int = 50, lead_feat: np.ndarray | None = None) -> LiveScenes:
    """Gather and transform histories into scenes.

    Args:
        history: (V, T_h, F) world-frame histories of all V vehicles of the frame; valid: (V, T_h).
        size_m: (V, 2) [length, width]. ids: (V,) vehicle ids. agents: (S, N) from :func:`nearest_on_level`.
        x_i, y_i, heading_i, speed_i: indices of those fields along F.
        frame_index: 10 Hz frame number of t0 (for ``SceneBatch.t0_frame``).
        lead_feat: (V, LEAD_WIDTH) leader-chain features of every vehicle (:func:`frame_leaders`), or None.
    """
    s, n = agents.shape
    mask = agents >= 0
    safe = np.where(mask, agents, 0)
    hist = history[safe]  # (S, N, T_h, F)
    hv = valid[safe] & mask[..., None]
    origin = history[agents[:, 0], -1][:, [x_i, y_i]]  # (S, 2)
    h0 = history[agents[:, 0], -1, heading_i]  # (S,)
    c, sn = np.cos(h0)[:, None, None], np.sin(h0)[:, None, None]
    dx = hist[..., x_i] - origin[:, None, None, 0]
    dy = hist[..., y_i] - origin[:, None, None, 1]
    rel = np.stack([c * dx + sn * dy, c * dy - sn * dx], axis=-1)
    heading = wrap_angle(hist[..., heading_i] - h0[:, None, None])
    zero = ~hv
    rel[zero] = 0.0
    heading = np.where(zero, 0.0, heading)
    speed = np.where(zero, 0.0, hist[..., speed_i])
    id_arr = np.asarray(ids, dtype=object)
    batch = SceneBatch(
        hist_xy=rel.astype(np.float32), hist_valid=hv,
        fut_xy=np.zeros((s, n, fut_steps, 2), np.float32), fut_valid=np.zeros((s, n, fut_steps), bool),
        agent_mask=mask, agent_speed_mps=speed.astype(np.float32), agent_heading_rad=heading.astype(np.float32),
        size_m=np.where(mask[..., None], size_m[safe], 0.0).astype(np.float32),
        origin_xy=origin.astype(np.float64), origin_heading_rad=h0.astype(np.float64),
        track_ids=np.where(mask, id_arr[safe], ""), t0_frame=np.full(s, frame_index, np.int64),
        lead_feat=None if lead_feat is None else np.where(mask[..., None], lead_feat[safe], 0.0).astype(np.float32),
    )
    return LiveScenes(batch, agents, hist)


def scenes_from_history(states: np.ndarray, valid: np.ndarray, length_m: np.ndarray, width_m: np.ndarray,
                        ids: tuple[str, ...], agents: np.ndarray, frame_index: int) -> LiveScenes:
    """The scenes of one analysis step from the history buffers' window (``HistoryField`` order): every
    vehicle's leader-chain features (:func:`frame_leaders`), then the scenes (:func:`build_live_scenes`).

    Args:
        states: (V, T_h, F) world-frame histories; valid: (V, T_h). length_m, width_m: (V,) sizes [m].
        ids: (V,) vehicle ids. agents: (S, N) from :func:`nearest_on_level`. frame_index: 10 Hz frame of t0.
    """
    f = HistoryField
    lead = frame_leaders(states, valid, length_m, f.X_M, f.Y_M, f.Z_M, f.HEADING_RAD, f.SPEED_MPS)
    return build_live_scenes(states, valid, np.column_stack([length_m, width_m]), ids, agents, f.X_M, f.Y_M,
                             f.HEADING_RAD, f.SPEED_MPS, frame_index, lead_feat=lead)
