"""SUMO's collision count of a scenario run with other vehicle types (real sumo, a committed test track)."""

from pathlib import Path

import pytest

from sumo_ai2.sim.collision_check import network_collisions

ROOT = Path(__file__).resolve().parents[2]
NET = ROOT / "networks" / "calibration" / "calibration.net.xml"
VTYPES = b'<additional><vType id="t" length="5" minGap="2.5" sigma="0"/></additional>'


def _scenario(tmp_path, second_pos: float) -> Path:
    (tmp_path / "r.rou.xml").write_text(
        '<routes><route id="r" edges="track0"/>'
        '<vehicle id="a" type="t" route="r" depart="0" departPos="100" departSpeed="10" insertionChecks="none"/>'
        f'<vehicle id="b" type="t" route="r" depart="0" departPos="{second_pos}" departSpeed="10" '
        'insertionChecks="none"/></routes>')
    cfg = tmp_path / "s.sumocfg"
    cfg.write_text(f'<configuration><input><net-file value="{NET}"/><route-files value="r.rou.xml"/>'
                   '<additional-files value="missing.add.xml"/></input>'
                   '<processing><collision.action value="warn"/></processing></configuration>')
    return cfg


def test_two_cars_inserted_into_each_other_are_one_colliding_pair(tmp_path):
    got = network_collisions(_scenario(tmp_path, 102.0), VTYPES, end_s=3, seed=1)
    assert got["colliding_pairs"] == 1 and got["collisions"] >= 1 and got["first_s"] == pytest.approx(0.0, abs=0.11)


def test_cars_far_apart_do_not_collide_and_the_config_s_types_are_replaced(tmp_path):
    # the configuration names a file that does not exist: the given types replace it, so the run works
    got = network_collisions(_scenario(tmp_path, 300.0), VTYPES, end_s=3, seed=1)
    assert got == {"sumocfg": str(tmp_path / "s.sumocfg"), "end_s": 3, "seed": 1, "collisions": 0,
                   "colliding_pairs": 0, "first_s": None}


def test_a_failing_sumo_run_names_its_configuration(tmp_path):
    with pytest.raises(RuntimeError, match="s.sumocfg"):
        network_collisions(_scenario(tmp_path, 300.0), b"<additional><vType/></additional>", end_s=3, seed=1)
