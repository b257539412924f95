"""Pairs, platoons and their replays as indicator traces (:class:`~sumo_ai2.calibration.indicators.Trace`)."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from sumo_ai2.calibration.indicators import Trace
from sumo_ai2.data.pairs import Pair
from sumo_ai2.data.platoons import Platoon
from sumo_ai2.sim.replay import PlatoonReplay, Replay


def recorded_trace(pair: Pair) -> Trace:
    """The real follower behind its real leader."""
    gap = pair.spacing_m - pair.leader_length_m
    return Trace(gap, pair.follower_speed_mps, pair.leader_speed_mps, bool((gap <= 0).any()))


def simulated_trace(pair: Pair, replay: Replay, leader_speed_mps: np.ndarray | None = None) -> Trace:
    """The simulated follower behind the replayed leader: its recorded speed unless ``leader_speed_mps``
    (shape ``(T,)`` [m/s]) is given (a simulated car ahead); spacing error against the recorded pair."""
    spacing = replay.spacing_m
    v_leader = pair.leader_speed_mps if leader_speed_mps is None else leader_speed_mps
    return Trace(spacing - pair.leader_length_m, replay.follower_speed_mps, v_leader,
                 replay.collided, (spacing - pair.spacing_m) / pair.spacing_m)


def simulated_traces(pairs: Sequence[Pair], replays: Sequence[Replay]) -> list[Trace]:
    """``replays`` may hold several seeds' replays of ``pairs`` one after another (seed-major)."""
    return [simulated_trace(pairs[i % len(pairs)], r) for i, r in enumerate(replays)]


def platoon_traces(platoon: Platoon, replay: PlatoonReplay | None = None) -> list[Trace]:
    """One trace per follower of ``platoon`` (follower 1 first): recorded, or simulated by ``replay``.

    Simulated follower 1 is behind the recorded leader (its recorded speed, as :func:`simulated_trace`);
    follower i > 1 behind simulated follower i - 1 (SUMO's speed of it).
    """
    links = range(1, platoon.n_followers + 1)
    if replay is None:
        return [recorded_trace(platoon.link(i)) for i in links]
    return [simulated_trace(platoon.link(i), replay.link(i), None if i == 1 else replay.speed_mps[i - 1])
            for i in links]
