"""Conflict rates of run folders, as README's conflict-rate table gives them, with exact 95 % intervals.

    python benchmarks/conflict_rates.py RUN [RUN ...] [--congested-share 0.5]

Prints one JSON object: for each run folder (of ``sumo-ai2 run`` or ``sumo-ai2 analyze``), its vehicles and
vehicle-hours, and for the HF-TTC set and the classic set (SUMO's device rule) the conflicts per vehicle-hour
in total, by type and with severity <= 1 s (HF-TTC for the HF-TTC set, lane TTC for the classic set), each
with its exact Poisson (Garwood) interval. A run with its fcd-output (``sumo-ai2 run --fcd``) also gets the
**congested part**: the lanes whose mean speed over the fcd frames is under ``--congested-share`` (default
0.5) of their speed limit (a breakdown, not a slow road), their vehicle-hours and classic rear-end conflicts
per vehicle-hour there.
"""

from __future__ import annotations

import argparse
import gzip
import json
import sys
from collections import defaultdict
from pathlib import Path

import numpy as np
import pandas as pd
from lxml import etree

from sumo_ai2.jsonio import jsonable
from sumo_ai2.records.schema import CLASSIC_SET, HF_SET
from sumo_ai2.report.tables import MIN_HFTTC_PREFIX
from sumo_ai2.stats import poisson_rate

TYPES = ("rear-end", "lane-change", "crossing")


def _rate(count: int, hours: float) -> dict:
    rate, low, high = poisson_rate(int(count), hours)
    return {"count": int(count), "per_veh_h": rate, "ci95": [low, high]}


def lane_speeds(fcd: Path) -> dict[str, float]:
    """Mean speed per lane over the fcd frames [m/s] (SUMO's fcd-output: ``<vehicle lane speed>``)."""
    total, n = defaultdict(float), defaultdict(int)
    with gzip.open(fcd) as f:
        for _, el in etree.iterparse(f, tag="vehicle"):
            lane = el.get("lane")
            if lane is not None:
                total[lane] += float(el.get("speed"))
                n[lane] += 1
            el.clear()
    return {lane: total[lane] / n[lane] for lane in total}


def lane_limits(run: Path) -> dict[str, float]:
    """Speed limit per lane [m/s] of the run's network (its .sumocfg's net-file)."""
    summary = json.loads((run / "summary.json").read_text())
    cfg = Path((summary.get("extra") or {})["sumocfg"])
    net = cfg.parent / etree.parse(str(cfg)).getroot().find("input/net-file").get("value")
    return {lane.get("id"): float(lane.get("speed")) for lane in etree.parse(str(net)).getroot().iter("lane")}


def rates(run: Path, congested_share: float) -> dict:
    summary = json.loads((run / "summary.json").read_text())
    network = pd.read_parquet(run / "network.parquet")
    conflicts = pd.read_parquet(run / "conflicts.parquet")
    hours = float(network["vehicle_seconds"].sum()) / 3600.0
    hf_cols = [c for c in conflicts.columns if c.startswith(MIN_HFTTC_PREFIX)]
    hf_min = conflicts[hf_cols].min(axis=1) if hf_cols else pd.Series(np.inf, index=conflicts.index)
    sets = {"hfttc": (conflicts["criterion"].isin(HF_SET), hf_min),
            "classic": (conflicts["criterion"].isin(CLASSIC_SET), conflicts["TTC"])}
    out = {"run": str(run), "scenario": summary.get("scenario"), "vehicles": summary.get("vehicles"),
           "vehicle_hours": hours, "drivers": (summary.get("extra") or {}).get("drivers", {}).get("verdict")}
    for name, (mask, severity) in sets.items():
        out[name] = {"all": _rate(mask.sum(), hours), "severity_le_1s": _rate((mask & (severity <= 1.0)).sum(), hours),
                     **{t: _rate((mask & (conflicts["ConflictType"] == t)).sum(), hours) for t in TYPES}}
    fcd = run / "fcd.xml.gz"
    if fcd.is_file():
        speeds, limits = lane_speeds(fcd), lane_limits(run)
        slow = {lane for lane, v in speeds.items() if v < congested_share * limits.get(lane, float("inf"))}
        part = network[network["lane"].isin(slow)]
        part_hours = float(part["vehicle_seconds"].sum()) / 3600.0
        classic, rear = sets["classic"][0], conflicts["ConflictType"] == "rear-end"
        out["congested"] = {"below_share_of_limit": congested_share, "lanes": sorted(slow), "vehicle_hours": part_hours,
                            "classic_rear_end": _rate((classic & rear & conflicts["lane"].isin(slow)).sum(),
                                                      part_hours)}
    return out


def _cell(rates_of_set: dict) -> str:
    """README's cell of one conflict set: ``all [low-high] (rear-end / lane change / crossing; severity <= 1 s)``."""
    a = rates_of_set["all"]
    types = " / ".join(f"{rates_of_set[t]['per_veh_h']:.1f}" for t in TYPES)
    return (f"{a['per_veh_h']:.1f} [{a['ci95'][0]:.1f}-{a['ci95'][1]:.1f}] ({types}; "
            f"{rates_of_set['severity_le_1s']['per_veh_h']:.1f})")


def markdown_row(r: dict) -> str:
    """README's table row of one run (without its label and crash column): vehicles, veh-h, both sets."""
    return f"| {r['vehicles']} | {r['vehicle_hours']:.2f} | {_cell(r['hfttc'])} | {_cell(r['classic'])} |"


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="+", type=Path)
    ap.add_argument("--congested-share", type=float, default=0.5)
    ap.add_argument("--markdown", action="store_true", help="README's table cells instead of JSON")
    args = ap.parse_args()
    found = [rates(r, args.congested_share) for r in args.runs]
    if args.markdown:
        for r in found:
            congested = r.get("congested")
            extra = (f" congested part {congested['vehicle_hours']:.2f} veh-h, classic rear-end "
                     f"{congested['classic_rear_end']['per_veh_h']:.1f} [{congested['classic_rear_end']['ci95'][0]:.1f}-"
                     f"{congested['classic_rear_end']['ci95'][1]:.1f}]" if congested else "")
            print(f"{r['run']}: {markdown_row(r)}{extra}")
        return 0
    json.dump(jsonable(found), sys.stdout, indent=2)
    print()
    return 0


if __name__ == "__main__":
    sys.exit(main())
