"""Car-following safety indicators of recorded or replayed pairs (pure, batched over frames).

Definitions (per frame k of one pair, SI units; ``gap = spacing - leader length``, the bumper-to-bumper gap,
``spacing`` the front-to-front distance):

- TTC: ``gap / (v_f - v_l)`` while closing (``v_f > v_l``) with a positive gap, else infinite [s];
- DRAC: ``(v_f - v_l)^2 / (2 gap)`` while closing with a positive gap, else 0 [m/s^2];
- time gap: ``gap / v_f`` for ``v_f >= 5 m/s``, else undefined [s];
- an *episode* is a maximal run of consecutive frames with TTC <= 3 s; TET counts those frames x 0.1 s;
- the minimum TTC of a pair is over its frames (infinite when it never closes).

Rates are per vehicle-hour of the followers (``sum of frames x 0.1 s / 3600``). The simulated side pools all
seeds' replays (vehicle-hours and counts add up). A *collision* is SUMO reporting one for the simulated
follower; on the recorded side, a pair whose recorded gap reaches 0.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy.stats import ks_2samp

from sumo_ai2.clock import DT_S

TTC_LEVEL_S = 3.0
"""TTC at or below which a frame is exposed (episodes, TET, the share of pairs) [s]."""
DRAC_LEVEL_MPS2 = 3.0
"""DRAC above which a frame counts (SUMO's SSM device threshold) [m/s^2]."""
TIME_GAP_MIN_SPEED_MPS = 5.0
"""Follower speed from which a time gap is defined [m/s]."""
_INF_CAP = 1.0e6
"""Stand-in for infinity in rank statistics (KS) [s]."""


def ttc_s(gap_m: np.ndarray, v_follower_mps: np.ndarray, v_leader_mps: np.ndarray) -> np.ndarray:
    """TTC per frame, any equal shapes [m, m/s, m/s] -> same shape [s]; inf unless closing with gap > 0."""
    closing = v_follower_mps - v_leader_mps
    ok = (closing > 0) & (gap_m > 0)
    return np.where(ok, gap_m / np.where(ok, closing, 1.0), np.inf)


def drac_mps2(gap_m: np.ndarray, v_follower_mps: np.ndarray, v_leader_mps: np.ndarray) -> np.ndarray:
    """DRAC per frame, any equal shapes -> same shape [m/s^2]; 0 unless closing with gap > 0."""
    closing = v_follower_mps - v_leader_mps
    ok = (closing > 0) & (gap_m > 0)
    return np.where(ok, closing**2 / (2.0 * np.where(ok, gap_m, 1.0)), 0.0)


def time_gap_s(gap_m: np.ndarray, v_follower_mps: np.ndarray) -> np.ndarray:
    """Time gap per frame [s], NaN where the follower is slower than :data:`TIME_GAP_MIN_SPEED_MPS`."""
    ok = v_follower_mps >= TIME_GAP_MIN_SPEED_MPS
    return np.where(ok, gap_m / np.where(ok, v_follower_mps, 1.0), np.nan)


def count_episodes(exposed: np.ndarray) -> int:
    """Maximal runs of True in a 1-D boolean array (frames in time order)."""
    exposed = np.asarray(exposed, dtype=bool)
    if exposed.size == 0:
        return 0
    return int(exposed[0]) + int(np.count_nonzero(exposed[1:] & ~exposed[:-1]))


@dataclass(frozen=True)
class Trace:
    """One pair's frames as the indicators need them (recorded or simulated follower, recorded leader).

    Attributes:
        gap_m: bumper-to-bumper gap, shape ``(T,)`` [m].
        v_follower_mps: follower speed, shape ``(T,)`` [m/s].
        v_leader_mps: leader speed, shape ``(T,)`` [m/s].
        collided: the follower collided (SUMO's report, or a recorded gap <= 0).
        spacing_error: ``(s_sim - s_obs) / s_obs`` per frame, shape ``(T,)``, for simulated traces (else None).
    """

    gap_m: np.ndarray
    v_follower_mps: np.ndarray
    v_leader_mps: np.ndarray
    collided: bool
    spacing_error: np.ndarray | None = None


@dataclass(frozen=True)
class Samples:
    """The pooled samples behind :class:`Indicators` and the KS distances.

    Attributes:
        time_gap_s: defined time gaps of all frames, shape ``(F,)`` [s].
        ttc_s: finite TTCs of all frames, shape ``(G,)`` [s].
        min_ttc_s: minimum TTC per pair (inf: never closing), shape ``(P,)`` [s].
    """

    time_gap_s: np.ndarray
    ttc_s: np.ndarray
    min_ttc_s: np.ndarray


def quantile(x: np.ndarray, q: float) -> float:
    """Linear-interpolation quantile (numpy's default) that allows infinite values: a quantile that falls
    between a finite value and inf is inf."""
    v = np.sort(np.asarray(x, dtype=np.float64))
    h = (v.size - 1) * q
    lo, hi = int(np.floor(h)), int(np.ceil(h))
    if np.isinf(v[hi]) and hi > lo:
        return float("inf")
    return float(v[lo] + (h - lo) * (v[hi] - v[lo])) if hi > lo else float(v[lo])


def _quantiles(x: np.ndarray, qs: Sequence[float]) -> dict[str, float | None]:
    return {f"q{round(q * 100)}": (quantile(x, q) if x.size else None) for q in qs}


def _per_trace(tr: Trace) -> tuple[np.ndarray, np.ndarray]:
    """(TTC per frame, defined time gaps) of one trace."""
    g = time_gap_s(tr.gap_m, tr.v_follower_mps)
    return ttc_s(tr.gap_m, tr.v_follower_mps, tr.v_leader_mps), g[~np.isnan(g)]


def _pooled(per_trace: Sequence[tuple[np.ndarray, np.ndarray]]) -> Samples:
    cat = (lambda xs: np.concatenate(xs) if xs else np.zeros(0))
    return Samples(cat([g for _, g in per_trace]), cat([t[np.isfinite(t)] for t, _ in per_trace]),
                   np.asarray([float(t.min()) if t.size else float("inf") for t, _ in per_trace], dtype=np.float64))


def samples(traces: Sequence[Trace]) -> Samples:
    """Pool the frames of ``traces`` into :class:`Samples`."""
    return _pooled([_per_trace(tr) for tr in traces])


def indicators(traces: Sequence[Trace]) -> dict:
    """The indicator record of ``traces`` (the ``IND`` of the evaluation schema), rates per vehicle-hour.

    ``rmspe_spacing`` is present when every trace has a spacing error (simulated traces).
    """
    frames = sum(tr.gap_m.size for tr in traces)
    veh_h = frames * DT_S / 3600.0
    per_trace = [_per_trace(tr) for tr in traces]
    episodes = exposed = drac_frames = 0
    for tr, (t, _) in zip(traces, per_trace):
        low = t <= TTC_LEVEL_S
        episodes += count_episodes(low)
        exposed += int(np.count_nonzero(low))
        drac_frames += int(np.count_nonzero(drac_mps2(tr.gap_m, tr.v_follower_mps, tr.v_leader_mps) > DRAC_LEVEL_MPS2))
    s = _pooled(per_trace)
    rate = (lambda n: n / veh_h if veh_h > 0 else None)
    out = {
        "ttc3_episodes_per_veh_h": rate(episodes),
        "tet3_s_per_veh_h": rate(exposed * DT_S),
        "pairs_min_ttc_le_3_share": float(np.mean(s.min_ttc_s <= TTC_LEVEL_S)) if s.min_ttc_s.size else None,
        "time_gap_s": _quantiles(s.time_gap_s, (0.1, 0.5, 0.9)),
        "min_ttc_s": _quantiles(s.min_ttc_s, (0.1, 0.5)),
        "drac_gt_3_frames_per_veh_h": rate(drac_frames),
        "collisions": int(sum(tr.collided for tr in traces)),
    }
    if traces and all(tr.spacing_error is not None for tr in traces):
        e = np.concatenate([tr.spacing_error for tr in traces])
        out["rmspe_spacing"] = float(np.sqrt(np.mean(e**2)))
    return out


def ks(real: np.ndarray, simulated: np.ndarray) -> float | None:
    """Two-sample Kolmogorov-Smirnov statistic (sup of the CDFs' difference); None if a side is empty."""
    if real.size == 0 or simulated.size == 0:
        return None
    return float(ks_2samp(np.minimum(real, _INF_CAP), np.minimum(simulated, _INF_CAP)).statistic)


def ks_distances(real: Samples, simulated: Samples) -> dict[str, float | None]:
    """The evaluation schema's ``ks``: time gap per frame, minimum TTC per pair, TTC per frame."""
    return {"time_gap_s": ks(real.time_gap_s, simulated.time_gap_s),
            "min_ttc_s": ks(real.min_ttc_s, simulated.min_ttc_s),
            "ttc_s": ks(real.ttc_s, simulated.ttc_s)}
