"""Study files and study tables without running SUMO: the plan's checks and the per-point statistics."""

from __future__ import annotations

import json

import numpy as np
import pandas as pd
import pytest
from scipy import stats as sps

from sumo_ai2.errors import UserError
from sumo_ai2.records.schema import NETWORK_FORMAT
from sumo_ai2.report.hfttc_parquet import HfttcParquetWriter
from sumo_ai2.report.tables import write_conflicts, write_parquet
from sumo_ai2.study.collect import points_frame, runs_frame, run_complete
from sumo_ai2.study.plan import load_study

HEAD = '[study]\nscenario = "free"\nseeds = [1, 2]\n'


def study_file(tmp_path, text: str):
    path = tmp_path / "study_x.toml"
    path.write_text(HEAD + text)
    return path


def test_runs_are_the_grid_times_the_seeds(tmp_path):
    study = load_study(study_file(tmp_path, '[set]\nscenario.duration_s = 5\n[grid]\nscenario.scale = [1.0, 0.5]\n'
                                            '"analysis.hf_ttc_threshold_s" = [2.0, 3.0]\n'))
    assert study.name == "x" and len(study.runs) == 8  # 2 x 2 points x 2 seeds
    assert [(r.point, r.seed) for r in study.runs[:3]] == [(0, 1), (0, 2), (1, 1)]
    assert study.runs[2].params == {"scenario.scale": 1.0, "analysis.hf_ttc_threshold_s": 3.0}
    assert study.runs[0].overrides == ("scenario.duration_s=5", "scenario.scale=1.0",
                                       "analysis.hf_ttc_threshold_s=2.0", "scenario.seed=1")
    assert len({r.run_id for r in study.runs}) == 8


def test_the_run_id_is_the_resolved_scenario(tmp_path):
    one = load_study(study_file(tmp_path, '[grid]\n"scenario.scale" = [1, 0.5]\n'))
    other = tmp_path / "b"
    other.mkdir()
    same = load_study(study_file(other, '[set]\n"analysis.interval_s" = 0.5\n[grid]\n"scenario.scale" = [1.0, 0.5]\n'))
    assert [r.run_id for r in one.runs] == [r.run_id for r in same.runs]  # 1 == 1.0; 0.5 s is the default
    changed = load_study(study_file(other, '[set]\n"analysis.interval_s" = 1.0\n[grid]\n"scenario.scale" = [1.0]\n'))
    assert not {r.run_id for r in changed.runs} & {r.run_id for r in one.runs}


@pytest.mark.parametrize("text,needle", [
    ('[grid]\n"scenario.scale" = 0.5\n', "grid.scenario.scale must be a non-empty list"),
    ('[grid]\n"scenario.scale" = [0.5, 0.5]\n', "repeats a value"),
    ('[grid]\n"scenario.seed" = [1, 2]\n', "give the replication seeds as study.seeds"),
    ('[set]\nseed = 3\n', "give the replication seeds as study.seeds"),
    ('[grid]\n"analysis.no_such_key" = [1]\n', "no_such_key"),
    ('[grid]\n"scenario.scale" = [0.0]\n', "scenario.scale = 0.0 is out of range"),
    ('[set]\nwhen = 2026-12-13\n', "is not a number, boolean, string or list"),
])
def test_bad_study_files_name_file_and_key(tmp_path, text, needle):
    path = study_file(tmp_path, text)
    with pytest.raises(UserError) as err:
        load_study(path)
    assert needle in str(err.value) and str(path) in str(err.value) and "\n" not in str(err.value)


def test_duplicate_seeds_and_a_folder_as_study_file(tmp_path):
    path = tmp_path / "study_y.toml"
    path.write_text('[study]\nscenario = "free"\nseeds = [1, 1]\n')
    with pytest.raises(UserError, match="study.seeds repeats a value"):
        load_study(path)
    with pytest.raises(UserError, match="cannot read"):
        load_study(tmp_path)
    path.write_text("grid = 3\n" + HEAD)  # a top-level key, not a table
    with pytest.raises(UserError, match=r"\[grid\] must be a table"):
        load_study(path)


def fake_run(folder, complete: bool, conflicts: int, hours: float):
    """A run folder as `sumo-ai2 run` leaves it: summary.json, network.parquet, and (empty) conflict and HF-TTC
    tables written by the run's own writers."""
    folder.mkdir(parents=True)
    (folder / "summary.json").write_text(json.dumps(
        {"complete": complete, "vehicles": 10, "simulated_s": 60.0, "wall_s": 1.0, "conflicts": conflicts,
         "extra": {"hfttc_rows": 0}}))
    write_conflicts([], folder / "conflicts.parquet", folder / "conflicts.csv")
    with HfttcParquetWriter(folder / "hfttc.parquet"):
        pass
    net = pd.DataFrame({"edge": ["e"], "lane": ["e_0"], "vehicle_seconds": [hours * 3600.0],
                        "conflicts": [conflicts], "conflicts_rear_end": [conflicts], "conflicts_lane_change": [0],
                        "conflicts_crossing": [0], "tet_s": [2.0 * conflicts], "tit_s2": [0.0],
                        "expected_tet_s": [0.0]})
    write_parquet(folder / "network.parquet", net, NETWORK_FORMAT)


def test_points_compare_each_grid_point_with_the_base(tmp_path):
    study = load_study(study_file(tmp_path, '[grid]\n"scenario.scale" = [1.0, 1.2]\n'))
    runs_dir = tmp_path / "out" / "runs"
    counts = {(0, 1): (10, 2.0), (0, 2): (12, 2.0), (1, 1): (30, 2.5), (1, 2): (36, 2.0)}
    for r in study.runs:
        fake_run(runs_dir / r.run_id, True, *counts[(r.point, r.seed)])
    fake_run(runs_dir / "run-unrelated", True, 99, 1.0)  # not in the plan: ignored
    runs = runs_frame(study, runs_dir)
    assert len(runs) == 4 and list(runs["conflicts_per_veh_h"]) == [5.0, 6.0, 12.0, 18.0]
    points = points_frame(study, runs)
    base, high = points.iloc[0], points.iloc[1]
    assert (base["runs"], base["conflicts_per_veh_h_mean"]) == (2, 5.5)
    assert high["conflicts_per_veh_h_sd"] == pytest.approx(np.std([12.0, 18.0], ddof=1))
    assert high["conflicts_ratio_to_base"] == pytest.approx(15.0 / 5.5)
    assert high["p_vs_base"] == pytest.approx(sps.ttest_ind([12.0, 18.0], [5.0, 6.0], equal_var=False).pvalue)
    assert np.isnan(base["p_vs_base"]) and high["tet_s_per_veh_h_mean"] == pytest.approx(2 * 15.0)


def test_an_incomplete_run_is_not_finished(tmp_path):
    fake_run(tmp_path / "a", False, 3, 1.0)
    fake_run(tmp_path / "b", True, 3, 1.0)
    assert not run_complete(tmp_path / "a") and run_complete(tmp_path / "b")
    assert not run_complete(tmp_path / "missing")


def test_the_shipped_study_plans():
    from sumo_ai2.paths import repo_root

    study = load_study(repo_root() / "analyzer" / "study_demand.toml")
    assert study.name == "demand" and len(study.runs) == 9 and study.workers == 2
    assert study.runs[0].params == {"scenario.scale": 1.0} and {r.seed for r in study.runs} == {1, 2, 3}
