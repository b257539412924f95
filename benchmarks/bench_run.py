"""Wall time per simulated second of the default scenario: bare SUMO, SUMO with its SSM device, our analyzer.

All three run the same scenario (``analyzer/default.toml``: the near-capacity highway) with the same seed;
each is timed over the same window of simulated time after the same warm-up, in its own process (libsumo
holds one simulation per process). The analyzer's window is its run's ``window_wall_s`` (SUMO stepping, state
reads and analysis of the window's steps); its warm-up and its one-off closing work (the events, the HTML
report with its plots, summary.json) are printed apart as ``warmup_and_close_s``. Prints one JSON object.

Usage: ``python benchmarks/bench_run.py [--warmup 120] [--window 60] [--scenario default] [--threads 2 ...]
[--repeat N]`` (``--threads``: the analyzer again with those torch thread counts, reported as
``analyzer_threads_N`` and ``analyzer_threads_N_over_ssm``; ``--repeat``: N rounds of all of them, one after
the other, each variant's ``wall_s`` the median of its rounds (``wall_s_runs`` all of them) and each ratio the
median of the rounds' own ratios (``*_runs``): on a shared machine the load moves within minutes, and a ratio
of two runs of the same round is less exposed to it than a ratio of two medians).
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path


def _sumo_only(scenario_name: str, warmup_s: float, window_s: float, ssm: bool) -> dict:
    from sumo_ai2.analysis.scenario import load_scenario
    from sumo_ai2.analysis.sumo_ssm import ssm_device_args
    from sumo_ai2.sim.session import SumoSession
    from sumo_ai2.sim.state import FramePuller

    sc = load_scenario(scenario_name)
    with tempfile.TemporaryDirectory() as tmp:
        extra = ssm_device_args(Path(tmp) / "ssm.xml", sc.analysis) if ssm else ()
        with SumoSession(sumocfg=sc.sumocfg, seed=sc.seed, extra_args=extra) as s:
            for _ in range(int(round(warmup_s / 0.1))):
                s.step()
            count = FramePuller()()
            t0 = time.perf_counter()
            for _ in range(int(round(window_s / 0.1))):
                s.step()
            wall = time.perf_counter() - t0
    return {"wall_s": wall, "vehicles_at_start": len(count.ids)}


def _analyzer(scenario_name: str, warmup_s: float, window_s: float, overrides=(), inspect=None) -> dict:
    """The analyzer's run, its window timed; ``inspect(scenario, run_dir) -> dict`` adds to the result before
    the run folder goes (used by bench_scaling.py)."""
    from sumo_ai2.run.runner import run_scenario
    from sumo_ai2.analysis.scenario import load_scenario
    from sumo_ai2.predict.api import Predictor

    sc = load_scenario(scenario_name, [*overrides, f"warmup_s={warmup_s}", f"duration_s={window_s}"])
    predictor = Predictor.load(sc.analysis.predictor.checkpoint, num_threads=sc.analysis.predictor.num_threads,
                               device=sc.analysis.predictor.device)
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        state, _ = run_scenario(sc, Path(tmp), predictor)
        total = time.perf_counter() - t0
        extra = inspect(sc, Path(tmp)) if inspect else {}
    # the window's steps (SUMO, state reads, analysis), as the SUMO variants time theirs (the same count); the
    # run's one-off closing work (events, report with its plots, summary) is reported apart: it does not grow
    # with the window
    steps = int(round((state.simulated_s - state.window_begin_s) / 0.1)) + 1
    return {"wall_s": state.window_wall_s, "window_steps": steps,
            "warmup_and_close_s": total - state.window_wall_s, "analysis_steps": state.analysis_steps,
            "conflicts": state.conflicts, "vehicles_seen": len(state.vehicles), **extra}


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scenario", default="default")
    p.add_argument("--warmup", type=float, default=120.0)
    p.add_argument("--window", type=float, default=60.0)
    p.add_argument("--threads", type=int, nargs="*", default=[],
                   help="also run the analyzer with these torch thread counts (num_threads), reported apart")
    p.add_argument("--repeat", type=int, default=1, help="rounds of all the variants (medians reported)")
    p.add_argument("--variant", choices=["bare", "ssm", "analyzer"], help=argparse.SUPPRESS)
    p.add_argument("--set", dest="overrides", action="append", default=[], help=argparse.SUPPRESS)
    a = p.parse_args()
    if a.variant:  # child process: one measurement, JSON on stdout
        if a.variant == "analyzer":
            out = _analyzer(a.scenario, a.warmup, a.window, a.overrides)
        else:
            out = _sumo_only(a.scenario, a.warmup, a.window, ssm=a.variant == "ssm")
        print(json.dumps(out))
        return
    runs = [(v, v, []) for v in ("bare", "ssm", "analyzer")]
    runs += [(f"analyzer_threads_{n}", "analyzer", ["--set", f"num_threads={n}"]) for n in a.threads]
    rounds = [{name: _measure(a, variant, extra) for name, variant, extra in runs} for _ in range(a.repeat)]
    results = {name: {**rounds[-1][name], "wall_s": statistics.median(r[name]["wall_s"] for r in rounds),
                      "wall_s_runs": [r[name]["wall_s"] for r in rounds]} for name, _, _ in runs}
    for r in results.values():
        r["wall_per_sim_s"] = r["wall_s"] / a.window
        r["real_time_factor"] = a.window / r["wall_s"]
    pairs = [("analyzer", "bare"), ("analyzer", "ssm"), ("ssm", "bare")]
    pairs += [(name, "ssm") for name, _, _ in runs if name.startswith("analyzer_threads_")]
    ratios = {}
    for num, den in pairs:
        each = [r[num]["wall_s"] / r[den]["wall_s"] for r in rounds]
        ratios[f"{num}_over_{den}"] = statistics.median(each)
        if a.repeat > 1:
            ratios[f"{num}_over_{den}_runs"] = each
    print(json.dumps({"scenario": a.scenario, "warmup_s": a.warmup, "window_s": a.window, "rounds": a.repeat,
                      "vehicles": results["bare"]["vehicles_at_start"], **results, **ratios}, indent=2))


def _measure(a, variant: str, extra: list[str]) -> dict:
    """One variant's measurement in its own process (the JSON its child prints)."""
    cmd = [sys.executable, __file__, "--variant", variant, "--scenario", a.scenario,
           "--warmup", str(a.warmup), "--window", str(a.window), *extra]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    line = [ln for ln in proc.stdout.splitlines() if ln.startswith("{")]
    if proc.returncode or not line:
        raise SystemExit(f"{variant} {' '.join(extra)} failed: {proc.stderr[-2000:]}")
    return json.loads(line[-1])

if __name__ == "__main__":
    main()
