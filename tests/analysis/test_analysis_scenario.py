"""Scenario files: shipped names, TOML validation, --set overrides, bare .sumocfg."""

from pathlib import Path

import pytest

from sumo_ai2.analysis.config import AnalysisConfig
from sumo_ai2.analysis.scenario import load_scenario, shipped_scenarios
from sumo_ai2.errors import UserError
from sumo_ai2.paths import repo_root

CAPACITY = repo_root() / "routes" / "capacity.sumocfg"


def write(tmp_path: Path, text: str) -> Path:
    p = tmp_path / "s.toml"
    p.write_text(f'[scenario]\nsumocfg = "{CAPACITY}"\n' + text)
    return p


def test_shipped_scenarios_load():
    assert {"default", "incident", "free"} <= set(shipped_scenarios())
    assert not [n for n in shipped_scenarios() if n.startswith(("train_", "study_"))]  # not scenarios
    sc = load_scenario(None)
    assert sc.name == "default" and sc.sumocfg == CAPACITY.resolve()
    assert sc.analysis.runtime.interval_s == 0.5


def test_defaults_and_overrides(tmp_path):
    sc = load_scenario(str(write(tmp_path, "[analysis]\nradius_m = 80\n")),
                       ["interval_s=1", "scenario.seed=7", "analysis.hosts.share=0.25", "behaviours=['average']"])
    assert sc.analysis.selection.radius_m == 80.0 and sc.analysis.runtime.interval_s == 1.0
    assert sc.seed == 7 and sc.analysis.selection.hosts.share == 0.25 and sc.analysis.horizon.behaviours == ("average",)
    assert sc.scale == 1.0 and load_scenario(None, ["scale=0.8"]).scale == 0.8
    assert sc.analysis.rule.ttc_threshold_s == AnalysisConfig().rule.ttc_threshold_s


@pytest.mark.parametrize("text,needle", [
    ("[analysis]\nradius = 5\n", "analysis.radius"),
    ("[analysis]\nradius_m = 'far'\n", "analysis.radius_m must be a number"),
    ("[analysis]\ninterval_s = 0.0\n", "analysis.interval_s = 0.0 is out of range"),
    ("[analysis]\nbehaviours = ['psychic']\n", "psychic"),
    ("[analysis.hosts]\nshare = 2\n", "analysis.hosts.share = 2.0 is out of range"),
    ("[other]\nx = 1\n", "unknown table [other]"),
    ("[scenario]\n", "not a valid TOML"),
    ("[analysis]\ninterval_s = nan\n", "analysis.interval_s must be a finite number"),
    ("[analysis]\nbehaviours = []\n", "non-empty"),
    ('scale = 0\n', "scenario.scale = 0.0 is out of range"),
])
def test_bad_scenarios_name_file_and_key(tmp_path, text, needle):
    path = write(tmp_path, text)
    with pytest.raises(UserError) as err:
        load_scenario(str(path))
    assert needle in str(err.value) and str(path) in str(err.value)
    assert "\n" not in str(err.value)


def test_missing_files_and_unknown_names(tmp_path):
    with pytest.raises(UserError, match="unknown scenario 'nope'"):
        load_scenario("nope")
    with pytest.raises(UserError, match="not found"):
        load_scenario(str(tmp_path / "missing.sumocfg"))
    bad = tmp_path / "b.toml"
    bad.write_text('[scenario]\nsumocfg = "nowhere.sumocfg"\n')
    with pytest.raises(UserError, match="nowhere.sumocfg"):
        load_scenario(str(bad))
    with pytest.raises(UserError, match="--set x: unknown key"):
        load_scenario(None, ["x=1"])


def test_a_bare_sumocfg_is_a_scenario_with_defaults():
    sc = load_scenario(str(CAPACITY), ["duration_s=20"])
    assert sc.name == "capacity" and sc.duration_s == 20.0 and sc.analysis == AnalysisConfig()
