"""Cost per host-step of the analysis from a few hundred to about 2,000 vehicles, and the analyzer's peak memory.

The default scenario (``analyzer/default.toml``, all vehicles hosts) is run at several demand factors
(``scenario.scale``, SUMO's ``--scale``), each in its own process (libsumo holds one simulation per process):
after the warm-up the analysis window is timed and the host-steps counted (the analysed vehicle-seconds of
``network.parquet`` over the 0.5 s interval). The window's wall time includes SUMO's own stepping of the
window; the warm-up is not timed. Peak RSS is the child process's maximum resident set (``ru_maxrss``).

    python benchmarks/bench_scaling.py [--scales 0.3 1 2 3] [--warmup 420] [--window 5]

Prints one JSON object: per scale the vehicles in the network at the window's start, host-steps, wall
time, ms per host-step, peak RSS; and ``flatness``: the largest over the smallest ms per host-step.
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


def _child(scale: float, warmup_s: float, window_s: float) -> dict:
    from bench_run import _analyzer

    r = _analyzer("default", warmup_s, window_s, [f"scenario.scale={scale}"], _host_steps)
    steps = max(r["analysis_steps"], 1)
    return {"scale": scale, "wall_s": r["wall_s"], "analysis_steps": r["analysis_steps"],
            "host_steps": round(r["host_steps"]), "hosts_per_step": round(r["host_steps"] / steps, 1),
            "ms_per_host_step": 1e3 * r["wall_s"] / max(r["host_steps"], 1.0),
            "peak_rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0}


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scales", type=float, nargs="+", default=[0.3, 1.0, 2.0, 3.0])
    p.add_argument("--warmup", type=float, default=420.0)
    p.add_argument("--window", type=float, default=5.0)
    p.add_argument("--child", type=float, help=argparse.SUPPRESS)
    a = p.parse_args()
    if a.child is not None:
        print(json.dumps(_child(a.child, a.warmup, a.window)))
        return
    rows = []
    for scale in a.scales:
        cmd = [sys.executable, __file__, "--child", str(scale), "--warmup", str(a.warmup), "--window", str(a.window)]
        proc = subprocess.run(cmd, capture_output=True, text=True)
        line = [ln for ln in proc.stdout.splitlines() if ln.startswith("{")]
        if proc.returncode or not line:
            raise SystemExit(f"scale {scale} failed: {proc.stderr[-2000:]}")
        rows.append(json.loads(line[-1]))
        print(f"bench_scaling: scale {scale}: {rows[-1]['hosts_per_step']} hosts per step", file=sys.stderr)
    cost = [r["ms_per_host_step"] for r in rows]
    print(json.dumps({"benchmark": "analysis cost per host-step against demand", "warmup_s": a.warmup,
                      "window_s": a.window, "runs": rows, "flatness": max(cost) / min(cost),
                      "peak_rss_mb_max": max(r["peak_rss_mb"] for r in rows)}, indent=2))


if __name__ == "__main__":
    main()
