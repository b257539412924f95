"""The analysis' answers do not depend on its thread count (what lets auto threads follow the machine's load,
sumo_ai2/threads.py ThreadTuner): the shared incident run (auto threads) against the same span at one thread."""

import json

import numpy as np
import pandas as pd
import pytest

from sumo_ai2.analysis.scenario import load_scenario
from sumo_ai2.predict.api import Predictor
from sumo_ai2.run.runner import run_scenario

SPAN_S = 5.0


def test_one_thread_gives_the_bits_of_the_auto_run(incident_run, incident_settings, tmp_path):
    summary = json.loads((incident_run / "summary.json").read_text())
    steps_at = summary["extra"].get("threads", {}).get("steps_at", {})
    if not int(steps_at.get("2", 0)):
        pytest.skip("the shared run used one thread only (one core)")
    settings, warmup_s = incident_settings
    overrides = [v for v in settings if v != "--set"] + [f"warmup_s={warmup_s}", f"duration_s={SPAN_S}",
                                                         "num_threads=1"]
    sc = load_scenario("incident", overrides)
    one = Predictor.load(sc.analysis.predictor.checkpoint, num_threads=1, device="cpu")
    run_scenario(sc, tmp_path / "one", one)
    key = ["time_s", "host", "ambient", "behaviour", "mode"]
    auto = pd.read_parquet(incident_run / "hfttc.parquet")
    auto = auto[auto["time_s"] < warmup_s + SPAN_S - 1e-6].sort_values(key, ignore_index=True)
    single = pd.read_parquet(tmp_path / "one" / "hfttc.parquet").sort_values(key, ignore_index=True)
    assert len(single) > 1000 and len(auto) == len(single)
    assert (auto[key] == single[key]).all().all()
    for col in ("probability", "hfttc_s", "hfittc_per_s"):
        np.testing.assert_array_equal(auto[col].to_numpy(), single[col].to_numpy(), err_msg=col)
