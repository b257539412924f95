"""What the end-to-end tests share: a real run of `sumo-ai2 run` (for `analyze` too), and netconvert-built cross
junctions."""

import subprocess

import pytest

from sumo_ai2.cli import main
from sumo_ai2.sim._libsumo import sumo_binary

#: The settings of the shared incident run (hosts on the incident's edge, TTC* = 4 s), for a rerun offline.
INCIDENT_SETTINGS = ("--set", "hosts.edges=['eb_in']", "--set", "ttc_threshold_s=4")
INCIDENT_WARMUP_S = 240.0


@pytest.fixture(scope="session")
def incident_settings():
    """(the ``--set`` arguments of the shared incident run, its warm-up [s])."""
    return INCIDENT_SETTINGS, INCIDENT_WARMUP_S


@pytest.fixture(scope="session")
def incident_run(tmp_path_factory):
    """The incident scenario from shortly before the stopped car is reached, hosts on its edge, with SUMO's SSM
    device alongside, SUMO's fcd-output of the run (``fcd.xml.gz``) and our SSAM file (``trajectories.trj``).

    TTC* = 4 s (here and for SUMO's device) so that following encounters are sampled at several analysis
    steps before drivers swerve round the stopped car (their constant-velocity TTC then turns infinite).
    """
    out = tmp_path_factory.mktemp("incident") / "run"
    rc = main(["run", "--no-progress", "--scenario", "incident", "--out", str(out), "--duration", "25",
               "--compare-sumo-ssm", "--fcd", "--trj", "--set", f"warmup_s={INCIDENT_WARMUP_S}", *INCIDENT_SETTINGS])
    assert rc == 0
    return out


@pytest.fixture(scope="session")
def offline(incident_run, incident_settings, tmp_path_factory):
    """`sumo-ai2 analyze` of the shared incident run's fcd-output from its warm-up's end, in one piece."""
    settings, warmup_s = incident_settings
    out = tmp_path_factory.mktemp("offline") / "run"
    rc = main(["analyze", str(incident_run / "fcd.xml.gz"), "--scenario", "incident", "--begin", str(warmup_s),
               "--out", str(out), "--no-progress", *settings])
    assert rc == 0
    return out


ALL_ARMS = ("wc", "ce", "sc", "cn", "ec", "cw", "nc", "cs")


def build_cross(folder, node_type: str, vehicles_xml: str, minor_priority: int | None = None, arm_m: float = 200.0,
                edges=ALL_ARMS):
    """A four-arm junction of ``node_type`` (netconvert's: traffic_light, priority, unregulated, ...) at (0, 0),
    one lane per direction on ``edges`` (of :data:`ALL_ARMS`), ``arm_m`` arms at 50 km/h (west-east the major
    road, priority 2, when ``minor_priority`` is given), the routes ``we`` and ``sn`` (and ``ew``, ``ns`` when
    their edges exist) and the vehicles ``vehicles_xml``; returns the .sumocfg."""
    folder.mkdir(parents=True, exist_ok=True)
    a = arm_m
    (folder / "n.nod.xml").write_text(
        f'<nodes><node id="c" x="0" y="0" type="{node_type}"/><node id="w" x="-{a}" y="0"/>'
        f'<node id="e" x="{a}" y="0"/><node id="s" x="0" y="-{a}"/><node id="n" x="0" y="{a}"/></nodes>')
    prio = {"w": 2, "e": 2, "s": minor_priority, "n": minor_priority}
    def attr(x, y):
        return "" if minor_priority is None else f' priority="{prio[x if x != "c" else y]}"'

    arms = "".join(
        f'<edge id="{x}{y}" from="{x}" to="{y}" numLanes="1" speed="13.89"{attr(x, y)}/>'
        for x, y in edges)
    (folder / "n.edg.xml").write_text(f"<edges>{arms}</edges>")
    subprocess.run([str(sumo_binary("netconvert")), "-n", str(folder / "n.nod.xml"), "-e", str(folder / "n.edg.xml"),
                    "-o", str(folder / "n.net.xml"), "--no-warnings", "--no-turnarounds"], check=True,
                   capture_output=True)
    routes = "".join(f'<route id="{x}{y}" edges="{x}c c{y}"/>' for x, y in [("w", "e"), ("e", "w"), ("s", "n"),
                                                                            ("n", "s")] if {f"{x}c", f"c{y}"} <= set(edges))
    (folder / "r.rou.xml").write_text(f"<routes>{routes}{vehicles_xml}</routes>")
    cfg = folder / "cross.sumocfg"
    cfg.write_text('<configuration><input><net-file value="n.net.xml"/><route-files value="r.rou.xml"/></input>'
                   "</configuration>")
    return cfg


@pytest.fixture(scope="session")
def cross_junction():
    """:func:`build_cross`."""
    return build_cross
