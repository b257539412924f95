"""Offline analysis (`sumo-ai2 analyze`) of a default-scenario fcd-output against the live run's analysis part.

In one call, each in its own process (libsumo holds one simulation per process):
1. the live run of the default scenario with ``--fcd`` (``--warmup`` then ``--window`` analysed seconds);
2. bare SUMO over the same warm-up and window (what the live run spends stepping SUMO);
3. ``sumo-ai2 analyze`` of that run's ``fcd.xml.gz`` from the same time, in one process;
4. the same in ``--windows`` time windows on ``--workers`` Dask workers (a local cluster).
Prints one JSON object: wall times, vehicle-seconds analysed per wall second offline (one process and the
workers), and wall seconds per analysis step of the live run's analysis part (its wall time less bare SUMO's)
and of the offline analysis (which also parses the XML); whether the windowed folder has exactly the one-process
conflicts and hfttc rows.

Usage: ``python benchmarks/bench_analyze.py [--warmup 420] [--window 10] [--windows 4] [--workers 2]``
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _timed(cmd: list[str]) -> float:
    t0 = time.perf_counter()
    subprocess.run(cmd, check=True, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - t0


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--warmup", type=float, default=420.0)
    ap.add_argument("--window", type=float, default=10.0)
    ap.add_argument("--windows", type=int, default=4)
    ap.add_argument("--workers", type=int, default=2)
    args = ap.parse_args()
    py = [sys.executable]
    with tempfile.TemporaryDirectory() as tmp:
        live, off = Path(tmp) / "live", Path(tmp) / "off"
        live_wall = _timed([*py, "-m", "sumo_ai2", "run", "--no-progress", "--fcd", "--duration", str(args.window),
                            "--set", f"warmup_s={args.warmup}", "--out", str(live)])
        bare = json.loads(subprocess.run(
            [*py, str(ROOT / "benchmarks" / "bench_analyze.py"), "--bare", str(args.warmup + args.window)],
            check=True, capture_output=True, text=True, cwd=ROOT).stdout)
        off_wall = _timed([*py, "-m", "sumo_ai2", "analyze", str(live / "fcd.xml.gz"), "--scenario", "default",
                           "--begin", str(args.warmup), "--no-progress", "--out", str(off)])
        shard = Path(tmp) / "windows"
        shard_wall = _timed([*py, "-m", "sumo_ai2", "analyze", str(live / "fcd.xml.gz"), "--scenario", "default",
                             "--begin", str(args.warmup), "--no-progress", "--out", str(shard), "--windows",
                             str(args.windows), "--workers", str(args.workers)])
        s_live = json.loads((live / "summary.json").read_text())
        s_off = json.loads((off / "summary.json").read_text())
        import pandas as pd

        veh_s = float(pd.read_parquet(off / "network.parquet")["vehicle_seconds"].sum())
        steps = s_off["analysis_steps"]
        print(json.dumps({
            "warmup_s": args.warmup, "window_s": args.window, "analysis_steps": steps,
            "vehicles": s_off["vehicles"], "fcd_mb": round((live / "fcd.xml.gz").stat().st_size / 1e6, 1),
            "live_run_wall_s": round(live_wall, 1), "bare_sumo_wall_s": round(bare["wall_s"], 1),
            "offline_wall_s": round(off_wall, 1),
            "offline_vehicle_seconds_per_wall_s": round(veh_s / off_wall, 1),
            "live_analysis_s_per_step": round((live_wall - bare["wall_s"]) / max(s_live["analysis_steps"], 1), 3),
            "offline_s_per_step": round(off_wall / max(steps, 1), 3),
            "same_conflicts": s_live["conflicts"] == s_off["conflicts"],
            "windows": args.windows, "workers": args.workers, "windows_wall_s": round(shard_wall, 1),
            "windows_vehicle_seconds_per_wall_s": round(veh_s / shard_wall, 1),
            "windows_speedup": round(off_wall / shard_wall, 2),
            "windows_past_end_s": json.loads((shard / "summary.json").read_text())["extra"]["windows"]["past_end_s"],
            "windows_identical": _same(off, shard),
        }, indent=1))


def _same(a: Path, b: Path) -> bool:
    """The two folders have the same conflicts and hfttc rows (sorted, exactly)."""
    import pandas as pd

    keys = {"conflicts.parquet": ["ego", "foe", "begin_s"], "hfttc.parquet": ["time_s", "host", "ambient",
                                                                              "behaviour", "mode"]}
    for name, key in keys.items():
        x, y = (pd.read_parquet(d / name).sort_values(key).reset_index(drop=True) for d in (a, b))
        if not x.equals(y):
            return False
    return True


def _bare(total_s: float) -> None:
    from sumo_ai2.analysis.scenario import load_scenario
    from sumo_ai2.sim.session import SumoSession

    sc = load_scenario("default")
    t0 = time.perf_counter()
    with SumoSession(sumocfg=sc.sumocfg, seed=sc.seed) as s:
        for _ in range(int(round(total_s / 0.1))):
            s.step()
    print(json.dumps({"wall_s": time.perf_counter() - t0}))


if __name__ == "__main__":
    if len(sys.argv) == 3 and sys.argv[1] == "--bare":
        _bare(float(sys.argv[2]))
    else:
        main()
