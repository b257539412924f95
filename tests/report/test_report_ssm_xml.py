"""ssm.xml read by the code one uses for SUMO's own SSM output gives the same fields.

A real SUMO SSM file is produced here: a one-lane 1 km road, a follower 40 m behind a leader that brakes hard
(4 s into the run), SSM device on both vehicles. Its conflicts are turned into our records, written by our
writer and read back with ``sumolib.xml.parse`` and ``sumolib.xml.parse_fast_nested``.
"""

from __future__ import annotations

import math
import os
import subprocess

import numpy as np
import pytest
import sumolib

from sumo_ai2.records.schema import ConflictEvent, MeasurePoint
from sumo_ai2.report.ssm_xml import SsmXmlWriter

libsumo = pytest.importorskip("libsumo")
sumo = pytest.importorskip("sumo")

MEASURES = ("minTTC", "maxDRAC", "PET")
FIELDS = ("time", "position", "type", "value", "speed")
ROUTES = """<routes>
  <vType id="lead" accel="2.6" decel="4.5" emergencyDecel="9" sigma="0" length="5" maxSpeed="30"/>
  <vType id="fol" accel="2.6" decel="4.5" sigma="0" tau="0.6" length="5" maxSpeed="30"/>
  <vehicle id="leader" type="lead" depart="0" departSpeed="20" departPos="40"><route edges="ab"/></vehicle>
  <vehicle id="follower" type="fol" depart="0" departSpeed="20" departPos="0"><route edges="ab"/></vehicle>
</routes>"""


@pytest.fixture(scope="module")
def sumo_ssm(tmp_path_factory) -> tuple[str, float, float]:
    """Run SUMO; return (ssm file, minimum TTC computed from the trajectories, time of that minimum)."""
    d = tmp_path_factory.mktemp("sumo_ssm")
    (d / "n.nod.xml").write_text('<nodes><node id="a" x="0" y="0"/><node id="b" x="1000" y="0"/></nodes>')
    (d / "n.edg.xml").write_text('<edges><edge id="ab" from="a" to="b" numLanes="1" speed="30"/></edges>')
    (d / "r.rou.xml").write_text(ROUTES)
    binary = os.path.join(sumo.SUMO_HOME, "bin")
    subprocess.run([os.path.join(binary, "netconvert"), "-n", str(d / "n.nod.xml"), "-e", str(d / "n.edg.xml"),
                    "-o", str(d / "n.net.xml"), "--no-warnings"], check=True, capture_output=True)
    out = str(d / "ssm.xml")
    libsumo.start([os.path.join(binary, "sumo"), "-n", str(d / "n.net.xml"), "-r", str(d / "r.rou.xml"),
                   "--step-length", "0.1", "--no-step-log", "--end", "30", "--device.ssm.probability", "1",
                   "--device.ssm.file", out, "--device.ssm.measures", "TTC DRAC PET",
                   "--device.ssm.thresholds", "3.0 3.0 2.0", "--device.ssm.range", "50"])
    ttc = []
    try:
        for step in range(300):
            libsumo.simulationStep()
            ids = libsumo.vehicle.getIDList()
            if step == 20:
                libsumo.vehicle.setDecel("leader", 8.0)
                libsumo.vehicle.slowDown("leader", 2.0, 2.0)
            if len(ids) == 2:
                gap = libsumo.vehicle.getLanePosition("leader") - 5.0 - libsumo.vehicle.getLanePosition("follower")
                dv = libsumo.vehicle.getSpeed("follower") - libsumo.vehicle.getSpeed("leader")
                ttc.append((gap / dv if dv > 0 else math.inf, libsumo.simulation.getTime()))
    finally:
        libsumo.close()
    best = min(ttc)
    return out, best[0], best[1]


def read_like_sumo(path: str) -> list[dict[str, object]]:
    """What a script for SUMO's SSM file does: begin/end/ego/foe and the three measures' attributes."""
    rows = []
    for c in sumolib.xml.parse(path, "conflict"):
        row = {"begin": float(c.begin), "end": float(c.end), "ego": c.ego, "foe": c.foe}
        for m in MEASURES:
            el = c[m][0]
            row[m] = {f: getattr(el, f) for f in FIELDS}
        rows.append(row)
    return rows


def _num(s: str) -> float | None:
    return None if s == "NA" else float(s)


def to_event(row: dict[str, object]) -> ConflictEvent:
    """Our record holding the same values as one of SUMO's conflicts."""
    points = {}
    for m in MEASURES:
        a = row[m]
        xy = [None, None, None] if a["position"] == "NA" else [float(v) for v in a["position"].split(",")] + [None]
        points[m] = MeasurePoint(_num(a["time"]), xy[0], xy[1], xy[2],
                                 None if a["type"] == "NA" else int(a["type"]), _num(a["value"]), _num(a["speed"]))
    return ConflictEvent(begin_s=row["begin"], end_s=row["end"], ego=row["ego"], foe=row["foe"],
                         min_ttc=points["minTTC"], max_drac=points["maxDRAC"], pet=points["PET"],
                         conflict_angle_deg=0.0, edge="ab", lane="ab_0", lane_pos_m=100.0,
                         min_hfttc_s={"average": 2.5}, max_p_conflict=0.7)


def test_sumo_file_holds_the_closed_form_ttc(sumo_ssm):
    path, ttc_min, t_min = sumo_ssm
    rows = read_like_sumo(path)
    follower = [r for r in rows if r["ego"] == "follower"]
    assert len(follower) == 1
    assert float(follower[0]["minTTC"]["value"]) == pytest.approx(ttc_min, abs=0.006)
    # SUMO stamps the measure with the time at the start of the step that produced it (one step earlier)
    assert float(follower[0]["minTTC"]["time"]) == pytest.approx(t_min - 0.1, abs=1e-6)
    assert follower[0]["PET"]["value"] == "NA"


def test_our_file_reads_like_sumos(sumo_ssm, tmp_path):
    path, _, _ = sumo_ssm
    theirs = read_like_sumo(path)
    assert len(theirs) == 2  # ego and foe view
    ours_path = tmp_path / "ssm.xml"
    with SsmXmlWriter(ours_path) as w:
        for row in theirs:
            w.write(to_event(row))
    assert read_like_sumo(str(ours_path)) == theirs
    nested = ["begin", "end", "ego", "foe"]
    fast_theirs = list(sumolib.xml.parse_fast_nested(path, "conflict", nested, "minTTC", list(FIELDS)))
    fast_ours = list(sumolib.xml.parse_fast_nested(str(ours_path), "conflict", nested, "minTTC", list(FIELDS)))
    assert fast_ours == fast_theirs
    assert list(sumolib.xml.parse_fast(str(ours_path), "conflict", nested)) == \
        list(sumolib.xml.parse_fast(path, "conflict", nested))


def test_our_additions(tmp_path, events):
    path = tmp_path / "ssm.xml"
    with SsmXmlWriter(path) as w:
        for e in events:
            w.write(e)
        assert not path.exists()  # only the temporary file exists until close
    assert w.count == len(events)
    parsed = list(sumolib.xml.parse(str(path), "conflict"))
    assert [c.conflictType for c in parsed] == ["rear-end"] * 5 + ["lane-change", "crossing"]
    first = parsed[0]
    assert (first.edge, first.lane) == ("E0", "E0_0")
    assert first.minTTC[0].position == "100.00,-1.60,4.00"
    assert float(first.minTTC[0].value) == pytest.approx(0.4, abs=0.005)
    dist = first.hfttc[0]
    p = np.array([float(m.probability) for m in dist.mode])
    v = np.array([float(m.value) for m in dist.mode])
    assert float(dist.pConflict) == pytest.approx(p[np.isfinite(v)].sum(), abs=1e-3)
    assert [m.value for m in dist.mode][-1] == "INF" and dist.mode[-1].ittc == "0.000"
    crossing = parsed[-1]
    assert crossing.minTTC[0].position == "400.00,-3.20"  # no z given: 2-D like SUMO on a flat net
    assert float(crossing.PET[0].value) == pytest.approx(0.9)
    assert crossing.maxDRAC[0].value == "NA"


def test_gz_path_writes_the_same_xml_compressed(tmp_path, events):
    import gzip
    import zlib

    plain, packed = tmp_path / "ssm.xml", tmp_path / "ssm.xml.gz"
    with SsmXmlWriter(plain) as w:
        for e in events:
            w.write(e)
    with SsmXmlWriter(packed) as w:
        for k, e in enumerate(events):
            w.write(e)
            if k == 2:  # mid-run, the temporary file decompresses up to the last conflict (a killed run)
                tmp = next(tmp_path.glob(".ssm.xml.gz.*.tmp"))
                so_far = zlib.decompressobj(wbits=31).decompress(tmp.read_bytes()).decode()
                assert so_far.count("<conflict ") == 3 and so_far.rstrip().endswith("</conflict>")
    text = gzip.decompress(packed.read_bytes())
    assert text == plain.read_bytes()
    assert len(list(sumolib.xml.parse(str(packed), "conflict"))) == len(events)  # sumolib reads .gz too
    again = tmp_path / "again.xml.gz"
    with SsmXmlWriter(again) as w:
        for e in events:
            w.write(e)
    assert gzip.decompress(again.read_bytes()) == text
    assert again.read_bytes()[4:8] == b"\0\0\0\0"  # mtime 0 in the header: reruns give the same bytes
