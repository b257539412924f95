"""Pairs and their replays as indicator traces (:class:`~sumo_ai2.calibration.indicators.Trace`)."""

from __future__ import annotations

from collections.abc import Sequence

from sumo_ai2.calibration.indicators import Trace
from sumo_ai2.data.pairs import Pair
from sumo_ai2.sim.replay import Replay


def recorded_trace(pair: Pair) -> Trace:
    """The real follower behind its real leader."""
    gap = pair.spacing_m - pair.leader_length_m
    return Trace(gap, pair.follower_speed_mps, pair.leader_speed_mps, bool((gap <= 0).any()))


def simulated_trace(pair: Pair, replay: Replay) -> Trace:
    """The simulated follower behind the recorded leader (the leader's recorded speed)."""
    spacing = replay.spacing_m
    return Trace(spacing - pair.leader_length_m, replay.follower_speed_mps, pair.leader_speed_mps,
                 replay.collided, (spacing - pair.spacing_m) / pair.spacing_m)


def simulated_traces(pairs: Sequence[Pair], replays: Sequence[Replay]) -> list[Trace]:
    """``replays`` may hold several seeds' replays of ``pairs`` one after another (seed-major)."""
    return [simulated_trace(pairs[i % len(pairs)], r) for i, r in enumerate(replays)]
