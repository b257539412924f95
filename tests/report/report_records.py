"""Synthetic but physically consistent records for the report tests (imported by name, and by conftest.py).

A two-lane eastbound road (lanes at y = -1.6 and -4.8 m) and a crossing side road. Encounters are built from
constant-speed kinematics so every measure has a closed form: rear-end TTC = gap / dv with gap measured
bumper to bumper, DRAC = dv^2 / (2 gap). HF-TTC per mode follows the paper's threshold rule
(|dx| <= r_x and |dy| <= r_y), evaluated on the sampled trajectories. A 5 km freeway (:func:`freeway_lanes`)
with its conflicts and exposure gives the report a long corridor.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from sumo_ai2.records.schema import (
    BehaviourDistribution,
    ConflictEvent,
    CriticalPairSnapshot,
    EncounterType,
    MeasurePoint,
)

DT_S = 0.1
LENGTH_M = 5.0
R_X_M, R_Y_M = 5.0, 2.0
BEHAVIOURS = ("last-step", "average", "self-prediction")


def threshold_ttc_s(host_xy: np.ndarray, amb_xy: np.ndarray, dt_s: float = DT_S) -> np.ndarray:
    """Paper HF-TTC: first sample time t_k = (k + 1) dt with |dx| <= r_x and |dy| <= r_y; inf if none.

    Shapes: host (..., T, 2), ambient (..., T, 2) -> (...).
    """
    d = np.abs(host_xy - amb_xy)
    hit = (d[..., 0] <= R_X_M) & (d[..., 1] <= R_Y_M)
    first = np.argmax(hit, axis=-1)
    return np.where(hit.any(axis=-1), (first + 1) * dt_s, np.inf)


def rear_end_event(k: int, gap_m: float, v_f: float, v_l: float, t0: float, lane: str = "E0_0") -> ConflictEvent:
    """Follower ``f{k}`` behind leader ``l{k}`` on ``lane``; TTC = gap / (v_f - v_l)."""
    ttc = gap_m / (v_f - v_l)
    drac = (v_f - v_l) ** 2 / (2 * gap_m)
    x = 100.0 + 40.0 * k
    y = -1.6 if lane.endswith("_0") else -4.8
    dist = BehaviourDistribution("average", t0, hfttc_s=[ttc, ttc + 1.0, math.inf], probability=[0.5, 0.3, 0.2])
    return ConflictEvent(
        begin_s=t0 - 1.0, end_s=t0 + 2.0, ego=f"f{k}", foe=f"l{k}",
        min_ttc=MeasurePoint(t0, x, y, 4.0, int(EncounterType.FOLLOWING_FOLLOWER), ttc, v_f),
        max_drac=MeasurePoint(t0, x, y, 4.0, int(EncounterType.FOLLOWING_FOLLOWER), drac, v_f),
        max_speed_mps=v_f, delta_speed_mps=v_f - v_l, initial_decel_mps2=1.0, max_decel_mps2=3.0,
        max_delta_v_mps=(v_f - v_l) / 2, conflict_angle_deg=2.0 * k, first_xy_m=(x - 20.0, y),
        last_xy_m=(x + 40.0, y), edge="E0", lane=lane, lane_pos_m=x, z_m=4.0,
        min_hfttc_s={"average": ttc, "last-step": ttc + 0.5}, max_p_conflict=0.8, distributions=[dist],
    )


def crossing_event(t0: float) -> ConflictEvent:
    """A crossing conflict at the side-road junction (angle 90 deg), with a PET."""
    return ConflictEvent(
        begin_s=t0 - 2.0, end_s=t0 + 1.0, ego="c1", foe="c2",
        min_ttc=MeasurePoint(t0, 400.0, -3.2, None, int(EncounterType.CROSSING_FOLLOWER), 1.2, 10.0),
        pet=MeasurePoint(t0 + 1.0, 400.0, -3.2, None, int(EncounterType.CROSSING_FOLLOWER), 0.9, 10.0),
        max_speed_mps=12.0, delta_speed_mps=14.1, conflict_angle_deg=90.0, first_xy_m=(380.0, -3.2),
        last_xy_m=(410.0, -3.2), edge="E1", lane="E1_0", lane_pos_m=20.0, z_m=0.0,
        min_hfttc_s={"average": 1.1}, max_p_conflict=0.4,
    )




def lanes() -> list[tuple[str, str, np.ndarray]]:
    """Lane shapes: E0 (two lanes, 0..800 m), E1 (side road crossing at x = 400)."""
    x = np.linspace(0.0, 800.0, 9)
    return [
        ("E0", "E0_0", np.stack([x, np.full_like(x, -1.6)], axis=1)),
        ("E0", "E0_1", np.stack([x, np.full_like(x, -4.8)], axis=1)),
        ("E1", "E1_0", np.array([[398.4, 200.0], [398.4, -200.0]])),
    ]




def snapshot(time_s: float = 12.0, host_speed: float = 25.0, amb_speed: float = 18.0) -> CriticalPairSnapshot:
    """Host closing on an ambient vehicle 20 m ahead in the same lane; 3 behaviours x 4 modes."""
    th, t_f, m = 30, 50, 4
    past = np.arange(-th + 1, 1) * DT_S  # (Th,) last = now
    fut = np.arange(1, t_f + 1) * DT_S  # (T,)
    host_hist = np.stack([host_speed * past, np.full(th, -1.6)], axis=1)
    amb_hist = np.stack([20.0 + amb_speed * past, np.full(th, -1.6)], axis=1)
    host_accel = np.array([0.0, -1.0, -2.5])  # per behaviour [m/s^2]
    plans = np.stack([np.stack([host_speed * fut + 0.5 * a * fut**2, np.full(t_f, -1.6)], axis=1)
                      for a in host_accel])  # (B, T, 2)
    amb_accel = np.array([0.0, -1.5, 1.0, -3.0])  # per mode [m/s^2]
    lateral = np.array([0.0, 0.0, -3.2, 0.0])  # mode 2 changes lane (to y = -4.8)
    modes = np.stack([np.stack([20.0 + amb_speed * fut + 0.5 * a * fut**2,
                                -1.6 + ly * np.clip(fut / 3.0, 0, 1)], axis=1)
                      for a, ly in zip(amb_accel, lateral)])  # (M, T, 2)
    modes = np.broadcast_to(modes, (3, m, t_f, 2)).copy()  # (B, M, T, 2)
    prob = np.array([[0.4, 0.3, 0.2, 0.1], [0.35, 0.35, 0.2, 0.1], [0.25, 0.25, 0.4, 0.1]])
    hfttc = threshold_ttc_s(plans[:, None], modes)  # (B, M)
    future = np.stack([20.0 + amb_speed * fut, np.full(t_f, -1.6)], axis=1)
    ids = ("host", "amb", "v3", "v4", "v5")
    incidence = np.array([[1, 1, 0, 0], [1, 1, 1, 0], [0, 1, 1, 0], [0, 0, 0, 1], [0, 0, 1, 1]], dtype=bool)
    return CriticalPairSnapshot(
        time_s=time_s, host_id="host", ambient_id="amb", behaviours=BEHAVIOURS,
        host_history_xy_m=host_hist, host_plans_xy_m=plans, ambient_history_xy_m=amb_hist,
        ambient_modes_xy_m=modes, probability=prob, hfttc_s=hfttc, ambient_future_xy_m=future,
        others_xy_m=np.array([[35.0, -4.8], [-15.0, -4.8], [60.0, -1.6]]), others_ids=("v3", "v4", "v5"),
        incidence=incidence, incidence_ids=ids,
    )










def freeway_lanes() -> list[tuple[str, str, np.ndarray]]:
    """Eastbound lanes at y = -3.8, -7.4, -11 m and westbound at +3.8, +7.4, +11 m, 0..5,000 m in three edges
    each; an on-ramp per direction joining from 60 m out."""
    out = []
    for sign, name in ((1, "eb"), (-1, "wb")):
        cuts = [0.0, 2000.0, 3500.0, 5000.0] if sign > 0 else [5000.0, 3000.0, 1500.0, 0.0]
        for k, (a, b) in enumerate(zip(cuts, cuts[1:])):
            for lane in range(3):
                y = -sign * (3.8 + 3.6 * (2 - lane))  # lane 0 (rightmost) furthest from the median
                out.append((f"{name}_main_{k}", f"{name}_main_{k}_{lane}", np.array([[a, y], [b, y]])))
        x0 = 1500.0 if sign > 0 else 3500.0
        out.append((f"{name}_on", f"{name}_on_0", np.array([[x0, -sign * 70.0], [x0 + sign * 500.0, -sign * 14.6]])))
    return out


def freeway_events() -> list[ConflictEvent]:
    """Rear-end conflicts: 30 eastbound near 3,600 m (lane 1 of eb_main_2), 12 westbound near 1,000 m."""
    out = []
    for k in range(42):
        east = k < 30
        x = 3600.0 + 5.0 * k if east else 1000.0 - 5.0 * k
        y, lane = (-7.4, "eb_main_2_1") if east else (7.4, "wb_main_2_1")
        e = rear_end_event(k, 5.0 + 0.1 * k, 25.0, 18.0, 430.0 + k)
        out.append(dataclasses.replace(e, ego=f"{'eb' if east else 'wb'}_through_peak.{1000 + k}",
                                       foe=f"{'eb' if east else 'wb'}_exit_peak.{2000 + k}", edge=lane[:-2], lane=lane,
                                       min_ttc=dataclasses.replace(e.min_ttc, x_m=x, y_m=y), first_xy_m=(x, y)))
    return out


#: Edges whose vehicles are exposed to TTC <= TTC* (the others have no conflict, or their conflicts and no TET).
EXPOSED = ("eb_main_2", "eb_main_0", "wb_main_1", "eb_on", "(no such edge)")


def freeway_stats(events, lanes):
    """The freeway's network statistics (a ``NetworkStats``): 60 s analysed from 420 s, ``events`` counted."""
    from sumo_ai2.report.network_stats import NetworkStats, NetworkStatsConfig

    stats = NetworkStats(NetworkStatsConfig(bin_s=10.0))
    ids = [f"v{k}" for k in range(len(lanes))]
    exposed = np.array([edge in EXPOSED for edge, _, _ in lanes])
    for step in range(120):  # 60 s after a 420 s warm-up, one vehicle per lane, TTC 2 s on every tenth step
        ttc = np.where(exposed & (step % 10 == 0), 2.0, np.inf)
        stats.add_step(420.0 + 0.5 * step, 0.5, ids, [e for e, _, _ in lanes], [lane for _, lane, _ in lanes], ttc)
    stats.add_conflicts(events)
    return stats
