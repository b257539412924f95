"""The time-gap / spacing-error front of a calibration's trials."""

from __future__ import annotations

from types import SimpleNamespace

from sumo_ai2.calibration.trade_off import front


def _trial(number, rmspe, ks_gap, episodes, collisions=0, ks_min=0.3):
    return SimpleNamespace(number=number, user_attrs={
        "indicators": {"rmspe_spacing": rmspe, "ttc3_episodes_per_veh_h": episodes, "collisions": collisions},
        "ks": {"time_gap_s": ks_gap, "min_ttc_s": ks_min}})


def test_front_keeps_the_trials_no_other_beats_on_both_within_the_episode_band():
    real = 40.0
    trials = [
        _trial(0, 0.30, 0.40, 40.0),   # on the front (lowest RMSPE)
        _trial(1, 0.32, 0.45, 40.0),   # beaten by 0 on both
        _trial(2, 0.35, 0.20, 50.0),   # on the front
        _trial(3, 0.36, 0.05, 80.0),   # episodes 2x real: outside the band
        _trial(4, 0.40, 0.10, 30.0),   # on the front (episodes 0.75x)
        _trial(5, 0.41, 0.01, 40.0, collisions=1),  # collides
        _trial(6, 0.50, 0.15, 40.0),   # beaten by 4
    ]
    rows = front(trials, real, rmspe_reference=0.25)
    assert [r["trial"] for r in rows] == [0, 2, 4]
    assert [r["rmspe_ratio"] for r in rows] == [1.2, 1.4, 1.6]
    assert [r["episodes_ratio"] for r in rows] == [1.0, 1.25, 0.75]
    assert front([_trial(0, 0.3, 0.4, 40.0)], 0.0, 0.25) == []  # no real episode: no band
