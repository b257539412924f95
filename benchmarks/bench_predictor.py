"""Predictor throughput on the CPU: scenes per second for the 1,000 most crowded NGSIM scenes (9 slots).

    python benchmarks/bench_predictor.py [--checkpoint ngsim] [--num-threads 1] [--scenes 1000]

Prints one JSON object to stdout: for each host behaviour, the rate of planning the host (RK4) plus
predicting (B = 1), and the rate of predicting all four behaviours at once (B = 4, encoder shared).
"""

from __future__ import annotations

import argparse
import json
import sys
import time

import numpy as np

from sumo_ai2.dynamics import Behaviour
from sumo_ai2.predict.api import Predictor
from sumo_ai2.predict.dataset import SHIPPED_NGSIM, frame_slice, load_table
from sumo_ai2.data.scenes import SceneConfig, build_scenes
from sumo_ai2.predict.features import host_plans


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
    out["scenes_per_s"]["all_four_predict_only"] = len(batch) / (time.perf_counter() - t)
    json.dump(out, sys.stdout, indent=2)
    sys.stdout.write("\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
