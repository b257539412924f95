"""Cost per host-step of the analysis from a few hundred to about 2,000 vehicles, and the analyzer's peak memory.

The default scenario (``analyzer/default.toml``, all vehicles hosts) is run at several demand factors
(``scenario.scale``, SUMO's ``--scale``), each in its own process (libsumo holds one simulation per process):
after the warm-up the analysis window is timed and the host-steps counted (the analysed vehicle-seconds of
``network.parquet`` over the 0.5 s interval). The window's wall time includes SUMO's own stepping of the
window; the warm-up is not timed. Peak RSS is the child process's maximum resident set (``ru_maxrss``).

The shipped highway saturates near 940 vehicles (a higher demand only makes its jam denser), so the same is
measured on a straight 4-lane road built for the run (``sumo_ai2.sim.synthetic``, as ``bench_sim.py``) with
250 / 1,000 / 2,000 vehicles at the same density (40 m per vehicle and lane, all driving at 25 m/s, the road
10 m per vehicle long): there each host sees the same traffic, so a flat cost per host-step says the analysis
scales linearly. The checkpoint is used there too (``outside_domain = "model"``); warm-up 5 s, window 5 s.

    python benchmarks/bench_scaling.py [--scales 0.3 1 2 3] [--warmup 420] [--window 5] [--road 250 1000 2000]

Prints one JSON object: per scale (and per road count) the hosts per step, host-steps, wall time, ms per
host-step, peak RSS; ``flatness`` (default scenario) and ``road_flatness``: the largest over the smallest ms
per host-step.
"""

from __future__ import annotations

import argparse
import json
import resource
import subprocess
import sys
from pathlib import Path


def _host_steps(sc, run_dir: Path) -> dict:
    import pandas as pd

    network = pd.read_parquet(run_dir / "network.parquet")
    return {"host_steps": float(network["vehicle_seconds"].sum()) / sc.analysis.runtime.interval_s}


def _road(folder: Path, vehicles: int) -> Path:
    from sumo_ai2.sim.synthetic import build_road, write_dense_routes

    length = 10.0 * vehicles
    net = build_road(folder, [(length, 0.0), (1000.0, 0.0)], lanes=4)
    routes = write_dense_routes(folder / "dense.rou.xml", ["e0", "e1"], vehicles, 4, length)
    cfg = folder / "road.sumocfg"
    cfg.write_text(f'<configuration><input><net-file value="{net.name}"/><route-files value="{routes.name}"/>'
                   '</input></configuration>')
    return cfg


def _child(scale: float, warmup_s: float, window_s: float, road: int = 0) -> dict:
    import tempfile

    from bench_run import _analyzer

    if road:
        with tempfile.TemporaryDirectory() as tmp:
            r = _analyzer(str(_road(Path(tmp), road)), 5.0, window_s, ["outside_domain=model"], _host_steps)
    else:
        r = _analyzer("default", warmup_s, window_s, [f"scenario.scale={scale}"], _host_steps)
    steps = max(r["analysis_steps"], 1)
    return {"scale": scale, "road_vehicles": road, "wall_s": r["wall_s"], "analysis_steps": r["analysis_steps"],
            "host_steps": round(r["host_steps"]), "hosts_per_step": round(r["host_steps"] / steps, 1),
            "ms_per_host_step": 1e3 * r["wall_s"] / max(r["host_steps"], 1.0),
            "peak_rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0}


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scales", type=float, nargs="*", default=[0.3, 1.0, 2.0, 3.0])
    p.add_argument("--warmup", type=float, default=420.0)
    p.add_argument("--window", type=float, default=5.0)
    p.add_argument("--road", type=int, nargs="*", default=[250, 1000, 2000])
    p.add_argument("--child", type=float, help=argparse.SUPPRESS)
    p.add_argument("--child-road", type=int, default=0, help=argparse.SUPPRESS)
    a = p.parse_args()
    if a.child is not None:
        print(json.dumps(_child(a.child, a.warmup, a.window, a.child_road)))
        return
    rows = [_run(scale, 0, a) for scale in a.scales]
    road = [_run(1.0, n, a) for n in a.road]
    out = {"benchmark": "analysis cost per host-step against demand", "warmup_s": a.warmup, "window_s": a.window,
           "runs": rows, "flatness": _flatness(rows), "road_runs": road, "road_flatness": _flatness(road),
           "peak_rss_mb_max": max(r["peak_rss_mb"] for r in rows + road)}
    print(json.dumps(out, indent=2))


def _run(scale: float, road: int, a) -> dict:
    cmd = [sys.executable, __file__, "--child", str(scale), "--child-road", str(road), "--warmup", str(a.warmup),
           "--window", str(a.window)]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    line = [ln for ln in proc.stdout.splitlines() if ln.startswith("{")]
    if proc.returncode or not line:
        raise SystemExit(f"scale {scale} road {road} failed: {proc.stderr[-2000:]}")
    row = json.loads(line[-1])
    print(f"bench_scaling: scale {scale} road {road}: {row['hosts_per_step']} hosts per step", file=sys.stderr)
    return row


def _flatness(rows: list[dict]) -> float | None:
    cost = [r["ms_per_host_step"] for r in rows]
    return max(cost) / min(cost) if cost else None


if __name__ == "__main__":
    main()
