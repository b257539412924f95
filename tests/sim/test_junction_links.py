"""Junction foe relations from a netconvert-built priority cross junction (sim/junction_links.py)."""

from __future__ import annotations

import subprocess

import sumolib

from sumo_ai2.sim._libsumo import sumo_binary
from sumo_ai2.sim.junction_links import JunctionLinks


def _cross(folder, node_type="priority"):
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "n.nod.xml").write_text(
        f'<nodes><node id="c" x="0" y="0" type="{node_type}"/><node id="w" x="-200" y="0"/>'
        '<node id="e" x="200" y="0"/><node id="s" x="0" y="-200"/><node id="n" x="0" y="200"/></nodes>')
    arms = "".join(f'<edge id="{a}{b}" from="{a}" to="{b}" numLanes="1" speed="13.89" priority="{p}"/>'
                   for a, b, p in [("w", "c", 2), ("c", "e", 2), ("e", "c", 2), ("c", "w", 2),
                                   ("s", "c", 1), ("c", "n", 1), ("n", "c", 1), ("c", "s", 1)])
    (folder / "n.edg.xml").write_text(f"<edges>{arms}</edges>")
    net = folder / "n.net.xml"
    subprocess.run([str(sumo_binary("netconvert")), "-n", str(folder / "n.nod.xml"), "-e",
                    str(folder / "n.edg.xml"), "-o", str(net), "--no-warnings", "--no-turnarounds"], check=True,
                   capture_output=True)
    return sumolib.net.readNet(str(net), withInternal=True)


def test_only_conflicting_movements_meet(tmp_path):
    links = JunctionLinks(_cross(tmp_path / "x"))
    assert links.active
    west_straight = links.link("wc_0", ["ce"])
    east_straight = links.link("ec_0", ["cw"])
    east_left = links.link("ec_0", ["cs"])  # left turn from the east arm (driving on the right)
    south_straight = links.link("sc_0", ["cn"])
    west_right = links.link("wc_0", ["cs"])
    east_right = links.link("ec_0", ["cn"])
    assert None not in (west_straight, east_straight, east_left, south_straight, west_right, east_right)
    assert not links.can_meet(west_straight, east_straight)  # oncoming straight movements never cross
    assert not links.can_meet(west_right, east_right)  # two right turns from opposite arms
    assert links.can_meet(west_straight, east_left)  # a left turn crosses the oncoming straight movement
    assert links.can_meet(west_straight, south_straight)  # the cross street
    assert links.can_meet(west_straight, west_right)  # the same approach lane: a follower, not a foe
    assert links.can_meet(east_left, west_right)  # both end on the southern exit lane
    assert links.can_meet(west_straight, None) and links.can_meet(None, None)  # unknown: nothing dropped


def test_a_vehicle_inside_the_junction_keeps_its_link(tmp_path):
    net = _cross(tmp_path / "x")
    links = JunctionLinks(net)
    conn = [c for c in net.getLane("wc_0").getOutgoing() if c.getTo().getID() == "ce"][0]
    assert links.link(conn.getViaLaneID(), []) == links.link("wc_0", ["ce"])


def test_a_junction_without_foes_filters_nothing(tmp_path):
    from sumo_ai2.paths import repo_root

    net = sumolib.net.readNet(str(repo_root() / "networks" / "highway" / "highway.net.xml"), withInternal=True)
    assert not JunctionLinks(net).active  # its merges and diverges have no foe relations: the highway is as it was
