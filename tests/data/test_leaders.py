"""Leader-chain features against hand-computed values on small frames."""

import numpy as np
import pandas as pd
import pytest

from sumo_ai2.analysis.live_scenes import frame_leaders
from sumo_ai2.data.leaders import LEAD_WIDTH, leader_features
from sumo_ai2.data.scenes import SceneConfig, build_scenes

# one frame: a lane of four cars heading +x, a car in the next lane, one coming the other way in the same band,
# one on an overpass above the lane, and a truck far ahead beyond the reach
X = np.array([0.0, 30.0, 60.0, 100.0, 10.0, 20.0, 15.0, 400.0])
Y = np.array([0.0, 0.3, -0.2, 0.0, 3.2, 0.5, 0.0, 0.0])
Z = np.array([0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 7.0, 0.0])
HEADING = np.array([0.0, 0.0, 0.0, 0.0, 0.0, np.pi, 0.0, 0.0])
SPEED = np.array([20.0, 18.0, 15.0, 25.0, 22.0, 30.0, 20.0, 10.0])
SPEED_1S = np.array([20.0, 19.0, np.nan, 24.0, 22.0, 30.0, 20.0, 10.0])
LENGTH = np.array([4.6, 4.6, 16.5, 4.6, 4.6, 4.6, 4.6, 16.5])


def _features(group=None, **over):
    args = dict(x_m=X, y_m=Y, z_m=Z, heading_rad=HEADING, speed_mps=SPEED, speed_1s_ago_mps=SPEED_1S,
                length_m=LENGTH)
    args.update(over)
    return leader_features(np.zeros(len(X), int) if group is None else group, **args)


def test_the_chain_of_the_first_car_is_the_next_three_in_its_lane():
    f = _features()
    assert f.shape == (8, LEAD_WIDTH)
    expected = [0.46,
                1, (30 - 4.6) / 50, (18 - 20) / 10, (18 - 19) / 10, 0.46,
                1, (30 - 0.5 * (16.5 + 4.6)) / 50, (15 - 20) / 10, 0.0, 1.65,  # no speed 1 s ago: 0
                1, (40 - 0.5 * (4.6 + 16.5)) / 50, (25 - 20) / 10, (25 - 24) / 10, 0.46]
    np.testing.assert_allclose(f[0], expected, atol=1e-6)


def test_other_lanes_directions_levels_and_far_vehicles_are_not_leaders():
    f = _features()
    np.testing.assert_array_equal(f[3, 1:], 0.0)  # the lane's first car: the truck 300 m ahead is beyond reach
    assert f[4, 1] == 0.0  # the car in the next lane has nobody ahead in its band
    assert f[5, 1] == 0.0  # the oncoming car: the lane's cars head the other way
    assert f[6, 1] == 0.0  # the overpass car: the lane below is not its lane


def test_rows_of_other_frames_never_lead():
    group = np.array([0, 1, 0, 0, 0, 0, 0, 0])  # car 1 is in another frame
    f = _features(group)
    assert f[0, 2] == pytest.approx((60 - 0.5 * (4.6 + 16.5)) / 50)


def test_mirroring_the_frame_leaves_the_features_unchanged():
    np.testing.assert_allclose(_features(y_m=-Y, heading_rad=-HEADING), _features(), atol=1e-6)


def test_scenes_and_live_frames_carry_the_same_features():
    # four cars in one lane for 100 frames, the table path (build_scenes) and the live path (frame_leaders)
    frames = np.arange(100)
    rows = []
    for k, (x0, v) in enumerate([(0.0, 20.0), (40.0, 18.0), (70.0, 16.0), (95.0, 15.0)]):
        for fr in frames:
            rows.append(dict(track_id=f"c{k}", frame=fr, t_s=fr * 0.1, x_m=x0 + v * fr * 0.1, y_m=0.0, z_m=0.0,
                             heading_rad=0.0, speed_mps=v + 0.01 * fr * k, accel_mps2=0.0, length_m=4.6,
                             width_m=1.8, lane="a_0", vclass="passenger"))
    table = pd.DataFrame(rows)
    batch = build_scenes(table, SceneConfig(stride_frames=10, max_agents=4))
    s = int(np.nonzero((batch.t0_frame == 30) & (batch.track_ids[:, 0] == "c0"))[0][0])
    at = table[table.frame == 30].sort_values("track_id")
    hist = np.zeros((4, 30, 5))
    for k, tid in enumerate(at.track_id):
        tr = table[(table.track_id == tid) & (table.frame <= 30) & (table.frame >= 1)]
        hist[k] = tr[["x_m", "y_m", "z_m", "heading_rad", "speed_mps"]].to_numpy()
    live = frame_leaders(hist, np.ones((4, 30), bool), at.length_m.to_numpy(), 0, 1, 2, 3, 4)
    for n, tid in enumerate(batch.track_ids[s][batch.agent_mask[s]]):
        np.testing.assert_allclose(batch.lead_feat[s, n], live[int(tid[1])], atol=1e-5)
    gap = (40 + 18 * 3.0) - (20 * 3.0) - 4.6  # c1 ahead of c0 at frame 30, bumper to bumper
    np.testing.assert_allclose(batch.lead_feat[s, 0, 1:5], [1.0, gap / 50, (18.3 - 20.0) / 10, 0.1 / 10], atol=1e-5)


def test_nan_states_never_reach_the_features():
    speed = SPEED.copy()
    speed[1] = np.nan  # the first car's leader has no speed
    heading = HEADING.copy()
    heading[2] = np.nan
    f = _features(speed_mps=speed, heading_rad=heading)
    assert np.isfinite(f).all()
    assert f[0, 1] == 1.0 and f[0, 3] == 0.0  # leader still found (its position is known); its speed term is 0


def test_a_frame_of_two_vehicles_has_one_leader_and_empty_slots():
    """Fewer vehicles than the three leader slots (a user's tiny scenario): the follower's first slot holds the
    leader (gap 20 - 4.5 = 15.5 m), the other slots are empty, and the leader has none."""
    import numpy as np

    from sumo_ai2.data.leaders import leader_features

    out = leader_features(np.zeros(2, int), np.array([0.0, 20.0]), np.zeros(2), np.zeros(2), np.zeros(2),
                          np.array([15.0, 10.0]), np.array([15.0, 10.0]), np.array([4.5, 4.5]))
    assert out.shape[0] == 2 and out[0, 1] == 1.0 and out[1, 1:].max() == 0.0
    assert out[0, 6:].max() == 0.0  # second and third slots empty
