"""Counterfactual branches (``sumo_ai2.sim.branches``) on a real SUMO road: shared history, the brake arm's
host follows SUMO's slowDown ramp, vehicles ahead of the host are untouched by its braking."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from sumo_ai2.data.branches import BRANCHES_KEY, branch_host_ids, read_branch_hosts
from sumo_ai2.data.simulated import load_simulated, read_metadata
from sumo_ai2.sim.branches import KEEP_FRAME_OFFSET, BranchConfig, _trim_lane_change_state

CONFIG_KW = {"first_s": 15.0, "every_s": 6.0, "hosts": 4, "spacing_m": 60.0, "x_range_m": (100.0, 2300.0)}
CONFIG = BranchConfig(**CONFIG_KW)


def _record_in_subprocess(sumocfg: Path, out: Path, duration_s: float, seed: int, config_kw: dict) -> int:
    """``record_branches`` in a fresh process: a branch recording is reproducible from process to process, but a
    second one in the same process differs from the first (libsumo keeps some state across loadState and close),
    so in this process it would depend on the order of the tests. Returns the number of hosts."""
    code = ("import sys; from pathlib import Path; from sumo_ai2.sim.branches import BranchConfig, record_branches; "
            f"print(record_branches(Path(sys.argv[1]), {duration_s!r}, {seed!r}, Path(sys.argv[2]), "
            f"BranchConfig(**{config_kw!r}), progress=False))")
    done = subprocess.run([sys.executable, "-c", code, str(sumocfg), str(out)], capture_output=True, text=True,
                          timeout=600)
    assert done.returncode == 0, done.stderr[-2000:]
    return int(done.stdout.split()[-1])


@pytest.fixture(scope="module")
def branches(scenario, tmp_path_factory):
    out = tmp_path_factory.mktemp("branches") / "branches.parquet"
    n = _record_in_subprocess(scenario["sumocfg"], out, 45.0, 3, CONFIG_KW)
    table = load_simulated(out).set_index(["track_id", "frame"]).sort_index()
    return out, n, read_branch_hosts(out), table


def _arm(table, track):
    return table.loc[track]


def test_metadata_lists_every_host_with_both_arms(branches):
    _out, n, hosts, table = branches
    assert n == len(hosts) >= 8 and hosts["branch"].nunique() >= 3
    ids = set(table.index.get_level_values(0))
    assert set(hosts["brake_id"]) <= ids and set(hosts["keep_id"]) <= ids
    assert (hosts["t0_frame"].diff().dropna().isin([0, 60])).all()  # one branch every 6 s
    assert len(branch_host_ids(hosts, (0, int(hosts["t0_frame"].min()) + 1))) == 2 * (hosts["branch"] == 0).sum()


def test_arms_share_the_history_and_keep_is_shifted(branches):
    _out, _n, hosts, table = branches
    for r in hosts.itertuples():
        brake, keep = _arm(table, r.brake_id), _arm(table, r.keep_id)
        assert list(brake.index) == list(range(r.t0_frame - 29, r.t0_frame + 51))
        assert list(keep.index) == [f + KEEP_FRAME_OFFSET for f in brake.index]
        past = slice(None, 30)
        np.testing.assert_array_equal(brake[["x_m", "y_m", "speed_mps"]].to_numpy()[past],
                                      keep[["x_m", "y_m", "speed_mps"]].to_numpy()[past])


def test_brake_arm_host_follows_the_slowdown_ramp(branches):
    """SUMO's slowDown: v(t) = v0 - (v0 - target) t / d for t <= d. Nearly every host follows it to 0.05 m/s
    (here a truck on the 4 % grade brakes slightly less than asked, so not all)."""
    _out, _n, hosts, table = branches
    worst = []
    for r in hosts.itertuples():
        speed = _arm(table, r.brake_id)["speed_mps"]
        steps = np.arange(1, min(50, int(r.duration_s * 10)) + 1)
        want = r.speed_mps - (r.speed_mps - r.target_mps) * steps / (r.duration_s * 10)
        worst.append(np.abs(speed[r.t0_frame + steps].to_numpy() - want).max())
    assert np.mean(np.asarray(worst) < 0.05) >= 0.9


def test_vehicles_ahead_of_the_host_do_not_see_its_braking(branches):
    """Vehicles ahead of a host in its lane differ between the arms by driver noise only (SUMO draws it per
    lane, so the streams part once the braking changes a lane's draws), far less than the host's own change.
    A vehicle with another braking host ahead of it in its lane (within 150 m) is left out: it reacts to that one."""
    _out, _n, hosts, table = branches
    leader_gap, host_gap = [], []
    for r in hosts.itertuples():
        t0 = table.xs(r.t0_frame, level=1)
        host = t0.loc[r.brake_id]
        host_gap.append(abs(_arm(table, r.brake_id)["x_m"].iloc[-1] - _arm(table, r.keep_id)["x_m"].iloc[-1]))
        others = t0.loc[list(hosts.loc[(hosts["branch"] == r.branch) & (hosts["brake_id"] != r.brake_id), "brake_id"])]
        others = others.loc[others["lane"] == host["lane"], "x_m"].to_numpy()
        ahead = t0[t0.index.str.endswith(f"#b{r.branch}") & (t0["lane"] == host["lane"])
                   & (t0["x_m"] > host["x_m"] + 1.0) & (t0["x_m"] < host["x_m"] + CONFIG.window_radius_m - 5.0)]
        for track in ahead.index:
            if np.any((others > ahead.loc[track, "x_m"]) & (others < ahead.loc[track, "x_m"] + 150.0)):
                continue
            brake, keep = _arm(table, track), _arm(table, track.replace(f"#b{r.branch}", f"#k{r.branch}"))
            if len(brake) == len(keep) == 80:
                leader_gap.append(abs(brake["x_m"].iloc[-1] - keep["x_m"].iloc[-1]))
    assert len(leader_gap) >= 3
    assert np.mean(leader_gap) < 0.1 * np.mean(host_gap) and np.mean(host_gap) > 5.0


def test_trim_lane_change_state(tmp_path):
    state = tmp_path / "state.xml"
    state.write_text('<v lcStateBase="1.00 2.00 3.00 4.00 5.00"/><v lcStateBase="7.00"/>')
    _trim_lane_change_state(state)
    assert state.read_text() == '<v lcStateBase="1.00 2.00 3.00"/><v lcStateBase="7.00"/>'


def test_branch_scenes_and_the_true_reaction(branches):
    """load_scenes cuts one scene per host and arm; branch_response's true change equals the table's."""
    import torch

    from sumo_ai2.predict.api import Predictor
    from sumo_ai2.predict.dataset import load_scenes
    from sumo_ai2.predict.model import HGT, HGTConfig
    from research.plan_response import branch_pairs, branch_response, followers

    out, _n, hosts, table = branches
    sset = load_scenes("sumo", str(out), None, {})
    assert sorted(sset.batch.track_ids[:, 0]) == sorted(list(hosts["brake_id"]) + list(hosts["keep_id"]))
    brake, keep = branch_pairs(sset)
    assert len(brake) == len(hosts)
    follow = followers(sset)[brake] & sset.scored.numpy()[keep]
    assert follow.any()
    want = []  # independently: the followers' last positions from the table, along the host's t0 heading
    for p, n in zip(*np.nonzero(follow)):
        host, agent = sset.batch.track_ids[brake[p], 0], sset.batch.track_ids[brake[p], n]
        t0 = int(sset.batch.t0_frame[brake[p]])
        heading = table.loc[(host, t0), "heading_rad"]
        twin = agent.rsplit("#", 1)[0] + "#k" + agent.rsplit("#", 1)[1][1:]
        d = table.loc[(agent, t0 + 50), ["x_m", "y_m"]].to_numpy(float) \
            - table.loc[(twin, t0 + 50 + KEEP_FRAME_OFFSET), ["x_m", "y_m"]].to_numpy(float)
        want.append(d[0] * np.cos(heading) + d[1] * np.sin(heading))
    torch.manual_seed(0)
    doc = branch_response(Predictor(HGT(HGTConfig(d_model=16, d_ffn=32, n_heads=2, n_layers=1, n_modes=2,
                                                  d_head_hidden=16)).eval(), {"model": {}}), sset)
    assert doc["pairs"] == len(hosts) and doc["followers"] == int(follow.sum())
    assert doc["true_change_m"] == pytest.approx(float(np.mean(want)), abs=1e-4)
    assert doc["true_change_m"] < -1.0  # followers of a braking host fall back


def test_training_adds_every_branch_scene_of_the_training_frames(branches, tmp_path, capsys):
    from sumo_ai2.cli import main

    out, _n, hosts, _table = branches
    first = int(hosts["t0_frame"].min())
    cfg = tmp_path / "cfg.toml"
    cfg.write_text(f"""
[data]
kind = "sumo"
path = "{out}"
branches_path = "{out}"
train_frames = [0, {first + 61}]
val_frames = [0, {first + 61}]
[scenes]
stride_frames = 1
""" + (Path(__file__).resolve().parents[1] / "fixtures" / "tiny_train.toml").read_text())
    # the branch table doubles as the main table here (its windows are real SUMO trajectories too)
    assert main(["train", str(cfg), "--no-progress"]) == 0
    in_frames = int((hosts["t0_frame"] < first + 61).sum())  # the first two branches (every 60 frames)
    assert f"{2 * in_frames} branch scenes" in capsys.readouterr().err and in_frames < len(hosts)


def test_cli_record_branches_errors(scenario, tmp_path, capsys):
    from sumo_ai2.cli import main

    out = tmp_path / "br.parquet"
    assert main(["record", "--branches", "--sumocfg", str(scenario["sumocfg"]), "--duration", "25",
                 "--step-length", "0.05", "--out", str(out)]) == 2
    assert "--branches records at 0.1 s steps" in capsys.readouterr().err
    # the default branches start at 60 s: a 25 s run has none, which is an error, and leaves no file
    assert main(["record", "--branches", "--sumocfg", str(scenario["sumocfg"]), "--duration", "25",
                 "--out", str(out)]) == 2
    assert "no branch host in 25 s" in capsys.readouterr().err and not out.exists()


def test_branches_must_be_more_than_a_future_apart():
    with pytest.raises(ValueError, match="every_s"):
        BranchConfig(every_s=5.0)  # a branch would have rows at the next one's t0


def test_vehicles_frozen_by_state_reloads_are_removed(tmp_path):
    """SUMO defect: after loadState a few vehicles of the shipped highway stop moving while they report their
    speed. The recorder removes them (metadata ``frozen_removed``), so no row of the table stands still at
    speed."""
    out = tmp_path / "capacity_branches.parquet"
    sumocfg = Path(__file__).resolve().parents[2] / "routes" / "capacity.sumocfg"
    _record_in_subprocess(sumocfg, out, 110.0, 8, {"hosts": 5})
    meta = json.loads(read_metadata(out)[BRANCHES_KEY])
    assert meta["frozen_removed"] > 0  # the defect shows on this recording: the guard has work to do
    table = load_simulated(out).sort_values(["track_id", "frame"])
    same = table.groupby("track_id")
    step = np.hypot(same["x_m"].diff(), same["y_m"].diff())
    frozen = (same["frame"].diff() == 1) & (step == 0) & (table["speed_mps"] > 0.5)
    assert not frozen.any(), table[frozen].head()
