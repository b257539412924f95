"""`sumo-ai2 analyze --windows`: a recording cut into time windows on Dask workers gives the whole file's answers."""

import json
import math

import numpy as np
import pandas as pd
import pytest

from sumo_ai2.analysis.config import ConflictRule
from sumo_ai2.analysis.events import EventTracker
from sumo_ai2.cli import main
from sumo_ai2.report.network_stats import NetworkStats, NetworkStatsConfig
from sumo_ai2.run.windows import own_events, plan_windows

from test_analysis_events import obs

HF_KEY = ["time_s", "host", "ambient", "behaviour", "mode"]


@pytest.fixture(scope="module")
def windowed(incident_run, incident_settings, offline, tmp_path_factory):
    """The same analysis as ``offline`` in 4 windows on 2 workers, compared with it (``--base``)."""
    settings, warmup_s = incident_settings
    out = tmp_path_factory.mktemp("windowed") / "run"
    rc = main(["analyze", str(incident_run / "fcd.xml.gz"), "--scenario", "incident", "--begin", str(warmup_s),
               "--out", str(out), "--no-progress", "--windows", "4", "--workers", "2", "--base", str(offline),
               *settings])
    assert rc == 0
    return out


def test_four_windows_on_two_workers_give_the_same_conflicts(offline, windowed):
    """Same pairs, begins, ends and every measure of every conflict as the file analysed in one piece."""
    whole = pd.read_parquet(offline / "conflicts.parquet")
    parts = pd.read_parquet(windowed / "conflicts.parquet")
    assert len(whole) >= 5
    key = ["ego", "foe", "begin_s"]
    whole, parts = (f.sort_values(key).reset_index(drop=True) for f in (whole, parts))
    assert list(whole.columns) == list(parts.columns) and len(whole) == len(parts)
    for col in whole.columns:
        a, b = whole[col], parts[col]
        if pd.api.types.is_numeric_dtype(a):
            # P(conflict) and HF-TTC past a window's end come from scenes of only its open events' hosts: the
            # same model on a smaller batch, equal to float32 rounding (measured: 4 of 39 conflicts within
            # 1.7e-7 relative); every other measure exactly
            tol = 1e-6 if col == "max_p_conflict" or col.startswith("min_hfttc_s_") else 1e-12
            np.testing.assert_allclose(b.to_numpy(float), a.to_numpy(float), rtol=tol, atol=1e-12, err_msg=col)
        else:
            assert (a.astype(str) == b.astype(str)).all(), col
    summary = json.loads((windowed / "summary.json").read_text())
    windows = summary["extra"]["windows"]
    assert windows["count"] == 4 and windows["edges_s"][0] == 240.0
    # a window runs past its end while its events are open (the incident's queue keeps them open)
    assert max(windows["past_end_s"]) > 0


def test_windows_give_the_same_rows_exposure_and_counts(offline, windowed):
    whole = pd.read_parquet(offline / "hfttc.parquet").sort_values(HF_KEY).reset_index(drop=True)
    parts = pd.read_parquet(windowed / "hfttc.parquet").sort_values(HF_KEY).reset_index(drop=True)
    assert len(whole) > 1000
    pd.testing.assert_frame_equal(whole, parts)
    net_a = pd.read_parquet(offline / "network.parquet")
    net_b = pd.read_parquet(windowed / "network.parquet")
    pd.testing.assert_frame_equal(net_a, net_b, check_exact=False, rtol=1e-12)
    sa, sb = (json.loads((d / "summary.json").read_text()) for d in (offline, windowed))
    for k in ("vehicles", "analysis_steps", "conflicts", "simulated_s", "complete"):
        assert sa[k] == sb[k], k
    assert sa["extra"]["hfttc_rows"] == sb["extra"]["hfttc_rows"]
    ssm = (windowed / "ssm.xml").read_text()
    assert ssm.count("<conflict ") == sa["conflicts"]


def test_a_base_run_is_compared_in_the_summary_and_report(offline, windowed):
    """``--base``: the base is the same analysis in one piece, so every rate is the same on both sides."""
    against = json.loads((windowed / "summary.json").read_text())["extra"]["against_base"]
    assert against["run"] == str(offline)
    hours = pd.read_parquet(offline / "network.parquet")["vehicle_seconds"].sum() / 3600.0
    conflicts = len(pd.read_parquet(offline / "conflicts.parquet"))
    row = against["rates"]["conflicts"]
    assert row["rate_a"] == pytest.approx(conflicts / hours) and row["rate_b"] == pytest.approx(conflicts / hours)
    assert row["ratio"] == pytest.approx(1.0) and row["p"] == pytest.approx(1.0)
    assert "Against the base run" in (windowed / "report.html").read_text()


def _run_tracker(stream, claim=None):
    """Events of a tracker fed ``stream`` ({time: [observations]}, 0.5 s steps): the whole stream, or as a time
    window's analysis feeds it (from the window's start; past its end while its events are open)."""
    tracker = EventTracker(ConflictRule(merge_gap_s=1.0), claim=claim)
    out = []
    for t in sorted(stream):
        if claim is not None and t < claim[0]:
            continue
        if claim is not None and t >= claim[1] and not tracker.claims_open():
            break
        for o in stream[t]:
            tracker.observe(o, t)
        out += tracker.close_stale(t)
    return out + tracker.close_all()


def test_an_event_open_across_a_window_edge_is_owned_once():
    """Pair a-b is observed from 8 s to 14 s (one event across the edge at 10 s, which the second window sees
    from 10 s on and opens again: a copy), then again from 30 s; pair c-d from 12 s to 13 s."""
    steps = np.round(np.arange(0.0, 40.0, 0.5), 1)
    stream = {float(t): [] for t in steps}
    for t in steps:
        if 8.0 <= t <= 14.0 or 30.0 <= t <= 31.0:
            stream[float(t)].append(obs(float(t), ttc=2.0 - 0.05 * (t % 3)))
        if 12.0 <= t <= 13.0:
            stream[float(t)].append(obs(float(t), host="c", amb="d", ttc=1.5))
    whole = _run_tracker(stream)
    windows = [(0.0, 10.0), (10.0, 20.0), (20.0, math.inf)]
    per_window = [_run_tracker(stream, w) for w in windows]
    merged, copies = own_events(per_window)
    assert copies == 1  # the second window's a-b from 10 s
    assert len(whole) == 3

    def key(e):
        return (e.ego, e.foe, e.begin_s, e.end_s, e.min_ttc.value, e.min_ttc.time_s)

    assert sorted(map(key, merged)) == sorted(map(key, whole))


def test_merged_network_accumulators_equal_one_over_the_whole_run():
    """Two halves (cut inside a time bin) merged = one accumulator fed every step: vehicles counted once."""
    cfg = NetworkStatsConfig(bin_s=10.0)
    rng = np.random.default_rng(3)
    steps = []
    for t in np.arange(0.0, 30.0, 0.5):
        ids = [f"v{k}" for k in rng.choice(20, size=8, replace=False)]
        lanes = [f"e{int(i[1:]) % 2}_0" for i in ids]
        steps.append((float(t), ids, [lane[:2] for lane in lanes], lanes, rng.uniform(0.5, 6.0, 8), rng.uniform(0, 1, 8)))
    whole = NetworkStats(cfg)
    halves = [NetworkStats(cfg, keep_open=True), NetworkStats(cfg, keep_open=True)]
    for t, ids, edges, lanes, ttc, p in steps:
        whole.add_step(t, 0.5, ids, edges, lanes, ttc, p)
        halves[t >= 14.5].add_step(t, 0.5, ids, edges, lanes, ttc, p)
    merged = NetworkStats(cfg, keep_open=True)
    for h in halves:
        merged.merge(h)
    pd.testing.assert_frame_equal(merged.to_frame(), whole.to_frame(), check_exact=False, rtol=1e-12)
    pd.testing.assert_frame_equal(merged.timeline_frame(), whole.timeline_frame(), check_exact=False, rtol=1e-12)
    with pytest.raises(ValueError):
        merged.merge(whole)  # closed bins keep counts only: they cannot be merged


def test_window_edges_lie_on_the_analysis_grid():
    assert plan_windows(240.0, 265.0, 4, 0.5) == [(240.0, 246.5), (246.5, 252.5), (252.5, 259.0),
                                                 (259.0, math.inf)]
    assert plan_windows(0.0, 1.0, 4, 0.5) == [(0.0, 0.5), (0.5, math.inf)]  # no more windows than steps
    assert plan_windows(0.0, 10.0, 1, 0.5) == [(0.0, math.inf)]


@pytest.mark.parametrize("extra,needle", [
    (["--windows", "0"], "--windows 0"),
    (["--windows", "2", "--trj"], "export-trj"),
    (["--base", "/nonexistent/run"], "network.parquet"),
])
def test_bad_window_options_are_one_line_errors(incident_run, tmp_path, capsys, extra, needle):
    out = tmp_path / "run"
    rc = main(["analyze", str(incident_run / "fcd.xml.gz"), "--scenario", "incident", "--out", str(out),
               "--no-progress", *extra])
    err = capsys.readouterr().err.strip().splitlines()
    assert rc == 2 and len(err) == 1 and needle in err[0], err
    assert not out.exists()
