"""The trade-off a safety calibration faces: time-gap spread against spacing error, read from its trials.

A heterogeneous population reproduces the spread of real time gaps only with drivers that differ from each
other; a drawn driver is not the recorded follower of its pair, so the more the drivers differ, the larger the
spacing error against the recorded trajectories. The front makes this visible per family: among the search's
completed trials with no collision and short-TTC episodes within the target band (0.67-1.5x real), the trials
that no other trial beats on both the spacing RMSPE and the KS distance of time gaps (calibration pairs, the
search's replicates), by increasing RMSPE.
"""

from __future__ import annotations

from collections.abc import Iterable

EPISODE_BAND = (0.67, 1.5)
"""Simulated / real TTC <= 3 s episodes per vehicle-hour a trial of the front must reach (the target band)."""


def front(trials: Iterable, real_episodes_per_veh_h: float, rmspe_reference: float) -> list[dict]:
    """The front (module docstring) of Optuna ``trials`` that carry the search's user attributes.

    Returns:
        ``[{"trial", "rmspe_spacing", "rmspe_ratio", "ks_time_gap", "ks_min_ttc", "episodes_ratio"}, ...]``
        by increasing ``rmspe_spacing`` (and so decreasing ``ks_time_gap``); ``rmspe_ratio`` is relative to
        ``rmspe_reference`` (the trajectory fit on the same pairs).
    """
    lo, hi = EPISODE_BAND
    rows = []
    if not real_episodes_per_veh_h:
        return []
    for t in trials:
        ind, ks = t.user_attrs.get("indicators"), t.user_attrs.get("ks")
        if not ind or not ks or ind["collisions"] or ks["time_gap_s"] is None:
            continue
        ratio = (ind["ttc3_episodes_per_veh_h"] or 0.0) / real_episodes_per_veh_h
        if lo <= ratio <= hi:
            rows.append((ind["rmspe_spacing"], ks["time_gap_s"], ks["min_ttc_s"], ratio, t.number))
    out, best = [], float("inf")
    for rmspe, ks_gap, ks_min, ratio, number in sorted(rows):
        if ks_gap < best:
            best = ks_gap
            out.append({"trial": number, "rmspe_spacing": round(rmspe, 4),
                        "rmspe_ratio": round(rmspe / rmspe_reference, 3), "ks_time_gap": round(ks_gap, 4),
                        "ks_min_ttc": None if ks_min is None else round(ks_min, 4),
                        "episodes_ratio": round(ratio, 3)})
    return out
