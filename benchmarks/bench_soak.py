"""Hour-long soak of the analyzer: memory, open files and output sizes over a simulated hour.

The default scenario's demand (``routes/capacity.rou.xml``) held at its peak for ``--hours`` (the 150 s
ramp-up flows, then the peak flows for the whole span; the shoulder flows dropped), written to a temporary
copy of the scenario. The analysis starts after the ramp-up and a ``--warmup`` and runs with a reduced host
share (``--share``, default 0.05 of the vehicles; every vehicle is still an ambient vehicle, and the classic
measures cover every pair at every step), so an hour takes about an hour here instead of about five.

Every simulated minute: resident memory (VmRSS), open file descriptors, the run folder's size. Prints one
JSON object: the samples, the RSS slope over the second half (least squares, MB per simulated hour), the
output sizes, the wall time.

``--count-only`` runs bare SUMO on the same demand and prints the number of vehicles in the network and the
process's RSS every simulated minute of the analysed hour (what the memory figures are read against: SUMO's
own memory is part of the analyzer process's RSS).

Usage: ``python benchmarks/bench_soak.py [--hours 1] [--share 0.05] [--warmup 300] [--scale 1] [--out DIR]
[--count-only]``
"""

from __future__ import annotations

import argparse
import json
import math
import os
import re
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
RAMP_S = 150.0


def hour_demand(folder: Path, span_s: float) -> Path:
    """A copy of the default scenario whose peak flows last ``span_s`` after the ramp-up; returns its .sumocfg."""
    text = (ROOT / "routes" / "capacity.rou.xml").read_text()
    text = re.sub(r'(<flow id="[^"]*_peak"[^>]*?) end="1000"', rf'\1 end="{RAMP_S + span_s:g}"', text)
    text = "\n".join(line for line in text.splitlines() if not re.search(r'<flow id="[^"]*_b"', line))
    (folder / "soak.rou.xml").write_text(text)
    cfg = (ROOT / "routes" / "capacity.sumocfg").read_text()
    cfg = cfg.replace("../networks/highway/highway.net.xml", str(ROOT / "networks/highway/highway.net.xml"))
    cfg = cfg.replace('"vtypes.add.xml"', f'"{ROOT / "routes/vtypes.add.xml"}"')
    cfg = cfg.replace('"capacity.rou.xml"', f'"{folder / "soak.rou.xml"}"')
    cfg = cfg.replace('<end value="1200"/>', f'<end value="{RAMP_S + span_s + 60:g}"/>')
    path = folder / "soak.sumocfg"
    path.write_text(cfg)
    return path


def rss_mb() -> float:
    for line in Path("/proc/self/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024.0
    return float("nan")


def folder_mb(folder: Path) -> float:
    return sum(p.stat().st_size for p in folder.rglob("*") if p.is_file()) / 1e6


def count_vehicles(args) -> None:
    from sumo_ai2.sim.session import SumoSession
    from sumo_ai2.sim.state import FramePuller

    span = 3600.0 * args.hours
    start = RAMP_S + args.warmup
    with tempfile.TemporaryDirectory() as tmp:
        cfg = hour_demand(Path(tmp), span + args.warmup)
        counts, rss = {}, {}
        extra = ("--scale", repr(args.scale)) if args.scale != 1.0 else ()
        with SumoSession(sumocfg=cfg, seed=42, step_length_s=0.1, extra_args=extra) as s:
            pull = FramePuller()
            while True:
                t = s.step()
                if t >= start and abs((t - start) / 60.0 - round((t - start) / 60.0)) < 1e-6:
                    counts[round((t - start) / 60.0)] = len(pull().ids)
                    rss[round((t - start) / 60.0)] = round(rss_mb(), 1)
                if t >= start + span:
                    break
    half = [m for m in rss if m >= len(rss) / 2]
    slope = float(np.polyfit([m / 60.0 for m in half], [rss[m] for m in half], 1)[0]) if len(half) >= 3 else math.nan
    print(json.dumps({"vehicles_per_analysed_minute": counts, "bare_sumo_rss_mb_per_minute": rss,
                      "bare_sumo_rss_slope_second_half_mb_per_h": round(slope, 1)}))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--hours", type=float, default=1.0, help="simulated hours analysed")
    ap.add_argument("--share", type=float, default=0.05, help="host share (hosts.share)")
    ap.add_argument("--warmup", type=float, default=300.0, help="warm-up after the ramp-up [s]")
    ap.add_argument("--out", type=Path, default=None, help="run folder (default: a temporary one)")
    ap.add_argument("--count-only", action="store_true", help="bare SUMO: vehicles in the network per minute")
    ap.add_argument("--scale", type=float, default=1.0,
                    help="demand factor (SUMO's --scale); below about 0.7 the network does not fill up")
    args = ap.parse_args()
    if args.count_only:
        return count_vehicles(args)

    from sumo_ai2.analysis.scenario import load_scenario
    from sumo_ai2.predict.api import Predictor
    from sumo_ai2.run.runner import run_scenario

    span = 3600.0 * args.hours
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        cfg = hour_demand(tmp, span + args.warmup)
        toml = tmp / "soak.toml"
        toml.write_text(f'[scenario]\nname = "soak"\nsumocfg = "{cfg}"\nduration_s = {span}\nseed = 42\n'
                        f'scale = {args.scale}\n'
                        f'[analysis]\nwarmup_s = {RAMP_S + args.warmup}\n[analysis.hosts]\nshare = {args.share}\n')
        sc = load_scenario(str(toml))
        predictor = Predictor.load(sc.analysis.predictor.checkpoint, num_threads=sc.analysis.predictor.num_threads,
                                   device=sc.analysis.predictor.device)
        out = args.out or tmp / "run"
        out.mkdir(parents=True, exist_ok=True)
        start = sc.analysis.runtime.warmup_s
        samples = []
        wall0 = time.perf_counter()

        def progress(t: float, analysing: bool = True) -> None:
            if t >= start and abs((t - start) / 60.0 - round((t - start) / 60.0)) < 1e-6:
                samples.append({"analysed_min": round((t - start) / 60.0), "rss_mb": round(rss_mb(), 1),
                                "open_fds": len(os.listdir("/proc/self/fd")), "output_mb": round(folder_mb(out), 2),
                                "wall_s": round(time.perf_counter() - wall0, 1)})
                print(json.dumps(samples[-1]), file=sys.stderr, flush=True)

        state, _ = run_scenario(sc, out, predictor, progress)
        wall = time.perf_counter() - wall0
        half = [s for s in samples if s["analysed_min"] >= len(samples) / 2]
        slope = float(np.polyfit([s["analysed_min"] / 60.0 for s in half], [s["rss_mb"] for s in half], 1)[0]) if (
            len(half) >= 3) else float("nan")
        sizes = {p.name: round(p.stat().st_size / 1e6, 2) for p in sorted(out.iterdir()) if p.is_file()}
        print(json.dumps({
            "simulated_hours": args.hours, "host_share": args.share, "scale": args.scale, "warmup_s": start,
            "vehicles": len(state.vehicles), "analysis_steps": state.analysis_steps, "conflicts": state.conflicts,
            "wall_s": round(wall, 1), "rss_start_mb": samples[0]["rss_mb"] if samples else None,
            "rss_end_mb": samples[-1]["rss_mb"] if samples else None,
            "rss_slope_second_half_mb_per_h": round(slope, 1),
            "open_fds_min_max": [min(s["open_fds"] for s in samples), max(s["open_fds"] for s in samples)]
            if samples else None,
            "output_mb": sizes, "samples": samples}, indent=1))


if __name__ == "__main__":
    main()
