"""The analyzer refuses a checkpoint whose frames are not the analysis' (0.1 s, 30 history, 50 predicted)."""

import pytest

from sumo_ai2.analysis.analyzer import Analyzer, RunState
from sumo_ai2.clock import FUTURE_STEPS, HISTORY_STEPS
from sumo_ai2.analysis.config import AnalysisConfig
from sumo_ai2.cli import main
from sumo_ai2.errors import UserError
from sumo_ai2.predict import checkpoint
from sumo_ai2.predict.api import Predictor
from sumo_ai2.predict.model import HGT, HGTConfig
from sumo_ai2.predict.physics import PhysicsPredictor


def _predictor(**frames):
    return Predictor(HGT(HGTConfig(d_model=16, d_ffn=32, n_heads=2, n_layers=1, n_modes=2, d_head_hidden=16,
                                   **frames)), {"model": {}})


@pytest.mark.parametrize("frames", [{"fut_steps": 40}, {"hist_steps": 20}, {"dt_s": 0.2}])
def test_other_frames_are_a_one_line_error_naming_the_checkpoint(frames, tmp_path, capsys):
    with pytest.raises(UserError, match="checkpoint mine.pt: frames of"):
        Analyzer(AnalysisConfig.of(checkpoint="mine.pt"), _predictor(**frames), None, RunState(), 0, None)
    path = tmp_path / "other.pt"  # the run command refuses it before any output
    model = _predictor(**frames).model
    checkpoint.save(path, model, {"model": checkpoint.model_config_to_dict(model.cfg)})
    out = tmp_path / "run"
    assert main(["run", "--no-progress", "--scenario", "free", "--duration", "1", "--out", str(out), "--set",
                 f"checkpoint='{path}'"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "frames of" in err[0] and not out.exists()


def test_the_analysis_frames_and_the_physics_predictor_are_accepted():
    assert (HISTORY_STEPS, FUTURE_STEPS) == (30, 50)
    for predictor in (_predictor(), PhysicsPredictor()):
        Analyzer(AnalysisConfig(), predictor, None, RunState(), 0, None)
