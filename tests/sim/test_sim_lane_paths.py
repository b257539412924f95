"""Lane centrelines from a netconvert-built curved road, and host plans that follow them."""

from __future__ import annotations

import subprocess

import numpy as np
import pytest
from lxml import etree

from sumo_ai2.dynamics import plan_hosts
from sumo_ai2.sim.grade import GradeMap
from sumo_ai2.sim.lane_paths import LanePaths
from sumo_ai2.sim.network import netconvert_binary

RADIUS_M = 200.0


@pytest.fixture(scope="module")
def arc_net(tmp_path_factory):
    """Two 2-lane edges along a left-turning arc of radius 200 m (centre (0, 200)), 1.4 rad in all."""
    folder = tmp_path_factory.mktemp("arc")
    nodes, edges = etree.Element("nodes"), etree.Element("edges")
    angles = np.linspace(-np.pi / 2, -np.pi / 2 + 1.4, 37)
    pts = np.column_stack([RADIUS_M * np.cos(angles), RADIUS_M + RADIUS_M * np.sin(angles)])
    for i, k in enumerate((0, 18, 36)):
        etree.SubElement(nodes, "node", id=f"n{i}", x=f"{pts[k, 0]:.4f}", y=f"{pts[k, 1]:.4f}")
    for e, (a, b) in enumerate(((0, 18), (18, 36))):
        shape = " ".join(f"{x:.4f},{y:.4f}" for x, y in pts[a:b + 1])
        etree.SubElement(edges, "edge", id=f"arc{e}", attrib={"from": f"n{e}", "to": f"n{e + 1}"},
                         numLanes="2", speed="30", shape=shape)
    nod, edg, net = folder / "arc.nod.xml", folder / "arc.edg.xml", folder / "arc.net.xml"
    etree.ElementTree(nodes).write(str(nod))
    etree.ElementTree(edges).write(str(edg))
    subprocess.run([netconvert_binary(), "-n", str(nod), "-e", str(edg), "-o", str(net), "--no-turnarounds",
                    "true", "--no-warnings", "true"], check=True, capture_output=True)
    return net


def distance_to_polyline(points, line):
    """Distance of points (K, 2) to a densely resampled polyline (Q, 2)."""
    seg = np.diff(line, axis=0)
    fine = np.concatenate([line[:-1] + f * seg for f in np.linspace(0, 1, 200, endpoint=False)])
    return np.min(np.linalg.norm(points[:, None] - fine[None], axis=-1), axis=1)


def test_centreline_reference_of_the_arc(arc_net):
    gm = GradeMap(arc_net)
    lane = gm.net.getLane("arc0_0")
    shape = np.asarray([p[:2] for p in lane.getShape()])
    host = shape[3] + [0.0, 0.0]
    ref = LanePaths(gm).reference(["arc0_0", ""], np.stack([host, host]), [("arc1",), ()], length_m=300.0)
    assert ref.valid.tolist() == [True, False]
    assert abs(ref.offset_m[0]) < 0.05
    assert ref.has_left[0] and not ref.has_right[0] and ref.lane_width_m[0] == pytest.approx(3.2)
    whole = np.concatenate([shape, np.asarray([p[:2] for p in gm.net.getLane("arc1_0").getShape()])])
    # every sample within the path's length lies on lane 0's centreline, through the junction into arc1
    assert distance_to_polyline(ref.centre_xy[0, :200], whole).max() < 0.05
    np.testing.assert_allclose(np.linalg.norm(np.diff(ref.centre_xy[0, :200], axis=0), axis=1), 1.0, atol=0.01)


def test_a_wobbling_host_on_the_arc_keeps_to_the_centreline_for_7_s(arc_net):
    """Heading wobble of +-0.03 rad (yaw rate up to 0.09 rad/s) at 25 m/s: held-yaw plans leave the lane,
    the lane-following ones stay within 0.3 m of its centreline over the 5 s horizon and the 2 s extension."""
    gm = GradeMap(arc_net)
    shape = np.asarray([p[:2] for p in gm.net.getLane("arc0_0").getShape()])
    whole = np.concatenate([shape, np.asarray([p[:2] for p in gm.net.getLane("arc1_0").getShape()])])
    t = (np.arange(30) - 29) * 0.1
    s = 80.0 + 25.0 * t  # arc length of the history samples along lane 0
    seg = np.diff(whole, axis=0)
    arc = np.concatenate([[0.0], np.cumsum(np.linalg.norm(seg, axis=1))])
    j = np.searchsorted(arc, s) - 1
    xy = whole[j] + ((s - arc[j]) / np.linalg.norm(seg[j], axis=1))[:, None] * seg[j]
    tangent = np.arctan2(seg[j, 1], seg[j, 0])
    heading = tangent + 0.03 * np.sin(2 * np.pi * t / 2.1)
    hist = np.column_stack([xy, heading, np.full(30, 25.0)])[None]
    ref = LanePaths(gm).reference(["arc0_0"], hist[:, -1, :2], [("arc1",)])
    plans = plan_hosts(hist, 0.1, 70, ["last_step", "average", "last_step_held_yaw", "average_held_yaw"],
                       lane=ref)
    for b in (0, 1):
        assert distance_to_polyline(plans[0, b, :, :2], whole).max() < 0.3
    assert max(distance_to_polyline(plans[0, b, :, :2], whole).max() for b in (2, 3)) > 1.0


def _reference_by_numpy(xy, arc, first, point, ds_m, n_p):
    """Independent form of one vehicle's reference: the nearest foot on the first lane's segments, then
    samples by linear interpolation in arc length (the last segment extended past the end)."""
    a, seg = xy[:first - 1], np.diff(xy[:first], axis=0)
    u = np.clip(((point - a) * seg).sum(-1) / (seg**2).sum(-1), 0.0, 1.0)
    dist = np.linalg.norm(point - (a + u[:, None] * seg), axis=1)
    j = int(np.argmin(dist))
    station = arc[j] + u[j] * np.linalg.norm(seg[j])
    rel = point - a[j]
    offset = np.sign(seg[j, 0] * rel[1] - seg[j, 1] * rel[0]) * dist[j]
    s = station + np.arange(n_p) * ds_m
    out = np.column_stack([np.interp(s, arc, xy[:, 0]), np.interp(s, arc, xy[:, 1])])
    past = s > arc[-1]
    tail = (xy[-1] - xy[-2]) / (arc[-1] - arc[-2])
    out[past] = xy[-1] + (s[past] - arc[-1])[:, None] * tail
    return out, offset


def test_packed_references_equal_the_lane_by_lane_projection():
    """The one compiled pass over the packed store (sim/lane_paths._reference_into) against each vehicle
    projected and sampled on its own path by numpy, on the shipped urban network (junction internal lanes,
    bends): 300 vehicles on random lanes, some with the next edge of their route, points off the centreline,
    before a lane's start and past its end, and vehicles without a lane; asked twice (the store's reuse)."""
    from pathlib import Path
    gm = GradeMap(Path(__file__).resolve().parents[2] / "networks" / "urban" / "urban.net.xml")
    rng = np.random.default_rng(7)
    lanes = [ln for e in gm.net.getEdges() for ln in e.getLanes()]
    ids, points, aheads = [], [], []
    for lane in rng.choice(lanes, 300):
        out = [c.getTo().getID() for c in lane.getOutgoing()]
        ahead = (out[rng.integers(len(out))],) if out and rng.random() < 0.7 else ()
        shape = np.asarray([p[:2] for p in lane.getShape()])
        f = rng.uniform(-0.2, 1.2)
        i = int(np.clip(np.floor(f * (len(shape) - 1)), 0, len(shape) - 2))
        p = shape[i] + (f * (len(shape) - 1) - i) * (shape[i + 1] - shape[i]) + rng.normal(0.0, 1.5, 2)
        ids.append(lane.getID()), points.append(p), aheads.append(ahead)
    ids[::37] = [""] * len(ids[::37])
    paths = LanePaths(gm)
    for _ in range(2):
        ref = paths.reference(ids, np.asarray(points), aheads, length_m=150.0, ds_m=1.0)
        for k, (lane, p, ahead) in enumerate(zip(ids, points, aheads)):
            if lane == "":
                assert not ref.valid[k] and ref.offset_m[k] == 0.0
                np.testing.assert_array_equal(ref.centre_xy[k, :, 0], np.arange(151.0))
                continue
            xy, arc, first = paths.centreline(lane, ahead)
            want, off = _reference_by_numpy(xy, arc, first, p, 1.0, 151)
            np.testing.assert_allclose(ref.centre_xy[k], want, atol=1e-8)
            assert ref.offset_m[k] == pytest.approx(off, abs=1e-9)
            width, left, right = paths.lane_info(lane)
            assert (ref.lane_width_m[k], ref.has_left[k], ref.has_right[k]) == (width, left, right)
            assert ref.valid[k]
