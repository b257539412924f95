"""Scenes: a host vehicle plus its nearest neighbours, 30 history and 50 future frames at 10 Hz.

``build_scenes(table, config)`` turns a trajectory table (:mod:`sumo_ai2.data.schema`) into a
:class:`SceneBatch`. A scene is anchored at a frame t0 (the last history frame, ``t0 % stride_frames == 0``):

- host: a track present at t0 (and, with ``require_full_host``, at every frame t0-29 .. t0+50);
- neighbours: other tracks present at t0 whose centre lies within ``radius_m`` of the host's centre,
  nearest first, at most ``max_agents - 1`` of them;
- every array is in the host's scene frame (see :mod:`sumo_ai2.data.scene_batch`).

It is vectorised: neighbours come from one sorted search over (frame, x), windows from one sorted search
over (track, frame); no Python loop over scenes.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pandas as pd

from sumo_ai2.arrays import wrap_angle
from sumo_ai2.data.kinematics import segment_bounds
from sumo_ai2.data.leaders import LEAD_WIDTH, leader_features
from sumo_ai2.data.scene_batch import SceneBatch

__all__ = ["SceneBatch", "SceneConfig", "build_scenes", "scored_mask"]


@dataclasses.dataclass(frozen=True)
class SceneConfig:
    """How scenes are cut from a trajectory table.

    Attributes:
        history_frames: H, frames of history including t0 (30 = 3 s at 10 Hz).
        future_frames: F, frames after t0 (50 = 5 s).
        radius_m: neighbours are tracks within this distance of the host's centre at t0 [m]. 40 m covers
            the CS-LSTM NGSIM context (+/- 90 ft = 27.4 m along the road, 3 lanes) on a straight road.
        max_agents: N, slots per scene including the host at slot 0 (nearest neighbours first).
        stride_frames: t0 runs over frames divisible by this (5 for evaluation, 1 or 2 for training).
        require_full_host: hosts must be observed at all H + F frames of the window.
    """

    history_frames: int = 30
    future_frames: int = 50
    radius_m: float = 40.0
    max_agents: int = 9
    stride_frames: int = 5
    require_full_host: bool = True

    def __post_init__(self) -> None:
        for name in ("history_frames", "future_frames", "max_agents", "stride_frames"):
            if int(getattr(self, name)) < 1:
                raise ValueError(f"SceneConfig.{name} must be >= 1, got {getattr(self, name)}")
        if not self.radius_m >= 0:
            raise ValueError(f"SceneConfig.radius_m must be >= 0, got {self.radius_m}")

    @property
    def window_frames(self) -> int:
        """H + F, frames a scene spans."""
        return self.history_frames + self.future_frames


def _host_rows(code, frame, config: SceneConfig, host_ok: np.ndarray) -> np.ndarray:
    """Row indices of the scene anchors (hosts at t0)."""
    start, end = segment_bounds(code, frame)
    rows = np.arange(len(frame))
    ok = host_ok & (frame % config.stride_frames == 0)
    if config.require_full_host:
        ok &= (rows - start >= config.history_frames - 1) & (end - rows >= config.future_frames)
    return rows[ok]


def _neighbours(hosts, frame, x, y, config: SceneConfig) -> np.ndarray:
    """(S, N) row index at t0 of each slot's agent (host first, then nearest), -1 for empty slots."""
    s_count, n = len(hosts), config.max_agents
    slots = np.full((s_count, n), -1, np.int64)
    slots[:, 0] = hosts
    if n == 1 or s_count == 0:
        return slots
    r = float(config.radius_m)
    width = float(x.max() - x.min()) + 2.0 * r + 1.0
    key = frame.astype(np.float64) * width + (x - x.min())
    order = np.argsort(key, kind="stable")
    skey = key[order]
    lo = np.searchsorted(skey, key[hosts] - r, side="left")
    hi = np.searchsorted(skey, key[hosts] + r, side="right")
    counts = hi - lo
    pair_scene = np.repeat(np.arange(s_count), counts)
    offsets = np.arange(counts.sum()) - np.repeat(np.cumsum(counts) - counts, counts)
    cand = order[np.repeat(lo, counts) + offsets]
    host = hosts[pair_scene]
    dist = np.hypot(x[cand] - x[host], y[cand] - y[host])
    keep = (cand != host) & (frame[cand] == frame[host]) & (dist <= r)
    pair_scene, cand, dist = pair_scene[keep], cand[keep], dist[keep]
    rank_order = np.lexsort((cand, dist, pair_scene))
    pair_scene, cand = pair_scene[rank_order], cand[rank_order]
    first = np.searchsorted(pair_scene, pair_scene, side="left")
    rank = np.arange(len(pair_scene)) - first + 1
    use = rank < n
    slots[pair_scene[use], rank[use]] = cand[use]
    return slots


def _rotate(dx: np.ndarray, dy: np.ndarray, cos: np.ndarray, sin: np.ndarray) -> np.ndarray:
    """World offsets rotated by -heading: ``[cos dx + sin dy, -sin dx + cos dy]``, stacked on a last axis."""
    return np.stack([cos * dx + sin * dy, -sin * dx + cos * dy], axis=-1)


def build_scenes(
    table: pd.DataFrame,
    config: SceneConfig = SceneConfig(),
    host_ids=None,
    target_ids=None,
) -> SceneBatch:
    """Cut scenes from a trajectory table.

    Args:
        table: trajectory table (10 Hz frames; rows are sorted by (track_id, frame) here if they are not).
        config: scene settings.
        host_ids: only these track ids are hosts (e.g. one part of :func:`~sumo_ai2.data.splits.split_by_vehicle`);
            neighbours may be any track. Default: every track.
        target_ids: only these tracks keep their future (``fut_valid``); the others' futures are withheld,
            so they are context and never scored. Default: every track.

    Returns:
        A :class:`SceneBatch` ordered by (t0_frame, host track id).
    """
    h, f = config.history_frames, config.future_frames
    if len(table) == 0:
        return _empty(config)
    tracks, code = np.unique(table["track_id"].to_numpy().astype(str), return_inverse=True)
    frame = table["frame"].to_numpy(np.int64)
    order = np.lexsort((frame, code))
    if np.any(order != np.arange(len(order))):  # the window lookup needs rows sorted by (track, frame)
        table, code, frame = table.iloc[order], code[order], frame[order]
    x = table["x_m"].to_numpy(np.float64)
    y = table["y_m"].to_numpy(np.float64)
    host_ok = np.ones(len(frame), bool) if host_ids is None else np.isin(tracks, np.asarray(host_ids, str))[code]
    hosts = _host_rows(code, frame, config, host_ok)
    hosts = hosts[np.lexsort((code[hosts], frame[hosts]))]
    slots = _neighbours(hosts, frame, x, y, config)  # (S, N)
    pair_s, pair_n = np.nonzero(slots >= 0)  # (P,) scene and slot of each agent
    t0_rows = slots[pair_s, pair_n]
    rows, found = _window_rows(code, frame, t0_rows, np.arange(-(h - 1), f + 1))  # (P, H+F)
    if target_ids is not None:
        keep = np.isin(tracks, np.asarray(target_ids, str))[code[t0_rows]]
        found[:, h:] &= keep[:, None]
    lead = _table_leaders(table, code, frame, x, y, np.unique(frame[hosts]), t0_rows)
    return _batch(table, hosts, slots >= 0, rows, found, tracks[code[t0_rows]], frame[hosts], lead, h)


def _batch(table: pd.DataFrame, hosts: np.ndarray, filled: np.ndarray, rows: np.ndarray, found: np.ndarray,
           ids: np.ndarray, t0_frame: np.ndarray, lead: np.ndarray, h: int) -> SceneBatch:
    """The :class:`SceneBatch` of the scenes of ``hosts`` (S,) (table rows at t0) whose slots ``filled`` (S, N)
    hold P agents: their table ``rows`` (P, H+F) over the window and which were ``found``, their track ``ids``
    (P,) and leader features ``lead`` (P, LEAD_WIDTH); ``h`` history frames. Positions and headings turn into
    each host's frame (host at the origin heading +x)."""
    pair_s, pair_n = np.nonzero(filled)
    s_count, n = filled.shape
    t0_rows = rows[:, h - 1]
    x = table["x_m"].to_numpy(np.float64)
    y = table["y_m"].to_numpy(np.float64)
    ox, oy = x[hosts], y[hosts]
    oh = table["heading_rad"].to_numpy(np.float64)[hosts]
    cos, sin = np.cos(oh)[pair_s, None], np.sin(oh)[pair_s, None]
    xy = _rotate(x[rows] - ox[pair_s, None], y[rows] - oy[pair_s, None], cos, sin)
    xy[~found] = 0.0
    hist_rows, hist_found = rows[:, :h], found[:, :h]
    heading = np.where(hist_found, wrap_angle(table["heading_rad"].to_numpy(np.float64)[hist_rows] - oh[pair_s, None]), 0.0)
    speed = np.where(hist_found, table["speed_mps"].to_numpy(np.float64)[hist_rows], 0.0)
    size = np.stack([table["length_m"].to_numpy(np.float64), table["width_m"].to_numpy(np.float64)], -1)[t0_rows]

    def scatter(values: np.ndarray, dtype, empty=0) -> np.ndarray:
        out = np.full((s_count, n) + values.shape[1:], empty, dtype)
        out[pair_s, pair_n] = values
        return out

    return SceneBatch(
        hist_xy=scatter(xy[:, :h], np.float32),
        hist_valid=scatter(hist_found, bool),
        fut_xy=scatter(xy[:, h:], np.float32),
        fut_valid=scatter(found[:, h:], bool),
        agent_mask=filled,
        agent_speed_mps=scatter(speed, np.float32),
        agent_heading_rad=scatter(heading, np.float32),
        size_m=scatter(size, np.float32),
        origin_xy=np.stack([ox, oy], -1),
        origin_heading_rad=oh,
        track_ids=scatter(ids, object, ""),
        t0_frame=t0_frame.astype(np.int64),
        lead_feat=scatter(lead, np.float32),
    )


def _table_leaders(table: pd.DataFrame, code, frame, x, y, t0_frames, t0_rows) -> np.ndarray:
    """Leader-chain features (P, LEAD_WIDTH) of rows ``t0_rows``, computed over every row of their frames."""
    rows = np.nonzero(np.isin(frame, t0_frames))[0]
    prev, had = _window_rows(code, frame, rows, np.array([-10]))
    col = {c: table[c].to_numpy(np.float64) for c in ("z_m", "heading_rad", "speed_mps", "length_m")}
    feats = leader_features(frame[rows], x[rows], y[rows], col["z_m"][rows],
                            col["heading_rad"][rows], col["speed_mps"][rows],
                            np.where(had[:, 0], col["speed_mps"][prev[:, 0]], np.nan), col["length_m"][rows])
    where = np.full(len(frame), -1, np.int64)
    where[rows] = np.arange(len(rows))
    return feats[where[t0_rows]]


def _window_rows(code, frame, t0_rows, offsets) -> tuple[np.ndarray, np.ndarray]:
    """Rows of (track of row t0, frame of t0 + offset) and whether each exists; (P, W) each.

    Rows are sorted by (track, frame), so without gaps the row is ``t0_row + offset``; entries that miss
    (a gap in the track) are found by a sorted search over (track, frame) keys.
    """
    n_rows = len(frame)
    want_code = code[t0_rows][:, None]
    want_frame = frame[t0_rows][:, None] + offsets[None, :]
    rows = np.clip(t0_rows[:, None] + offsets[None, :], 0, n_rows - 1)
    found = (code[rows] == want_code) & (frame[rows] == want_frame)
    miss = ~found
    if miss.any():
        span = np.int64(frame.max() - frame.min() + 2 * len(offsets) + 2)
        base = frame.min() - len(offsets)
        row_key = code.astype(np.int64) * span + (frame - base)
        query = np.broadcast_to(want_code, rows.shape)[miss] * span + (want_frame[miss] - base)
        pos = np.minimum(np.searchsorted(row_key, query), n_rows - 1)
        hit = row_key[pos] == query
        rows[miss] = np.where(hit, pos, rows[miss])
        found[miss] = hit
    return rows, found


def _empty(config: SceneConfig) -> SceneBatch:
    """A batch of zero scenes with the configured N, H, F."""
    n, h, f = config.max_agents, config.history_frames, config.future_frames
    z = np.zeros
    return SceneBatch(
        hist_xy=z((0, n, h, 2), np.float32), hist_valid=z((0, n, h), bool), fut_xy=z((0, n, f, 2), np.float32),
        fut_valid=z((0, n, f), bool), agent_mask=z((0, n), bool), agent_speed_mps=z((0, n, h), np.float32),
        agent_heading_rad=z((0, n, h), np.float32), size_m=z((0, n, 2), np.float32),
        origin_xy=z((0, 2)), origin_heading_rad=z(0), track_ids=z((0, n), object), t0_frame=z(0, np.int64),
        lead_feat=z((0, n, LEAD_WIDTH), np.float32),
    )


def scored_mask(batch: SceneBatch) -> np.ndarray:
    """(S, N) bool: ambient agents (slot >= 1) with a complete future and a valid last history frame."""
    return batch.ambient_mask & batch.fut_valid.all(-1) & batch.hist_valid[:, :, -1]
