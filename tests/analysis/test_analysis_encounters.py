"""Classic measures every 0.1 s step (closed-form approaches) and the encounters they make."""

import math

import numpy as np
import pytest

from sumo_ai2.analysis.config import ConflictRule
from sumo_ai2.analysis.encounters import ClassicMonitor
from sumo_ai2.analysis.events import EventTracker
from sumo_ai2.sim.state import VehicleFrame

L, W = 4.0, 1.8


def frame(t, xy, heading, speed, lanes):
    n = len(xy)
    xy = np.asarray(xy, float)
    return VehicleFrame(
        ids=tuple(f"v{k}" for k in range(n)), time_s=round(t, 9), xyz_m=np.column_stack([xy, np.zeros(n)]),
        heading_rad=np.asarray(heading, float), speed_mps=np.asarray(speed, float), accel_mps2=np.zeros(n),
        slope_rad=np.zeros(n), length_m=np.full(n, L), width_m=np.full(n, W), lane_pos_m=xy[:, 0] + L / 2,
        lat_pos_m=np.zeros(n), edge_id=tuple(lane.rpartition("_")[0] for lane in lanes), lane_id=tuple(lanes),
        vclass=("passenger",) * n, lane_index=np.zeros(n, dtype=np.int64))


def run(frames, leaders, merge_gap_s=1.0):
    """Feed every step to a monitor and a tracker as the runner does (closing every 0.5 s)."""
    mon = ClassicMonitor(ConflictRule(ssm_range_m=50.0, merge_gap_s=merge_gap_s))
    tr = EventTracker(ConflictRule(merge_gap_s=merge_gap_s), encounters=mon)
    events = []
    for k, (f, (lead, gap)) in enumerate(zip(frames, leaders)):
        for o in mon.step(f, lead, gap):
            tr.observe(o)
        if k % 5 == 0:
            for o in mon.ended(f.time_s):
                tr.observe(o)
            events += tr.close_stale(f.time_s)
            mon.prune(f.time_s)
    for o in mon.ended(math.inf):
        tr.observe(o)
    return events + tr.close_all()


def approach():
    """Follower v0 closes on leader v1 (10 m/s) at dv = 10 m/s from a 32 m gap, then brakes at 20 m/s^2 relative
    from t = 0.3 s: TTC(t) = 3.2 - t before, (29 - 10 tau + 10 tau^2) / (10 - 20 tau) after (tau = t - 0.3).
    Its minimum, 2.9 s at t = 0.3 s, lies between the analysis steps 0 and 0.5 s (TTC 3.2 and 4.57 s)."""
    frames, leaders = [], []
    for k in range(16):
        t = 0.1 * k
        tau = max(t - 0.3, 0.0)
        gap = 32.0 - 10.0 * min(t, 0.3) - (10.0 * tau - 10.0 * tau**2)
        dv = 10.0 - 20.0 * tau
        x_l = 100.0 + 10.0 * t
        x_f = x_l - L - gap
        frames.append(frame(t, [[x_f, 0.0], [x_l, 0.0]], [0.0, 0.0], [10.0 + dv, 10.0], ["e_0", "e_0"]))
        leaders.append((np.array([1, -1]), np.array([gap, np.inf])))
    return frames, leaders


def test_a_ttc_minimum_between_analysis_steps_is_found_at_0_1_s():
    frames, leaders = approach()
    (ev,) = run(frames, leaders)
    assert ev.min_ttc.value == pytest.approx(2.9, abs=1e-9) and ev.min_ttc.time_s == pytest.approx(0.3)
    assert (ev.ego, ev.foe) == ("v0", "v1") and ev.criterion == "classic" and ev.conflict_type == "rear-end"
    assert ev.min_ttc.speed_mps == pytest.approx(20.0)
    assert (ev.begin_s, ev.end_s) == (0.0, pytest.approx(1.5))  # the whole encounter, as SUMO's device
    # DRAC = dv^2 / (2 gap) peaks at 100 / 58 = 1.72 m/s^2 < 3: not reported, as SUMO's device does not
    assert not ev.max_drac.defined and not ev.pet.defined


def test_the_same_approach_sampled_at_analysis_steps_only_is_no_conflict():
    frames, leaders = approach()
    assert run(frames[::5], leaders[::5]) == []  # TTC 3.2 s and 4.57 s: SUMO's device would see the 2.9 s


def test_adjacent_lanes_with_a_sway_are_no_conflict_by_2d_ttc_alone():
    """v1 in the next lane side by side with v0, drifting towards v0's lane at 1 m/s (2-D TTC about 1.4 s < 3 s),
    never anyone's leader along the lanes: the 2-D TTC is recorded but makes no conflict."""
    frames = [frame(0.1 * k, [[0.0, 0.0], [1.0, 3.2 - 0.1 * k]], [0.0, -math.atan2(1.0, 20.0)], [20.0, 20.025],
                    ["e_0", "e_1"]) for k in range(11)]
    none = [(np.array([-1, -1]), np.full(2, np.inf))] * 11
    assert run(frames, none) == []
    monitor = ClassicMonitor()
    obs = monitor.step(frames[0], *none[0])
    assert len(obs) == 1 and obs[0].ttc_s == math.inf and not obs[0].following
    assert obs[0].ttc_2d_s == pytest.approx(3.2 - W, abs=0.1)  # lateral gap 1.4 m at 1 m/s (boxes turned 2.9 deg)


def test_measured_pet_of_crossing_paths():
    """v0 along +x and v1 along +y at 10 m/s; their centres pass the crossing point at 2.0 s and 3.5 s. With 4 m
    cars: PET = (3.5 - 0.2) - (2.0 + 0.2) = 1.1 s < 2 s."""
    frames = []
    for k in range(61):
        t = 0.1 * k
        frames.append(frame(t, [[10.0 * (t - 2.0), 0.0], [0.0, 10.0 * (t - 3.5)]], [0.0, math.pi / 2],
                            [10.0, 10.0], ["a_0", "b_0"]))
    leaders = [(np.array([-1, -1]), np.full(2, np.inf))] * len(frames)
    (ev,) = run(frames, leaders)
    assert ev.pet.value == pytest.approx(1.1, abs=1e-6) and ev.criterion == "classic"
    assert ev.conflict_type == "crossing" and ev.ego == "v1"  # the second to pass is the ego at the PET
    assert not ev.min_ttc.defined  # neither follows the other along its lanes


def test_encounter_begin_and_end_come_from_the_range():
    """A follower that enters the 50 m range at t = 0, closes to TTC < 3 s and falls back out of range."""
    frames, leaders = [], []
    for k in range(80):
        t = 0.1 * k
        gap = 45.0 - 20.0 * t + 5.0 * t**2  # dv = 20 - 10 t: closing until 2 s, opening after
        frames.append(frame(t, [[0.0, 0.0], [gap + L, 0.0]], [0.0, 0.0], [30.0 - 10.0 * t, 10.0], ["e_0", "e_0"]))
        leaders.append((np.array([1, -1]), np.array([gap, np.inf])))
    (ev,) = run(frames, leaders)
    in_range = [f.time_s for f, (_, g) in zip(frames, leaders) if np.hypot(*(f.xyz_m[1, :2] - f.xyz_m[0, :2])) <= 50
                or g[0] <= 50]
    assert ev.begin_s == 0.0 and ev.end_s == pytest.approx(max(in_range))
    # TTC(t) = gap / (20 - 10 t); minimum over the 0.1 s grid
    grid = np.arange(0, 2.0, 0.1)
    ttc = (45 - 20 * grid + 5 * grid**2) / (20 - 10 * grid)
    assert ev.min_ttc.value == pytest.approx(ttc.min()) and ev.min_ttc.time_s == pytest.approx(grid[ttc.argmin()])


def test_touching_along_the_lane_is_ttc_0_and_never_an_infinite_drac():
    f = frame(0.0, [[0.0, 0.0], [L - 0.1, 0.0]], [0.0, 0.0], [15.0, 10.0], ["e_0", "e_0"])
    (o,) = ClassicMonitor().step(f, np.array([1, -1]), np.array([-0.1, np.inf]))
    assert o.ttc_s == 0.0 and o.drac_mps2 == 0.0
