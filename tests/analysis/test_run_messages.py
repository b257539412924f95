"""Each bad value is blamed on where it came from, and only runnable scenarios are offered (one line, exit 2)."""

import pytest

from sumo_ai2.analysis.scenario import shipped_scenarios
from sumo_ai2.cli import main
from sumo_ai2.paths import repo_root


@pytest.mark.parametrize("args, needle", [
    (["--duration", "-5"], "--duration -5: scenario.duration_s = -5.0 is out of range"),
    (["--set", "interval_s=0"], "--set interval_s=0: analysis.interval_s = 0.0 is out of range"),
])
def test_a_command_line_value_is_blamed_not_the_file(args, needle, tmp_path, capsys):
    assert main(["run", "--no-progress", "--out", str(tmp_path / "o"), *args]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and needle in err[0] and "default.toml" not in err[0]
    assert not (tmp_path / "o").exists()


def test_a_bad_value_in_the_file_is_blamed_on_the_file(tmp_path, capsys):
    bad = tmp_path / "bad.toml"
    cfg = repo_root() / "routes" / "capacity.sumocfg"
    bad.write_text(f'[scenario]\nsumocfg = "{cfg}"\n[analysis]\ninterval_s = 0\n')
    assert main(["run", "--no-progress", "--scenario", str(bad), "--duration", "5", "--out", str(tmp_path / "o")]) == 2
    assert "bad.toml: analysis.interval_s = 0.0 is out of range" in capsys.readouterr().err


def test_only_runnable_scenarios_are_offered(capsys):
    assert shipped_scenarios() == ["default", "free", "incident"]
    assert main(["run", "--scenario", "finetune_urban"]) == 2
    assert "shipped: default, free, incident;" in capsys.readouterr().err
