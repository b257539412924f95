"""README's conflict-rate table regenerates: a new run of its ``incident`` row lands within the row's figures.

The row is printed by ``benchmarks/conflict_rates.py --markdown`` (the script README names); the same seed on a
machine like this one gives the same run, and float32 rounding elsewhere can move a conflict or two, so the
check is the row's own 95 % intervals (vehicles and vehicle-hours exactly).
"""

import re

from benchmarks.conflict_rates import markdown_row, rates
from sumo_ai2.cli import main
from sumo_ai2.paths import repo_root

ROW = "| `incident --seed 1 --duration 60`, 60 s after 230 s |"
CELL = re.compile(r"([\d.]+) \[([\d.]+)-([\d.]+)\]")


def test_the_incident_row_reproduces(tmp_path):
    line = next(l for l in (repo_root() / "README.md").read_text().splitlines() if l.startswith(ROW))
    cells = [c.strip() for c in line[len(ROW):].split("|")]
    vehicles, veh_h, hf_cell, classic_cell = cells[0], cells[1], cells[2], cells[3]
    assert main(["run", "--scenario", "incident", "--seed", "1", "--duration", "60", "--no-progress",
                 "--out", str(tmp_path / "run")]) == 0
    got = rates(tmp_path / "run", 0.5)
    printed = markdown_row(got)
    assert printed.split("|")[1].strip() == vehicles and printed.split("|")[2].strip() == veh_h
    for name, cell in (("hfttc", hf_cell), ("classic", classic_cell)):
        _, low, high = map(float, CELL.match(cell).groups())
        assert low <= got[name]["all"]["per_veh_h"] <= high, (name, printed, line)
