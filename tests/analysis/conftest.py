"""A real run shared by the end-to-end tests of `sumo-ai2 run` and `sumo-ai2 analyze`."""

import pytest

from sumo_ai2.cli import main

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
