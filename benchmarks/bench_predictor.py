"""Predictor throughput on the CPU: scenes per second for the 1,000 most crowded NGSIM scenes (9 slots).

    python benchmarks/bench_predictor.py [--checkpoint ngsim] [--num-threads 1] [--scenes 1000]

Prints one JSON object to stdout: for each host behaviour, the rate of planning the host (RK4) plus
predicting (B = 1), and the rate of predicting every behaviour at once (B = 7, encoder shared), and for that
B = 7 prediction the analysis' path (each vehicle's history encoded once, only ambient rows decoded) against
the reference in the same run (each scene slot encoded on its own, every row decoded) with the largest
difference of their ambient paths [m].
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
import time

import numpy as np

from sumo_ai2.dynamics import Behaviour
from sumo_ai2.predict.api import Predictor
from sumo_ai2.predict.dataset import SHIPPED_NGSIM, frame_slice, load_table
from sumo_ai2.data.scenes import SceneConfig, build_scenes
from sumo_ai2.predict.features import host_plans, scene_tensors


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--checkpoint", default="ngsim")
    ap.add_argument("--num-threads", type=int, default=1)
    ap.add_argument("--scenes", type=int, default=1000)
    args = ap.parse_args()
    p = Predictor.load(args.checkpoint, args.num_threads)
    table = frame_slice(load_table("ngsim", SHIPPED_NGSIM), (2000, 3900))
    batch = build_scenes(table, SceneConfig(stride_frames=1, max_agents=9, radius_m=80.0))
    fullest = np.argsort(-batch.agent_mask.sum(1), kind="stable")[: args.scenes]  # the most crowded scenes
    batch = batch.take(np.sort(fullest))
    helper = p.self_predictor(batch.host_lead_feat)
    out = {"scenes": len(batch), "mean_agents": float(batch.agent_mask.sum(1).mean()),
           "num_threads": args.num_threads, "checkpoint": args.checkpoint, "scenes_per_s": {}}
    p.predict(batch.take(np.arange(8)), host_plans(batch.take(np.arange(8)), [Behaviour.AVERAGE]))  # warm-up
    for b in Behaviour:
        t = time.perf_counter()
        plans = host_plans(batch, [b], self_predictor=helper)
        p.predict(batch, plans)
        out["scenes_per_s"][b.value] = len(batch) / (time.perf_counter() - t)
    plans = host_plans(batch, list(Behaviour), self_predictor=helper)
    t = time.perf_counter()
    p.predict(batch, plans)
    out["scenes_per_s"]["all_four_predict_only"] = len(batch) / (time.perf_counter() - t)  # (all seven)
    x, rows = scene_tensors(batch), batch.ambient_mask
    t = time.perf_counter()
    ref, _, _ = p.predict_tensors(dataclasses.replace(x, key=None), plans)
    out["scenes_per_s"]["reference_per_slot_all_rows"] = len(batch) / (time.perf_counter() - t)
    t = time.perf_counter()
    fast, _, _ = p.predict_tensors(x, plans, rows=rows)
    out["scenes_per_s"]["analysis_path_ambient_rows"] = len(batch) / (time.perf_counter() - t)
    sel = rows[:, None].repeat(plans.shape[1], 1)
    out["analysis_path_speedup"] = out["scenes_per_s"]["analysis_path_ambient_rows"] / \
        out["scenes_per_s"]["reference_per_slot_all_rows"]
    out["max_path_difference_m"] = float(np.abs(fast[sel] - ref[sel]).max())
    json.dump(out, sys.stdout, indent=2)
    sys.stdout.write("\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
