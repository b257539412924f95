"""Platoons of a trajectory recording: one recorded leader and the chain of cars that follow it.

A *platoon* of ``k`` followers is a recorded leader ``L`` and cars ``F1 .. Fk`` such that ``(L, F1)``,
``(F1, F2)``, ..., ``(F(k-1), Fk)`` are car-following pairs (:mod:`sumo_ai2.data.pairs`) recorded at the same
time, for the frames all ``k`` pairs share (at least ``min_duration_s``). Replayed with the leader by its record
and all ``k`` followers simulated (:func:`sumo_ai2.sim.replay.simulate_platoons`), a platoon shows what a pair
cannot: how a disturbance grows or fades down a string of simulated drivers, each reacting to a simulated car
ahead.

A pair is a platoon of one follower (:meth:`Platoon.of_pair`). Chains overlap: a platoon ``L, F1, F2`` and one
``F1, F2, F3`` share ``F2``; both are kept, as a pair of the recording is kept by every chain it is part of.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from sumo_ai2.clock import DT_S
from sumo_ai2.data.pairs import Pair


@dataclass(frozen=True)
class Platoon:
    """One recorded platoon, SI units, positions of the FRONT bumpers along the road.

    Attributes:
        vehicle_ids: NGSIM ``Vehicle_ID`` of the leader, then of each follower, length ``k + 1``.
        first_frame: NGSIM ``Frame_ID`` of the first sample.
        front_m: front positions, shape ``(k + 1, T)`` [m]; row 0 the leader, row i follower i.
        speed_mps: speeds, shape ``(k + 1, T)`` [m/s].
        length_m: vehicle lengths, shape ``(k + 1,)`` [m].
    """

    vehicle_ids: tuple[int, ...]
    first_frame: int
    front_m: np.ndarray
    speed_mps: np.ndarray
    length_m: np.ndarray

    @property
    def n_followers(self) -> int:
        return int(self.front_m.shape[0]) - 1

    @property
    def n_frames(self) -> int:
        return int(self.front_m.shape[1])

    @classmethod
    def of_pair(cls, pair: Pair) -> Platoon:
        """The platoon of one follower that ``pair`` is."""
        return _platoon((pair,), pair.first_frame, pair.first_frame + pair.n_frames)

    def link(self, i: int) -> Pair:
        """Follower ``i`` (1-based) behind the vehicle ahead of it, as a recorded pair over the platoon's frames."""
        return Pair(follower_id=self.vehicle_ids[i], leader_id=self.vehicle_ids[i - 1],
                    first_frame=self.first_frame, leader_front_m=self.front_m[i - 1],
                    leader_speed_mps=self.speed_mps[i - 1], follower_front_m=self.front_m[i],
                    follower_speed_mps=self.speed_mps[i], leader_length_m=float(self.length_m[i - 1]),
                    follower_length_m=float(self.length_m[i]))


def _window(pair: Pair, first: int, last: int) -> slice:
    """Slice of ``pair``'s frames ``first .. last - 1`` (NGSIM frame numbers)."""
    return slice(first - pair.first_frame, last - pair.first_frame)


def _platoon(chain: Sequence[Pair], first: int, last: int) -> Platoon:
    """The platoon of a chain of pairs (leader's pair first) over frames ``first .. last - 1``."""
    head = chain[0]
    w0 = _window(head, first, last)
    front = [head.leader_front_m[w0]] + [p.follower_front_m[_window(p, first, last)] for p in chain]
    speed = [head.leader_speed_mps[w0]] + [p.follower_speed_mps[_window(p, first, last)] for p in chain]
    return Platoon((head.leader_id,) + tuple(p.follower_id for p in chain), first, np.stack(front),
                   np.stack(speed), np.array([head.leader_length_m] + [p.follower_length_m for p in chain]))


def extract_platoons(pairs: Sequence[Pair], followers: int = 2, min_duration_s: float = 30.0) -> list[Platoon]:
    """Every platoon of ``followers`` simulated cars that ``pairs`` chain into (module docstring).

    A chain links pair ``q`` behind pair ``p`` when ``q``'s leader is ``p``'s follower; its frames are the
    intersection of its pairs' frames, kept when at least ``min_duration_s`` long. Sorted by (first frame,
    leader id). ``pairs`` must come from one recording site (NGSIM ids repeat across sites).
    """
    if followers < 1:
        raise ValueError(f"followers must be >= 1, not {followers}")
    min_frames = int(round(min_duration_s / DT_S))
    behind: dict[int, list[Pair]] = {}
    for p in pairs:
        behind.setdefault(p.leader_id, []).append(p)
    chains: list[tuple[list[Pair], int, int]] = [([p], p.first_frame, p.first_frame + p.n_frames) for p in pairs]
    for _ in range(followers - 1):
        longer = []
        for chain, first, last in chains:
            for q in behind.get(chain[-1].follower_id, []):
                lo, hi = max(first, q.first_frame), min(last, q.first_frame + q.n_frames)
                if hi - lo >= min_frames:
                    longer.append((chain + [q], lo, hi))
        chains = longer
    platoons = [_platoon(c, lo, hi) for c, lo, hi in chains if hi - lo >= min_frames]
    return sorted(platoons, key=lambda p: (p.first_frame, p.vehicle_ids))
