"""Candidate pairs from the road network: the shipped highway's carriageways, and reach along a chain."""

import subprocess

import pytest
import sumolib

from sumo_ai2.paths import repo_root
from sumo_ai2.sim._libsumo import sumo_binary
from sumo_ai2.sim.candidates import EdgeRelations


@pytest.fixture(scope="module")
def highway():
    net = sumolib.net.readNet(str(repo_root() / "networks/highway/highway.net.xml"), withInternal=True)
    return EdgeRelations(net, reach_m=250.0)


@pytest.mark.parametrize("a,b,related", [
    ("eb_in", "wb_in", False),  # the opposite carriageway of the divided freeway
    ("eb_weave", "wb_weave", False),
    ("eb_in", "loc_nb", False),  # the local road (on the overpass) is not connected to the freeway
    ("eb_in", "eb_in", True),
    ("eb_in", "eb_on", True), ("eb_on", "eb_in", True),  # the on-ramp merge
    ("eb_in", ":eb_merge_0", True),  # the merge junction's internal edge
    ("eb_weave", "eb_off", True),  # the diverge
    ("loc_nb", "loc_sb", True),  # a two-way road: both directions share its junctions
    ("eb_in", "", True),  # a parked vehicle (no edge) is everyone's candidate
])
def test_highway_relations(highway, a, b, related):
    assert highway.related(a, b) is related


def chain(tmp_path, length_m):
    """Three edges in a row, each ``length_m`` long: A -> B -> C."""
    (tmp_path / "n.nod.xml").write_text("<nodes>" + "".join(
        f'<node id="n{k}" x="{k * length_m}" y="0"/>' for k in range(4)) + "</nodes>")
    (tmp_path / "n.edg.xml").write_text("<edges>" + "".join(
        f'<edge id="{e}" from="n{k}" to="n{k + 1}" numLanes="1" speed="30"/>' for k, e in enumerate("ABC"))
        + "</edges>")
    out = tmp_path / "n.net.xml"
    subprocess.run([str(sumo_binary("netconvert")), "-n", str(tmp_path / "n.nod.xml"), "-e",
                    str(tmp_path / "n.edg.xml"), "-o", str(out), "--no-warnings", "--no-internal-links"],
                   check=True, capture_output=True)
    return sumolib.net.readNet(str(out), withInternal=True)


@pytest.mark.parametrize("length,related", [(200.0, True), (300.0, False)])
def test_reach_along_a_chain(tmp_path, length, related):
    """A's downstream node n1 is one edge B (``length``) from C's upstream node n2: related iff <= 250 m."""
    rel = EdgeRelations(chain(tmp_path, length), reach_m=250.0)
    assert rel.related("A", "C") is related and rel.related("C", "A") is related
    assert rel.related("A", "B") and rel.related("B", "C")
