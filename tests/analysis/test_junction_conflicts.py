"""Crossing conflicts at netconvert-built cross junctions (issue 22 item 2): two cars that both enter on
conflicting links give one conflict with the closed-form PET; a car SUMO makes yield is not on a collision
course. (The red-light queue: tests/analysis/test_domain.py.)"""

import json

import pandas as pd
import pytest
import sumolib

from sumo_ai2.cli import main

V = 13.89  # both cars at the arms' speed limit all the way (speedFactor 1, sigma 0, departSpeed max)
L = 5.0
CAR = f'<vType id="car" sigma="0" speedFactor="1" speedDev="0" length="{L}"/>'
DEPART_POS = 20.0


def _run(cfg, out, *sets):
    assert main(["run", "--no-progress", "--scenario", str(cfg), "--duration", "25", "--out", str(out),
                 "--set", "warmup_s=0", "--set", "hosts.share=1", *[a for s in sets for a in ("--set", s)]]) == 0
    return pd.read_parquet(out / "conflicts.parquet"), json.loads((out / "summary.json").read_text())


@pytest.mark.parametrize("depart_b", [1.6, 2.4])
def test_two_cars_entering_an_unregulated_junction_give_one_crossing_conflict_with_the_closed_form_pet(
        tmp_path, cross_junction, depart_b):
    """Car a drives west -> east from t = 0, car b south -> north from ``depart_b``, both straight at V through a
    junction without right of way (netconvert ``unregulated``: SUMO lets both go). In the time labels of SUMO's
    outputs a vehicle is at ``departPos`` (its front) at its depart time, so a's front is at
    ``x0 + DEPART_POS + V t``. The centre paths cross at P = (x of b's lane, y of a's lane); PET = b's front
    reaching P minus a's rear leaving it = (depart_b + (P_y - y0 - DEPART_POS) / V) - (P_x - x0 - DEPART_POS + L) / V."""
    cars = (CAR + f'<vehicle id="a" type="car" route="we" depart="0" departPos="{DEPART_POS}" departSpeed="max"/>'
            f'<vehicle id="b" type="car" route="sn" depart="{depart_b}" departPos="{DEPART_POS}" departSpeed="max"/>')
    cfg = cross_junction(tmp_path / "x", "unregulated", cars)
    net = sumolib.net.readNet(str(tmp_path / "x" / "n.net.xml"))
    (x0, ya), _ = net.getLane("wc_0").getShape()
    (xb, y0), _ = net.getLane("sc_0").getShape()
    pet = (depart_b + (ya - y0 - DEPART_POS) / V) - (xb - x0 - DEPART_POS + L) / V
    assert 0.5 < pet < 2.0  # a near miss under SUMO's and SSAM's PET threshold, not a collision
    c, _ = _run(cfg, tmp_path / "run")
    crossing = c[c["ConflictType"] == "crossing"]
    assert len(crossing) == 1 and {crossing["ego"].iloc[0], crossing["foe"].iloc[0]} == {"a", "b"}
    assert crossing["PET"].iloc[0] == pytest.approx(pet, abs=0.02)
    # the moment of the measure: b's centre passing P
    assert crossing["tPET"].iloc[0] == pytest.approx(depart_b + (ya - y0 - DEPART_POS + L / 2) / V, abs=0.051)


def test_a_car_that_must_yield_is_not_on_a_collision_course(tmp_path, cross_junction):
    """A priority junction: a on the major road, b on the minor one, timed to arrive together. SUMO's junction
    model makes b brake and go after a (the minor link is not open for b). With the stop-line rule (default) b is
    planned and predicted to stop at its line while it must yield, so the HF-TTC finds no collision course (the
    measured PET of b going behind a is still a classic near miss); without it, b's plans run into a."""
    cars = (CAR + '<vehicle id="a" type="car" route="we" depart="0" departSpeed="max"/>'
            '<vehicle id="b" type="car" route="sn" depart="0.5" departSpeed="max"/>')
    cfg = cross_junction(tmp_path / "x", "priority", cars, minor_priority=1)
    runs = {rule: _run(cfg, tmp_path / f"run-{rule}", f"signals={rule}") for rule in ("true", "false")}
    for rule, (c, summary) in runs.items():
        pair = c[(c["ConflictType"] == "crossing") & c["ego"].isin(["a", "b"]) & c["foe"].isin(["a", "b"])]
        assert len(pair) == 1
        assert pair["PET"].iloc[0] < 2.0  # b passes behind a: the same measured near miss either way
        held = summary["extra"]["held_to_yield"]
        if rule == "true":
            assert held > 0 and pair["criterion"].iloc[0] == "classic" and pair["max_p_conflict"].iloc[0] == 0
        else:
            assert held == 0 and pair["criterion"].iloc[0] in ("hfttc", "both") and pair["max_p_conflict"].iloc[0] > 0.5


def test_persons_are_not_analysed_and_the_run_says_so(tmp_path, cross_junction):
    """Two pedestrians walk along the west-east road while two cars drive it: the persons are SUMO's (they are
    in its network) but no person is a host or an ambient vehicle, and the summary and the report say so."""
    both = "".join(f'<vehicle id="c{k}" type="car" route="we" depart="{k}"/>'  # sorted by depart, as SUMO reads
                   f'<person id="p{k}" depart="{k + 0.5}"><walk edges="wc ce"/></person>' for k in range(2))
    cfg = cross_junction(tmp_path / "x", "priority", CAR + both, minor_priority=1)
    c, summary = _run(cfg, tmp_path / "run")
    persons = summary["extra"]["persons"]
    assert persons["max_in_network"] == 2 and "not analysed" in persons["note"]
    h = pd.read_parquet(tmp_path / "run" / "hfttc.parquet")
    assert len(h) and not (set(h["host"]) | set(h["ambient"])) & {"p0", "p1"}
    assert not (set(c["ego"]) | set(c["foe"])) & {"p0", "p1"}
    assert persons["note"] in (tmp_path / "run" / "report.html").read_text()
