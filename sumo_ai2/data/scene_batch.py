"""``SceneBatch``: S scenes of N agent slots (host at slot 0), as plain numpy arrays.

Scene frame: every coordinate is relative to the host's centre at t0 (the last history frame) and rotated so
that the host's heading at t0 is +x; headings are relative to that heading, wrapped to [-pi, pi). To go back
to the world frame: ``p_world = origin_xy + R(origin_heading_rad) @ p_scene`` and
``heading_world = heading_scene + origin_heading_rad``. Invalid steps and empty slots hold zeros.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from sumo_ai2.data.leaders import LEAD_WIDTH


@dataclasses.dataclass(frozen=True)
class SceneBatch:
    """A batch of scenes (S scenes, N = max_agents slots, H = 30 history, F = 50 future frames).

    Attributes:
        hist_xy: (S, N, H, 2) float32 centre positions [m], scene frame; step H-1 is t0.
        hist_valid: (S, N, H) bool, the agent was observed at that step.
        fut_xy: (S, N, F, 2) float32 centre positions [m] at t0 + 1 .. t0 + F.
        fut_valid: (S, N, F) bool (False for agents whose future is withheld, see ``build_scenes``).
        agent_mask: (S, N) bool, the slot holds an agent (slot 0 always).
        agent_speed_mps: (S, N, H) float32 speed [m/s].
        agent_heading_rad: (S, N, H) float32 heading [rad] relative to the host's heading at t0.
        size_m: (S, N, 2) float32 [length, width] [m].
        origin_xy: (S, 2) float64 world position of the host at t0 [m].
        origin_heading_rad: (S,) float64 world heading of the host at t0 [rad].
        track_ids: (S, N) object (str) track ids, ``""`` for empty slots.
        t0_frame: (S,) int64 frame index of t0.
        lead_feat: (S, N, LEAD_WIDTH) float32 leader-chain features of each agent at t0
            (:mod:`sumo_ai2.data.leaders`), or None (then the predictor sees "no leader").
    """

    hist_xy: np.ndarray
    hist_valid: np.ndarray
    fut_xy: np.ndarray
    fut_valid: np.ndarray
    agent_mask: np.ndarray
    agent_speed_mps: np.ndarray
    agent_heading_rad: np.ndarray
    size_m: np.ndarray
    origin_xy: np.ndarray
    origin_heading_rad: np.ndarray
    track_ids: np.ndarray
    t0_frame: np.ndarray
    lead_feat: np.ndarray | None = None

    @property
    def ambient_mask(self) -> np.ndarray:
        """(S, N) bool, the slot holds an ambient agent: ``agent_mask`` without the host's slot 0 (a new array)."""
        mask = np.array(self.agent_mask, dtype=bool)
        mask[:, 0] = False
        return mask

    def __post_init__(self) -> None:
        s, n, h, _ = self.hist_xy.shape
        f = self.fut_xy.shape[2]
        expected = {
            "hist_valid": (s, n, h), "fut_xy": (s, n, f, 2), "fut_valid": (s, n, f), "agent_mask": (s, n),
            "agent_speed_mps": (s, n, h), "agent_heading_rad": (s, n, h), "size_m": (s, n, 2),
            "origin_xy": (s, 2), "origin_heading_rad": (s,), "track_ids": (s, n), "t0_frame": (s,),
        }
        if self.lead_feat is not None:
            expected["lead_feat"] = (s, n, LEAD_WIDTH)
        for name, shape in expected.items():
            if getattr(self, name).shape != shape:
                raise ValueError(f"SceneBatch.{name} has shape {getattr(self, name).shape}, expected {shape}")

    @property
    def host_fut_xy(self) -> np.ndarray:
        """(S, F, 2) the host's future positions (= ``fut_xy[:, 0]``) [m]."""
        return self.fut_xy[:, 0]

    @property
    def host_lead_feat(self) -> np.ndarray | None:
        """(S, LEAD_WIDTH) the hosts' leader-chain features (= ``lead_feat[:, 0]``), or None."""
        return None if self.lead_feat is None else self.lead_feat[:, 0]

    @property
    def host_hist_state(self) -> np.ndarray:
        """(S, H, 4) the host's history ``[x_m, y_m, heading_rad, speed_mps]`` in the scene frame."""
        return np.concatenate(
            [self.hist_xy[:, 0], self.agent_heading_rad[:, 0, :, None], self.agent_speed_mps[:, 0, :, None]],
            axis=-1,
        )

    def __len__(self) -> int:
        return int(self.hist_xy.shape[0])

    def take(self, idx) -> SceneBatch:
        """Scenes ``idx`` (integer indices, slice or boolean mask over S) as a new batch."""
        if isinstance(idx, slice):
            idx = np.arange(len(self))[idx]
        idx = np.asarray(idx)
        return SceneBatch(**{f.name: None if getattr(self, f.name) is None else getattr(self, f.name)[idx]
                             for f in dataclasses.fields(self)})

    @staticmethod
    def concat(batches: list[SceneBatch]) -> SceneBatch:
        """One batch holding the scenes of ``batches`` in order (same N, H, F)."""
        if not batches:
            raise ValueError("SceneBatch.concat needs at least one batch")
        parts = {f.name: [getattr(b, f.name) for b in batches] for f in dataclasses.fields(SceneBatch)}
        return SceneBatch(**{name: None if any(v is None for v in values) else np.concatenate(values, axis=0)
                             for name, values in parts.items()})
