"""The analysis of ``sumo-ai2 run`` on a recorded trajectory file: histories replayed from the file.

A :class:`Recording` is a file of frames (:class:`~sumo_ai2.sim.state.VehicleFrame`) with the network it was
recorded on, each vehicle's recorded route (the lanes ahead of it) and a leader search along the lanes
(:class:`~sumo_ai2.sim.frame_leaders.FrameLeaders`, SUMO's rule on recorded positions). :func:`analyze_recording`
feeds the same :class:`~sumo_ai2.analysis.analyzer.Analyzer` as a live run with it and writes the same run
folder. Frames before ``begin_s`` only fill the histories; analysis covers ``[begin_s, end_s)`` (so a recording
of a live run from before its warm-up's end analysed from the warm-up's end gives that run's analysis).

What a recording cannot give is said once, in summary.json (``source.missing``) and the report: a traffic
light's state (no vehicle is held at a red light), SUMO's own leader (recomputed from positions), a vehicle's
route beyond the file (its lanes ahead end where the recording does).
"""

from __future__ import annotations

import contextlib
import dataclasses
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from sumo_ai2.analysis.analyzer import Analyzer, RunState
from sumo_ai2.analysis.config import Candidates
from sumo_ai2.analysis.learnt_roads import LearntRoads
from sumo_ai2.analysis.scenario import Scenario
from sumo_ai2.clock import DT_S
from sumo_ai2.errors import UserError
from sumo_ai2.interrupt import StopRequest
from sumo_ai2.run.live import LiveOptions, LiveRun
from sumo_ai2.run.outputs import RunOutputs
from sumo_ai2.run.recording_kind import RecordingKind
from sumo_ai2.run.runner import domain_check, stopped_by, wrap_up
from sumo_ai2.sim.fcd import read_fcd_frames, read_vehroutes, scan_fcd, vtype_sizes
from sumo_ai2.sim.frame_leaders import FrameLeaders, HeadingLeaders
from sumo_ai2.sim.grade import GradeMap
from sumo_ai2.sim.gui_replay import GuiReplay
from sumo_ai2.sim.recorded import RecordedRoutes, check_network, mark_parked
from sumo_ai2.sim.roads import NetworkRoads
from sumo_ai2.sim.session import SumoSession


@dataclass
class Recording:
    """A trajectory file ready to analyse (module docstring).

    Attributes:
        path: the file.
        kind: its format (:class:`~sumo_ai2.run.recording_kind.RecordingKind`).
        frames: a fresh iterator over its frames (in time order, 0.1 s apart).
        net_file: the network it was recorded on (None: none; a flat road, no lanes ahead, no edge map).
        grade_map: that network read (:class:`~sumo_ai2.sim.grade.GradeMap`), or None.
        first_s, last_s: its first and last time [s].
        routes: ``(ids, current edges) -> recorded edges ahead``.
        missing: what the file cannot give (said in summary.json and the report).
        scan: an fcd-output's :func:`~sumo_ai2.sim.fcd.scan_fcd` (None for other kinds).
    """

    path: Path
    kind: RecordingKind
    frames: Callable[[], Iterator]
    net_file: Path | None
    grade_map: GradeMap | None
    first_s: float
    last_s: float
    routes: Callable | None
    missing: list[str] = field(default_factory=list)
    scan: object = None  # an fcd-output's scan (sim/fcd.py), handed to time windows' tasks


def open_fcd(path: Path, sumocfg: Path | None, network: Path | None, types: list[Path], scan=None) -> Recording:
    """An fcd-output with its network (``network``, or the ``sumocfg``'s net-file) and vehicle sizes from the
    vTypes of ``types`` and the ``sumocfg``'s route and additional files. ``scan``: the file's
    :func:`~sumo_ai2.sim.fcd.scan_fcd`, when it was made already (a time window's task)."""
    if not path.is_file():
        raise UserError(f"{path}: trajectory file not found")
    files = list(types)
    if sumocfg is not None:
        if not sumocfg.is_file():
            raise UserError(f"{sumocfg}: SUMO configuration not found")
        session = SumoSession(sumocfg=sumocfg)
        files += [p for p, role in session.input_files() if role in ("route", "additional")]
        network = network or session.net_file
    if network is None:
        raise UserError(f"{path}: an fcd-output needs its network: give --network NET.net.xml, --sumocfg CFG or "
                        "--scenario NAME")
    sizes = vtype_sizes(files)
    scan = scan or scan_fcd(path, step_s=DT_S)  # times and steps checked before any output is written
    if scan.steps == 0:
        raise UserError(f"{path}: no <timestep> element: not an fcd-output file")
    missing = ["traffic-light states (no vehicle is held at a red light)",
               "SUMO's own leaders (found again from the recorded lane positions)",
               "routes beyond the file (a vehicle still on the road at the end goes on straight ahead)"]
    if not types and sumocfg is None:
        missing.append("vehicle sizes (SUMO's defaults per vehicle class)")
    grade_map = GradeMap(Path(network))
    given = path.with_name("vehroutes.xml.gz")  # written beside it by `sumo-ai2 run --fcd`
    if given.is_file():
        routes = RecordedRoutes({**scan.routes, **read_vehroutes(given)}, net=grade_map.net)
        del missing[2]  # the routes are SUMO's own
    else:
        routes = RecordedRoutes(scan.routes, scan.last_ids, grade_map.net)
    return Recording(path=path, kind=RecordingKind.FCD, frames=lambda: read_fcd_frames(path, sizes, step_s=DT_S),
                     net_file=Path(network), grade_map=grade_map, first_s=scan.first_s, last_s=scan.last_s,
                     routes=routes, missing=missing, scan=scan)


NO_NETWORK = ["a road network (flat road, no lanes ahead: behaviours keep their heading; no edge map; the "
              "predictor's training domain is not checked)",
              "SUMO's leaders (the nearest vehicle ahead with the same lane label: sim/frame_leaders.py)",
              "traffic-light states (no vehicle is held at a red light)"]


def open_trj(path: Path) -> Recording:
    """An SSAM ``.trj`` (1.04 or 3.0, either byte order, feet or metres), read whole; no network."""
    from sumo_ai2.report.trj import read_trj, trj_frames, trj_names

    if not path.is_file():
        raise UserError(f"{path}: trajectory file not found")
    trj = read_trj(path)
    if not len(trj.times_s):
        raise UserError(f"{path}: no time step: nothing to analyse")
    names = trj_names(path)  # our own writer's side table: the original vehicle and edge names
    list(trj_frames(trj, path, step_s=DT_S))  # the time steps checked before any output is written
    missing = NO_NETWORK + ["vehicle classes (from the length: over 7 m a truck)"]
    if not trj.with_z:
        missing.append("elevation (one level)")
    return Recording(path=path, kind=RecordingKind.TRJ, frames=lambda: trj_frames(trj, path, step_s=DT_S, names=names),
                     net_file=None,
                     grade_map=None, first_s=float(trj.times_s[0]), last_s=float(trj.times_s[-1]), routes=None,
                     missing=missing)


def open_table(path: Path, kind: str) -> Recording:
    """A trajectory table (NGSIM raw export, HighD ``NN_tracks.csv``, our Parquet recordings); no network."""
    from sumo_ai2.data.trajectories import load_trajectories
    from sumo_ai2.sim.recorded import table_frames

    if not path.is_file():
        raise UserError(f"{path}: trajectory file not found")
    table = load_trajectories(kind, path)
    if not len(table):
        raise UserError(f"{path}: no trajectory rows: nothing to analyse")
    missing = list(NO_NETWORK) + (["elevation (one level)"] if not table["z_m"].any() else [])
    return Recording(path=path, kind=kind, frames=lambda: table_frames(table), net_file=None, grade_map=None,
                     first_s=float(table["t_s"].min()), last_s=float(table["t_s"].max()), routes=None,
                     missing=missing)


def open_recording(path: Path, kind: RecordingKind, sumocfg: Path | None = None, network: Path | None = None,
                   types=(), scan=None) -> Recording:
    """The recording ``path`` of format ``kind`` (:func:`open_fcd` with its network and vehicle types,
    :func:`open_trj` or :func:`open_table`)."""
    if kind == RecordingKind.FCD:
        return open_fcd(path, sumocfg, network, list(types), scan=scan)
    if kind == RecordingKind.TRJ:
        return open_trj(path)
    return open_table(path, kind)


def prepare(rec: Recording, scenario: Scenario, outputs, predictor, state: RunState, begin_s: float, end_s: float,
            window: tuple[float, float] | None = None):
    """The analyzer of ``rec`` writing into ``outputs``, and its leader search: ``(analyzer, leaders, domain)``
    (``window``: one time window of the analysis, :class:`~sumo_ai2.analysis.analyzer.Analyzer`)."""
    cfg = scenario.analysis
    grade_map = rec.grade_map
    outputs.extra["source"] = {"kind": rec.kind, "file": str(rec.path),
                               "network": None if rec.net_file is None else str(rec.net_file),
                               "begin_s": begin_s, "end_s": end_s, "missing": rec.missing}
    search_m = max(100.0, cfg.rule.ssm_range_m)
    if grade_map is not None:
        outputs.set_network(rec.net_file)
        predictor, domain = domain_check(cfg, predictor, grade_map)
        leaders = FrameLeaders(grade_map, rec.routes, search_m=search_m)
        roads = NetworkRoads(grade_map, cfg.selection.candidates == Candidates.NETWORK, cfg.selection.junction_foes,
                             routes=rec.routes)
    else:  # the road type is unknown: the model is used as asked (said in source.missing)
        domain = {"inside": True, "reasons": [], "network": {}, "predictor": "model", "checked": False}
        roads = LearntRoads()  # along the road directions learnt from the traffic
        leaders = HeadingLeaders(search_m=search_m, direction=roads.lanes.direction)
    outputs.extra["domain"] = domain
    analyzer = Analyzer(cfg, predictor, outputs, state, scenario.seed, roads, window=window)
    return analyzer, leaders, domain


def replay(rec: Recording, analyzer: Analyzer, leaders, outputs, state: RunState, begin_s: float, end_s: float,
           progress=None, live: LiveOptions | None = None) -> BaseException | None:
    """Feed the frames of ``rec`` to ``analyzer``: before ``begin_s`` the histories only, then the analysis (in
    a time window: the encounters only up to its start, and on past its end until its events have closed).
    With ``live``, each analysed frame is shown in sumo-gui (:class:`~sumo_ai2.sim.gui_replay.GuiReplay`) with
    the analysis drawn over it (:mod:`~sumo_ai2.run.live`). Returns the failure that stopped it (None: none, or
    Ctrl-C or a closed sumo-gui window, said in ``state.interrupted``); bad input found before any output is
    raised."""
    with contextlib.ExitStack() as stack:
        stage = stack.enter_context(GuiReplay(rec.net_file, begin_s)) if live is not None else None
        return _feed(rec, analyzer, leaders, outputs, state, begin_s, end_s, progress,
                     None if stage is None else (stage, LiveRun(live)))


def _feed(rec: Recording, analyzer: Analyzer, leaders, outputs, state: RunState, begin_s: float, end_s: float,
          progress, shown) -> BaseException | None:
    """:func:`replay`'s loop; ``shown``: (the sumo-gui stage, the live view's feed) or None."""
    grade_map = rec.grade_map
    lo, hi = analyzer.window if analyzer.window is not None else (begin_s, np.inf)
    checked = False
    frame = None
    with StopRequest() as stop:
        try:
            for frame in rec.frames():
                stop.check()
                t = frame.time_s
                if t >= end_s - 1e-9 or (t >= hi - 1e-9 and not analyzer.claims_open):
                    break
                if grade_map is not None:
                    rec.routes.observe(frame.ids, frame.edge_id)  # every vehicle's place on its route
                    frame = mark_parked(grade_map, frame)  # vehicles in off-road parking areas are obstacles
                if not checked and len(frame):
                    if grade_map is not None:
                        check_network(grade_map, frame, rec.path, rec.net_file)
                    outputs.open(state)
                    checked = True
                analyzer.buffer(frame)
                state.simulated_s = t
                if progress is not None:
                    progress(t)
                if t >= lo - 1e-9:
                    analyzer.step(frame, *leaders(frame))
                    if shown is not None:
                        shown[0].show(frame)
                        shown[1].after_step(t, analyzer.tracker, lo, last=False)
                elif t >= begin_s - 1e-9:
                    analyzer.classic_step(frame, *leaders(frame))
            if shown is not None and frame is not None:
                shown[1].final()
                shown[0].show(frame)  # sumo-gui writes a screenshot when it draws the next step
        except BaseException as exc:  # bad input found before any output (no folder is left) or a failure
            if not checked:
                raise
            state.interrupted, error = stopped_by(exc, gui=shown is not None)
            return error
    if not checked:
        raise UserError(f"{rec.path}: no vehicle before {end_s:g} s: nothing to analyse")
    return None


def analyze_recording(rec: Recording, scenario: Scenario, out_dir: Path, predictor, begin_s: float, end_s: float,
                      progress=None, base=None, live: LiveOptions | None = None) -> tuple[RunState, RunOutputs]:
    """Analyse the frames of ``rec`` with times in ``[begin_s, end_s)`` into ``out_dir`` (module docstring);
    earlier frames fill the histories. Ctrl-C stops cleanly after the current frame, as in a live run. ``base``:
    a run to compare with (:func:`~sumo_ai2.run.runner.run_scenario`)."""
    state = RunState()
    wall0 = time.perf_counter()
    outputs = RunOutputs(out_dir, scenario, scenario.analysis, base=base)
    analyzer, leaders, domain = prepare(rec, scenario, outputs, predictor, state, begin_s, end_s)
    error = replay(rec, analyzer, leaders, outputs, state, begin_s, end_s, progress, live)
    wrap_up(analyzer, domain, outputs, state)
    outputs.close(state, time.perf_counter() - wall0, analyzer.critical.best_first(),
                  complete=state.interrupted is None)
    if error is not None:
        raise error
    return state, outputs


def recording_scenario(base: Scenario, rec: Recording, begin_s: float, end_s: float) -> Scenario:
    """The scenario record of an offline analysis (summary.json): the file's name, the analysed span."""
    return dataclasses.replace(base, name=rec.path.name.split(".")[0], duration_s=end_s - begin_s,
                               auto_warmup=False, sumocfg=rec.path)


__all__ = ["Recording", "analyze_recording", "open_fcd", "open_recording", "open_table", "open_trj", "prepare", "recording_scenario",
           "replay"]
