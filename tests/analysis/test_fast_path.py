"""The analysis' predictor path (each vehicle's history encoded once per step and shared with the hosts'
self-prediction, only ambient rows decoded and finished by the compiled kernel, the decoder in per-agent and
per-plan parts) against the slow reference it replaced: every scene slot encoded on its own, the hosts again
alone, and every row decoded, through the same shipped model, on a real SUMO run of the incident scenario."""

import dataclasses

import numpy as np
import pandas as pd

from sumo_ai2.analysis.scenario import load_scenario
from sumo_ai2.predict.api import PredictionResult, Predictor
from sumo_ai2.predict.features import scene_tensors
from sumo_ai2.run.runner import run_scenario

REFERENCE_S = 10.0


class PerScenePredictor(Predictor):
    """The reference: no vehicle keys (each slot encoded in its scene, the hosts encoded again alone for their
    self-prediction), every row decoded."""

    def prepare(self, batch):
        return None, None  # nothing shared

    def predict(self, batch, host_plans_xy, rows=None, out=None, prepared=None):
        x = dataclasses.replace(scene_tensors(batch), key=None)
        traj, prob, inc = self.predict_tensors(x, host_plans_xy)
        if out is not None:
            out[...] = traj
        return PredictionResult(traj, prob.astype(np.float64), inc)


def test_fast_path_gives_the_reference_hfttc(incident_run, incident_settings, tmp_path):
    """The first 10 s of the shared incident run (fast path) against the reference over the same 10 s: the same
    pair-mode rows, HF-TTC within 0.01 s, probabilities and P(conflict) within 0.02 (float32 rounding is all
    that differs)."""
    settings, warmup_s = incident_settings
    overrides = [v for v in settings if v != "--set"] + [f"warmup_s={warmup_s}", f"duration_s={REFERENCE_S}"]
    sc = load_scenario("incident", overrides)
    ref = PerScenePredictor.load(sc.analysis.predictor.checkpoint, device="cpu")
    state, _ = run_scenario(sc, tmp_path / "ref", ref)
    assert state.analysis_steps == int(REFERENCE_S / sc.analysis.runtime.interval_s)
    key = ["time_s", "host", "ambient", "behaviour", "mode"]
    fast = pd.read_parquet(incident_run / "hfttc.parquet")
    fast = fast[fast["time_s"] < warmup_s + REFERENCE_S - 1e-6]
    slow = pd.read_parquet(tmp_path / "ref" / "hfttc.parquet")
    assert len(slow) > 1000
    m = fast.merge(slow, on=key, how="outer", suffixes=("_fast", "_ref"), indicator=True)
    assert (m["_merge"] == "both").mean() > 0.995, m["_merge"].value_counts()
    m = m[m["_merge"] == "both"]
    a, b = m["hfttc_s_fast"].to_numpy(), m["hfttc_s_ref"].to_numpy()
    assert (np.isfinite(a) == np.isfinite(b)).mean() > 0.995
    both = np.isfinite(a) & np.isfinite(b)
    assert np.abs(a[both] - b[both]).max() <= 0.01
    for col in [c[:-5] for c in m.columns if c.endswith("_fast") and c.startswith(("probability", "p_"))]:
        assert np.nanmax(np.abs(m[f"{col}_fast"] - m[f"{col}_ref"])) <= 0.02, col
