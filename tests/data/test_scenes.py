"""Scenes on a tiny synthetic table whose windows are worked out by hand.

Local road frame (then rotated by PHI and shifted by SHIFT into the world), t = frame * 0.1 s:
A: x = 10 t, y = 0, frames 0..99      B: x = 20 + 10 t, y = 0, frames 0..99
C: x = -5 + 8 t, y = 3.5, 0..99       D: x = 200 + 10 t, y = 0, 0..99 (never within 40 m)
E: x = 30 + 10 t, y = -3.5, frames 20..60 (partial history and future)
Host A at t0 = 30 (t = 3 s): C at (-11, 3.5) (11.54 m), B at (20, 0) (20 m), E at (30, -3.5) (30.2 m).
"""

import numpy as np
import pandas as pd

from sumo_ai2.data.scenes import SceneBatch, SceneConfig, build_scenes, scored_mask
from sumo_ai2.data.schema import finalize

PHI = 0.5
SHIFT = np.array([1000.0, -200.0])
TRACKS = {  # id: (first frame, last frame, x0, vx, y, length)
    "A": (0, 99, 0.0, 10.0, 0.0, 4.0),
    "B": (0, 99, 20.0, 10.0, 0.0, 5.0),
    "C": (0, 99, -5.0, 8.0, 3.5, 6.0),
    "D": (0, 99, 200.0, 10.0, 0.0, 7.0),
    "E": (20, 60, 30.0, 10.0, -3.5, 8.0),
}


def world(xy_local):
    c, s = np.cos(PHI), np.sin(PHI)
    return SHIFT + np.asarray(xy_local) @ np.array([[c, s], [-s, c]])


def make_table(drop=()):
    rows = []
    for tid, (f0, f1, x0, vx, y, length) in TRACKS.items():
        frames = np.array([f for f in range(f0, f1 + 1) if (tid, f) not in drop])
        t = frames * 0.1
        xy = world(np.stack([x0 + vx * t, np.full_like(t, y)], -1))
        rows.append(pd.DataFrame({
            "track_id": tid, "frame": frames, "t_s": t, "x_m": xy[:, 0], "y_m": xy[:, 1], "z_m": 0.0,
            "heading_rad": PHI, "speed_mps": vx, "accel_mps2": 0.0, "length_m": length, "width_m": 2.0,
            "lane": "1", "vclass": "car",
        }))
    return finalize(pd.concat(rows))


def scene(batch, host, t0):
    (i,) = np.flatnonzero((batch.track_ids[:, 0] == host) & (batch.t0_frame == t0))
    return i


def test_scene_count_by_hand():
    # hosts need frames t0-29 .. t0+50 and t0 % 5 == 0: A-D give t0 = 30, 35, 40, 45; E none
    batch = build_scenes(make_table(), SceneConfig())
    assert len(batch) == 16
    assert sorted(set(batch.track_ids[:, 0])) == ["A", "B", "C", "D"]
    np.testing.assert_array_equal(np.unique(batch.t0_frame), [30, 35, 40, 45])
    assert len(build_scenes(make_table(), SceneConfig(stride_frames=1))) == 4 * 21
    # without the full-window requirement every present row on the stride is a host: 4 * 20 + E's 9
    assert len(build_scenes(make_table(), SceneConfig(require_full_host=False))) == 89


def test_neighbours_nearest_first_in_host_frame():
    batch = build_scenes(make_table(), SceneConfig())
    i = scene(batch, "A", 30)
    assert batch.track_ids[i].tolist() == ["A", "C", "B", "E", "", "", "", "", ""]
    np.testing.assert_array_equal(batch.agent_mask[i], [1, 1, 1, 1, 0, 0, 0, 0, 0])
    np.testing.assert_allclose(batch.hist_xy[i, :4, -1], [[0, 0], [-11, 3.5], [20, 0], [30, -3.5]], atol=1e-4)
    k = np.arange(1, 51)
    np.testing.assert_allclose(batch.fut_xy[i, 0, :, 0], k * 1.0, atol=1e-4)  # host: 10 m/s
    np.testing.assert_allclose(batch.fut_xy[i, 1, :, 0], -11 + 0.8 * k, atol=1e-4)  # C: 8 m/s, fixed origin
    # history is relative to the host at t0: C at frame f is at -5 + 0.8 f - 30; step j is frame j + 1
    np.testing.assert_allclose(batch.hist_xy[i, 1, :, 0], -35 + 0.8 * np.arange(1, 31), atol=1e-4)
    np.testing.assert_allclose(batch.agent_heading_rad[i, :4], 0.0, atol=1e-6)
    np.testing.assert_allclose(batch.agent_speed_mps[i, :4, -1], [10, 8, 10, 10])
    np.testing.assert_allclose(batch.size_m[i, :4], [[4, 2], [6, 2], [5, 2], [8, 2]])
    assert np.all(batch.hist_xy[i, 4:] == 0) and not batch.hist_valid[i, 4:].any()
    # host state and future views
    np.testing.assert_allclose(batch.host_hist_state[i, -1], [0, 0, 0, 10], atol=1e-6)
    np.testing.assert_array_equal(batch.host_fut_xy, batch.fut_xy[:, 0])


def test_partial_agent_masks_and_scoring():
    batch = build_scenes(make_table(), SceneConfig())
    i = scene(batch, "A", 30)
    # E exists from frame 20: history frames 1..30 -> last 11 steps valid; future 31..80 -> first 30 valid
    np.testing.assert_array_equal(batch.hist_valid[i, 3], np.arange(30) >= 19)
    np.testing.assert_array_equal(batch.fut_valid[i, 3], np.arange(50) < 30)
    assert np.all(batch.fut_xy[i, 3, 30:] == 0)
    np.testing.assert_array_equal(scored_mask(batch)[i], [0, 1, 1, 0, 0, 0, 0, 0, 0])


def test_back_to_world_frame():
    table = make_table()
    batch = build_scenes(table, SceneConfig())
    c, s = np.cos(batch.origin_heading_rad), np.sin(batch.origin_heading_rad)
    rot = np.stack([np.stack([c, -s], -1), np.stack([s, c], -1)], -2)  # (S, 2, 2)
    world_fut = batch.origin_xy[:, None, None] + np.einsum("sij,snfj->snfi", rot, batch.fut_xy.astype(float))
    lookup = table.set_index(["track_id", "frame"])[["x_m", "y_m"]]
    for i in (0, 7, 15):
        for n in np.flatnonzero(batch.agent_mask[i]):
            for step in (0, 29):
                if batch.fut_valid[i, n, step]:
                    want = lookup.loc[(batch.track_ids[i, n], batch.t0_frame[i] + step + 1)].to_numpy()
                    np.testing.assert_allclose(world_fut[i, n, step], want, atol=1e-3)
    np.testing.assert_allclose(batch.origin_heading_rad, PHI)


def test_radius_and_max_agents_limit_slots():
    b = build_scenes(make_table(), SceneConfig(max_agents=3))
    assert b.track_ids[scene(b, "A", 30)].tolist() == ["A", "C", "B"]
    b = build_scenes(make_table(), SceneConfig(radius_m=15.0))
    assert b.track_ids[scene(b, "A", 30)].tolist()[:3] == ["A", "C", ""]


def test_host_and_target_ids():
    b = build_scenes(make_table(), SceneConfig(), host_ids=["A"], target_ids=["A", "B"])
    assert len(b) == 4 and set(b.track_ids[:, 0]) == {"A"}
    i = scene(b, "A", 30)
    assert not b.fut_valid[i, 1].any() and b.hist_valid[i, 1].all()  # C is context only
    np.testing.assert_array_equal(scored_mask(b)[i], [0, 0, 1, 0, 0, 0, 0, 0, 0])


def test_gap_in_a_track():
    b = build_scenes(make_table(drop={("B", 25)}), SceneConfig())
    assert len(b) == 12  # every B-hosted window contains frame 25
    i = scene(b, "A", 30)
    assert b.track_ids[i, 2] == "B"
    np.testing.assert_array_equal(b.hist_valid[i, 2], np.arange(30) != 24)  # frame 25 = step 24
    # B at frame f is at 20 + f - 30 relative to A at t0: frames 26..30 -> 16..20
    np.testing.assert_allclose(b.hist_xy[i, 2, 25:], [[16, 0], [17, 0], [18, 0], [19, 0], [20, 0]], atol=1e-4)
    np.testing.assert_allclose(b.hist_xy[i, 2, 23], [14, 0], atol=1e-4)  # frame 24, before the gap


def test_take_and_concat(tmp_path):
    batch = build_scenes(make_table(), SceneConfig())
    part = batch.take(batch.track_ids[:, 0] == "A")
    assert len(part) == 4 and len(batch.take(slice(2, 5))) == 3
    both = SceneBatch.concat([part, batch.take([0, 1])])
    assert len(both) == 6
    np.testing.assert_array_equal(both.track_ids[:4], part.track_ids)
    np.testing.assert_array_equal(both.hist_xy[4:], batch.take([0, 1]).hist_xy)


def test_empty_table_gives_empty_batch():
    b = build_scenes(make_table().iloc[:0], SceneConfig())
    assert len(b) == 0 and b.hist_xy.shape == (0, 9, 30, 2)


def test_row_order_does_not_matter():
    table = make_table()
    shuffled = table.sample(frac=1.0, random_state=0)
    a, b = build_scenes(table, SceneConfig()), build_scenes(shuffled, SceneConfig())
    np.testing.assert_array_equal(a.track_ids, b.track_ids)
    np.testing.assert_array_equal(a.fut_xy, b.fut_xy)
