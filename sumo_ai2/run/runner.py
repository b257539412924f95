"""The streaming analysis of one scenario: step SUMO, buffer histories, analyse, write as it goes.

Every SUMO step (0.1 s, forced so histories are 10 Hz) the states of all vehicles go into the bounded history
buffers and the classic measures of every close pair are evaluated (:mod:`~sumo_ai2.analysis.encounters`).
Every ``interval_s`` the hosts are analysed (:mod:`~sumo_ai2.analysis.step`), pairs in conflict feed the event
tracker, events of ended encounters are written to ``ssm.xml`` at once, distributions go to ``hfttc.parquet`` in
row groups, exposure to the network accumulator. ``summary.json`` is written at the start with
``complete: false`` and rewritten at the end; an interrupted or failed run still closes every file (valid
XML and Parquet) and keeps ``complete: false``.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

from sumo_ai2.analysis.analyzer import Analyzer, RunState
from sumo_ai2.analysis.config import Candidates, OutsideDomain
from sumo_ai2.run.live import LiveOptions, LiveRun
from sumo_ai2.run.outputs import RunOutputs
from sumo_ai2.analysis.scenario import Scenario
from sumo_ai2.clock import DT_S, HISTORY_STEPS
from sumo_ai2.analysis.sumo_ssm import compare_following, ssm_device_args
from sumo_ai2.interrupt import StopRequest
from sumo_ai2.predict.checkpoint import resolve
from sumo_ai2.predict.model_card import checkpoint_domain, domain_verdict
from sumo_ai2.predict.physics import PhysicsPredictor
from sumo_ai2.sim.driver_origin import DriverOrigins
from sumo_ai2.sim.grade import GradeMap
from sumo_ai2.sim.gui import connection_lost
from sumo_ai2.sim.leaders import LeaderReader
from sumo_ai2.sim.network_profile import profile
from sumo_ai2.sim.roads import NetworkRoads
from sumo_ai2.sim.session import SumoSession
from sumo_ai2.sim.signals import SignalReader
from sumo_ai2.sim.vtype_limits import VTypeLimits
from sumo_ai2.sim.state import FramePuller
from sumo_ai2.sim.sumocfg import read_sumocfg

__all__ = ["RunState", "run_scenario", "summarise", "warmup_done", "wrap_up", "domain_check"]

WARMUP_MIN_S, WARMUP_MAX_S, WARMUP_GROWTH = 60.0, 900.0, 0.02


def warmup_done(counts: dict[int, int], t: float, vehicles: int) -> bool:
    """The automatic warm-up's rule (a bare ``.sumocfg`` without ``warmup_s``): every 10 s of simulated time the
    vehicle count is noted; the warm-up ends at the first such time t >= 60 s at which the network holds
    vehicles and at most 2 % more than 60 s before (the count stopped growing), and at 900 s at the latest."""
    if abs(t / 10.0 - round(t / 10.0)) > 1e-6:
        return t >= WARMUP_MAX_S
    counts[int(round(t))] = vehicles
    before = counts.get(int(round(t)) - 60)
    if t >= WARMUP_MAX_S:
        return True
    return t >= WARMUP_MIN_S and before is not None and vehicles > 0 and vehicles <= (1 + WARMUP_GROWTH) * before


HISTORY_LEAD_S = (HISTORY_STEPS + 1) * DT_S
"""With a fixed warm-up, vehicle states are read from this long before the analysed window only: the histories
its first step needs (3 s); earlier states are never used, and reading them costs most of a --gui run's time."""


def _loop(session, scenario, analyzer: Analyzer, state: RunState, progress, stop: StopRequest,
          origins: DriverOrigins, live: LiveRun | None = None):
    puller = FramePuller()
    leaders = LeaderReader(scenario.analysis.rule.ssm_range_m)
    duration_steps = int(round(scenario.duration_s / DT_S))
    warmup_s = None if scenario.auto_warmup else scenario.analysis.runtime.warmup_s
    n_steps = None if warmup_s is None else int(round(warmup_s / DT_S)) + duration_steps
    counts: dict[int, int] = {}  # vehicles every 10 s of the warm-up (auto warm-up)
    k = 0
    window_start = None
    while n_steps is None or k < n_steps:
        k += 1
        tic = time.perf_counter()
        if window_start is not None:
            state.window_wall_s = tic - window_start
        stop.check()  # a Ctrl-C stops here, between steps, never inside SUMO, torch or a file write
        t = session.step()
        origins.note_departed()
        if warmup_s is not None and t < warmup_s - HISTORY_LEAD_S - 1e-9:
            state.simulated_s = t
            if session.min_expected_vehicles <= 0 and t > 1.0:
                break  # the demand is over during the warm-up
            if progress is not None:
                progress(t, False)
            continue
        frame = puller()
        analyzer.buffer(frame)
        state.simulated_s = t
        if session.min_expected_vehicles <= 0 and not frame.ids and t > 1.0:
            break  # the demand is over (also during the warm-up)
        if progress is not None:
            progress(t, warmup_s is not None and t >= warmup_s - 1e-9)
        if warmup_s is None:
            if not warmup_done(counts, t, len(frame.ids)):
                continue
            warmup_s, n_steps = t, k - 1 + duration_steps
            state.warmup_s = t
            print(f"warm-up: {t:.0f} s chosen ({len(frame.ids)} vehicles; the count stopped growing"
                  f"{' or the bound was reached' if t >= WARMUP_MAX_S else ''})", file=sys.stderr)
        if t < warmup_s - 1e-9:
            continue
        if window_start is None:
            window_start, state.window_begin_s = tic, t
        if k % 10 == 0:  # persons are SUMO's, not the analysis' (said once, and in the summary)
            persons = session.person_count
            if persons > state.persons_max:
                if state.persons_max == 0:
                    print(f"persons in the network ({persons} at {t:.0f} s): pedestrians and passengers are not "
                          "analysed (no host, no ambient vehicle)", file=sys.stderr)
                state.persons_max = persons
        analyzer.step(frame, *leaders(frame.ids))
        if live is not None:
            live.after_step(t, analyzer.tracker, state.window_begin_s, last=n_steps is not None and k == n_steps - 1,
                            present=frame.ids)  # read by the puller this step
    if window_start is not None:
        state.window_wall_s = time.perf_counter() - window_start


def domain_check(cfg, predictor, grade_map):
    """The checkpoint's training domain against the network (:func:`~sumo_ai2.predict.model_card.domain_verdict`);
    outside it, the physics-only predictor replaces the model unless ``outside_domain = "model"``. Vehicle
    classes are checked again at the end of the run (summary only)."""
    network = profile(grade_map.net)
    verdict = domain_verdict(checkpoint_domain(resolve(cfg.predictor.checkpoint)), network)
    verdict["network"] = network
    verdict["predictor"] = "model"
    if not verdict["inside"]:
        if cfg.predictor.outside_domain == OutsideDomain.PHYSICS:
            predictor, verdict["predictor"] = PhysicsPredictor(), "physics"
        what = ("ambient vehicles get physics-only constant-acceleration modes (set outside_domain='model' to use "
                "it anyway)" if verdict["predictor"] == "physics" else "the model is used anyway")
        print(f"outside the training domain of checkpoint {cfg.predictor.checkpoint!r}: {'; '.join(verdict['reasons'])}; "
              f"{what}", file=sys.stderr)
    return predictor, verdict


FCD_LEAD_S = 5.0
"""An fcd-output of a run starts this long before the analysed window: the histories an offline analysis needs."""


def fcd_args(path: Path, scenario: Scenario) -> tuple[str, ...]:
    """SUMO arguments for the fcd-output of a run: acceleration included, 6 decimals (SUMO's default 2 would
    round positions to 1 cm), from ``FCD_LEAD_S`` before the analysed window (from the start with an automatic
    warm-up); and beside it ``vehroutes.xml.gz``, every vehicle's route (also of those still running at the
    end), which ``sumo-ai2 analyze`` reads for the lanes ahead."""
    begin = 0.0 if scenario.auto_warmup else max(0.0, scenario.analysis.runtime.warmup_s - FCD_LEAD_S)
    routes = Path(path).with_name("vehroutes.xml.gz")
    return ("--fcd-output", str(path), "--fcd-output.acceleration", "--precision", "6",
            "--device.fcd.begin", f"{begin:g}", "--vehroute-output", str(routes), "--vehroute-output.last-route",
            "--vehroute-output.write-unfinished")


def wrap_up(analyzer: Analyzer | None, domain: dict | None, outputs: RunOutputs, state: RunState) -> None:
    """After the last step (also after an interruption): close every open encounter, check the vehicle classes
    seen against the checkpoint's domain (summary only)."""
    if analyzer is None:
        return
    analyzer.finish()
    summarise(analyzer.cfg, analyzer.classes, domain, outputs, state)


def summarise(cfg, classes: set[str], domain: dict, outputs: RunOutputs, state: RunState) -> None:
    """What :func:`wrap_up` adds to the summary: the domain verdict with the vehicle classes seen, the vehicles
    held at signals and yield lines, persons."""
    late = domain_verdict(checkpoint_domain(resolve(cfg.predictor.checkpoint)), domain["network"], classes)
    domain["reasons"] = list(dict.fromkeys(domain["reasons"] + late["reasons"]))
    domain["inside"] = domain["inside"] and late["inside"]
    domain["vehicle_classes"] = sorted(classes)
    outputs.extra["held_at_signals"] = state.held_slots  # scene slots planned to stop at a red light
    outputs.extra["held_to_yield"] = state.yield_slots  # ... at a line where they must yield (sim/signals.py)
    if state.persons_max:
        outputs.extra["persons"] = {
            "max_in_network": state.persons_max,
            "note": f"Up to {state.persons_max} persons (pedestrians, passengers) were in the network at once; "
                    "persons are not analysed: no person is a host or an ambient vehicle, and conflicts with "
                    "pedestrians are not measured."}


def live_roads(cfg, grade_map: GradeMap, domain: dict) -> NetworkRoads:
    """The road reader of a live run: the network's lanes, grade and pair relations, libsumo's routes, the
    signals (red lights read where the network has any) and the vTypes' acceleration bounds."""
    signals = SignalReader(red=bool(domain["network"]["traffic_lights"])) if cfg.horizon.signals else None
    return NetworkRoads(grade_map, cfg.selection.candidates == Candidates.NETWORK, cfg.selection.junction_foes,
                        signals=signals, accel_limits=VTypeLimits())


def _adapted(scenario: Scenario, settings) -> dict:
    """What the run took from, and changed in, the user's configuration (summary.json ``extra``)."""
    doc = {"seed": scenario.seed, "seed_source": scenario.seed_source,
           "outputs_redirected": [o for o, _ in settings.outputs if o != "output-prefix"],
           "gui_settings_dropped": settings.gui_settings}
    if settings.step_length_s is not None and abs(settings.step_length_s - DT_S) > 1e-9:
        doc["step_length_s_configured"] = settings.step_length_s
        print(f"{scenario.sumocfg}: step-length {settings.step_length_s} s replaced by {DT_S} s (the analysis "
              "needs 10 Hz histories)", file=sys.stderr)
    if settings.random_seed:
        doc["random_seed_replaced"] = True
    return doc


def stopped_by(exc: BaseException, gui: bool) -> tuple[str, BaseException | None]:
    """(``RunState.interrupted``, the error to re-raise or None) of what ended a run early: Ctrl-C, a closed
    sumo-gui window (TraCI's connection lost), or a failure."""
    if gui and connection_lost(exc):
        return "the sumo-gui window was closed", None
    if isinstance(exc, KeyboardInterrupt):
        return "interrupted by the user", None
    return f"failed: {type(exc).__name__}: {exc}", exc


def _sumo_args(scenario: Scenario, settings, out_dir: Path, sumo_ssm_file: Path | None,
               fcd_file: Path | None) -> tuple[str, ...]:
    """SUMO's extra arguments of a run: its own outputs into the run folder, SUMO's SSM device, the
    fcd-output (:func:`fcd_args`) and the demand scale, as asked."""
    extra = ssm_device_args(sumo_ssm_file, scenario.analysis) if sumo_ssm_file is not None else ()
    if fcd_file is not None:
        extra = (*extra, *fcd_args(fcd_file, scenario))
    if scenario.scale != 1.0:
        extra = (*extra, "--scale", repr(scenario.scale))
    return (*settings.run_args(Path(out_dir)), *extra)  # SUMO's own outputs land in the run folder


def run_scenario(scenario: Scenario, out_dir: Path, predictor, progress=None,
                 sumo_ssm_file: Path | None = None, fcd_file: Path | None = None,
                 base=None, live: LiveOptions | None = None) -> tuple[RunState, RunOutputs]:
    """Run and analyse ``scenario`` into ``out_dir``; returns the counters and the (closed) outputs.

    With ``sumo_ssm_file``, SUMO's own SSM device runs on every vehicle in the same simulation, writing there,
    and summary.json gets the agreement of our lane TTC with SUMO's on following conflicts.

    With ``fcd_file``, SUMO writes its fcd-output there (:func:`fcd_args`), for ``sumo-ai2 analyze``.

    With ``base`` (a :class:`~sumo_ai2.report.compare.BaseRun`), summary.json and the report compare the run's
    conflict rates with that run's.

    With ``live`` (:class:`~sumo_ai2.run.live.LiveOptions`) the run is watched in sumo-gui (:mod:`~sumo_ai2.run.live`);
    closing its window stops the run as Ctrl-C does.

    ``progress(t, analysing)`` is called after every SUMO step with the simulated time and whether the step is
    in the analysed window (:class:`~sumo_ai2.run.progress.RunProgress`).
    Ctrl-C stops the run cleanly after the current step (:class:`~sumo_ai2.interrupt.StopRequest`; a second
    Ctrl-C aborts at once): files are closed and summary.json says ``complete: false``.
    """
    cfg = scenario.analysis
    state = RunState()
    wall0 = time.perf_counter()
    settings = read_sumocfg(scenario.sumocfg)
    session = SumoSession(sumocfg=scenario.sumocfg, seed=scenario.seed, step_length_s=DT_S,
                          extra_args=_sumo_args(scenario, settings, out_dir, sumo_ssm_file, fcd_file),
                          gui=live is not None)
    outputs = RunOutputs(out_dir, scenario, cfg, base=base)
    error: BaseException | None = None
    analyzer = None
    origins = DriverOrigins()
    with StopRequest() as stop, session:  # a SUMO input error raises here, before any output file exists
        grade_map = GradeMap(session.net_file)
        outputs.set_network(session.net_file)
        outputs.extra["sumo_configuration"] = _adapted(scenario, settings)
        outputs.open(state)
        predictor, domain = domain_check(cfg, predictor, grade_map)
        outputs.extra["domain"] = domain
        try:
            analyzer = Analyzer(cfg, predictor, outputs, state, scenario.seed, live_roads(cfg, grade_map, domain))
            _loop(session, scenario, analyzer, state, progress, stop, origins,
                  LiveRun(live) if live is not None else None)
        except BaseException as exc:  # still close every file below, then re-raise
            state.interrupted, error = stopped_by(exc, gui=live is not None)
        try:  # vehicle types are read from the running simulation
            outputs.extra["drivers"] = origins.summary()
        except Exception as exc:  # noqa: BLE001 - a crashed simulation must not cost the run its outputs
            outputs.extra["drivers"] = {"error": f"{type(exc).__name__}: {exc}"}
    wrap_up(analyzer, domain if analyzer is not None else None, outputs, state)
    if sumo_ssm_file is not None and error is None:
        try:
            outputs.extra["sumo_ssm_comparison"] = compare_following(sumo_ssm_file, outputs.events)
        except Exception as exc:  # a damaged SUMO file must not cost the run its own outputs
            outputs.extra["sumo_ssm_comparison"] = {"error": f"{type(exc).__name__}: {exc}"}
    outputs.close(state, time.perf_counter() - wall0, analyzer.critical.best_first() if analyzer else [],
                  complete=state.interrupted is None)
    if error is not None:
        raise error
    return state, outputs
