"""A user's own .sumocfg: its seed, a warm-up chosen from the run, its outputs in the run folder, its name."""

import json

import pytest

from sumo_ai2.run.runner import WARMUP_GROWTH, WARMUP_MAX_S, WARMUP_MIN_S
from sumo_ai2.analysis.scenario import load_scenario
from sumo_ai2.cli import main
from sumo_ai2.paths import repo_root

ROUTES = repo_root() / "routes"


def user_cfg(folder, name="run.sumocfg", seed=5, step="0.2", outputs='<tripinfo-output value="trips.xml"/>'):
    folder.mkdir(parents=True, exist_ok=True)
    seed_xml = f'<random_number><seed value="{seed}"/></random_number>' if seed is not None else ""
    path = folder / name
    path.write_text(f"""<configuration>
    <input>
        <net-file value="{repo_root() / 'networks/highway/highway.net.xml'}"/>
        <additional-files value="{ROUTES / 'vtypes.add.xml'}"/>
        <route-files value="{ROUTES / 'free.rou.xml'}"/>
    </input>
    <time><begin value="0"/><end value="900"/><step-length value="{step}"/></time>
    <output>{outputs}</output>
    {seed_xml}
</configuration>
""")
    return path


def test_a_generic_name_seed_and_warmup_come_from_the_configuration(tmp_path):
    cfg = user_cfg(tmp_path / "my-junction")
    sc = load_scenario(str(cfg))
    assert (sc.name, sc.seed, sc.seed_source, sc.auto_warmup) == ("my-junction", 5, "configuration", True)
    sc = load_scenario(str(cfg), ["scenario.seed=3", "warmup_s=10"])
    assert (sc.seed, sc.seed_source, sc.auto_warmup, sc.analysis.runtime.warmup_s) == (3, "scenario", False, 10.0)
    plain = load_scenario(str(user_cfg(tmp_path / "x", name="ring.sumocfg", seed=None)))
    assert (plain.name, plain.seed, plain.seed_source) == ("ring", 42, "default")


def test_shipped_scenarios_keep_their_warmup():
    sc = load_scenario("default")
    assert not sc.auto_warmup and sc.seed_source == "scenario"


def vehicle_counts(cfg, seed, until_s):
    """Vehicle counts every 10 s of a bare SUMO run of the same configuration (the independent computation)."""
    from sumo_ai2.sim.session import SumoSession
    from sumo_ai2.sim.state import FramePuller

    counts = {}
    with SumoSession(sumocfg=cfg, seed=seed, extra_args=("--tripinfo-output", "/dev/null", "--gui-settings-file", "")) as s:
        pull = FramePuller()
        for _ in range(int(round(until_s / 0.1))):
            t = s.step()
            if abs(t / 10 - round(t / 10)) < 1e-6:
                counts[int(round(t))] = len(pull().ids)
    return counts


def test_run_of_a_user_configuration(tmp_path):
    """...whose GUI settings file is missing, as in third-party scenarios shipped without it."""
    cfg = user_cfg(tmp_path / "scen")
    cfg.write_text(cfg.read_text().replace("</configuration>", '<gui_only><gui-settings-file value="gone.xml"/>'
                                                               "</gui_only></configuration>"))
    out = tmp_path / "out"
    assert main(["run", "--no-progress", "--scenario", str(cfg), "--duration", "2", "--out", str(out)]) == 0
    # SUMO's tripinfo output went into the run folder, not beside the configuration
    assert (out / "trips.xml").is_file() and not (cfg.parent / "trips.xml").exists()
    summary = json.loads((out / "summary.json").read_text())
    adapted = summary["extra"]["sumo_configuration"]
    assert summary["scenario"] == "scen" and summary["seed"] == 5
    assert adapted["seed_source"] == "configuration" and adapted["outputs_redirected"] == ["tripinfo-output"]
    assert adapted["step_length_s_configured"] == 0.2  # replaced by 0.1 s, and said so
    assert adapted["gui_settings_dropped"] is True
    drivers = summary["extra"]["drivers"]  # this configuration takes the shipped vTypes: the calibrated cars
    assert drivers["verdict"] == "partly calibrated" and 0 < drivers["calibrated_vehicles"] < drivers["vehicles"]
    chosen = summary["extra"]["warmup"]["chosen_s"]
    counts = vehicle_counts(cfg, 5, WARMUP_MAX_S)
    expected = next(t for t in sorted(counts) if t >= WARMUP_MAX_S or (
        t >= WARMUP_MIN_S and counts[t] > 0 and counts[t] <= (1 + WARMUP_GROWTH) * counts.get(t - 60, -1)))
    assert chosen == pytest.approx(expected)
    assert summary["simulated_s"] == pytest.approx(chosen + 2.0 - 0.1, abs=0.11)
