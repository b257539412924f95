"""The files of one run, opened at the start and closed (valid) whatever happens.

``ssm.xml`` and ``hfttc.parquet`` stream as the run goes; conflict events are kept (they are few: one per
pair encounter) to write ``conflicts.parquet``/``.csv`` and the network counts at the end; ``summary.json``
is written at the start (``complete: false``) and at the end.
"""

from __future__ import annotations

import dataclasses
import html
from pathlib import Path

import numpy as np

from sumo_ai2.clock import DT_S
from sumo_ai2.errors import UserError
from sumo_ai2.predict.checkpoint import resolve
from sumo_ai2.predict.model_card import card_path, load_card
from sumo_ai2.report.compare import against_base, records
from sumo_ai2.report.crash_card import crash_card
from sumo_ai2.report.hfttc_parquet import HfttcParquetWriter
from sumo_ai2.report.driver_card import load_record
from sumo_ai2.report.html_report import write_report
from sumo_ai2.report.network_stats import NetworkStats, NetworkStatsConfig
from sumo_ai2.records.schema import CLASSIC_SET, HF_SET, NETWORK_FORMAT, Criterion, RunSummary
from sumo_ai2.report.ssm_xml import SsmXmlWriter
from sumo_ai2.report.trj import TrjWriter
from sumo_ai2.report.summary import collect_versions, utc_now_iso, write_summary
from sumo_ai2.report.tables import write_conflicts, write_parquet
from sumo_ai2.sim.lanes import lane_shapes


NICE_BINS_S = (1.0, 2.0, 5.0, 10.0, 15.0, 20.0, 30.0, 60.0, 120.0, 300.0)
"""Time bins an automatic ``time_bin_s`` picks from [s]."""
MIN_BINS = 6
"""An automatic ``time_bin_s`` gives the analysed window at least this many bins."""


def time_bin_s(cfg, duration_s: float) -> float:
    """The network.parquet bin [s]: ``time_bin_s`` as set, or (0, automatic) the largest of :data:`NICE_BINS_S`
    that cuts the analysed window (``duration_s``) into at least :data:`MIN_BINS` bins (1 s for a short one)."""
    if cfg.outputs.time_bin_s > 0:
        return cfg.outputs.time_bin_s
    return max([b for b in NICE_BINS_S if b * MIN_BINS <= duration_s] or [NICE_BINS_S[0]])


def network_stats(cfg, duration_s: float, keep_open: bool = False) -> NetworkStats:
    """The run's network.parquet accumulator (``keep_open``: for a time window, to be merged); ``duration_s``: the
    whole analysed span (also for each time window, so that every window bins alike)."""
    return NetworkStats(NetworkStatsConfig(bin_s=time_bin_s(cfg, duration_s), ttc_star_s=cfg.rule.ttc_threshold_s,
                                           severity_ttc_s=tuple(cfg.outputs.severity_s)), keep_open=keep_open)


class RunOutputs:
    """All output files of a run in ``out_dir``."""

    def __init__(self, out_dir: Path, scenario, cfg, base=None):
        self.dir = Path(out_dir)
        self.base = base  # a BaseRun (sumo_ai2/report/compare.py) the report compares this run with, or None
        self.scenario = scenario
        self.cfg = cfg
        self.ssm = SsmXmlWriter(self.dir / ("ssm.xml.gz" if cfg.outputs.gzip_ssm else "ssm.xml"))
        self.hfttc = HfttcParquetWriter(self.dir / "hfttc.parquet")
        self.network = network_stats(cfg, scenario.duration_s)
        self.trj: TrjWriter | None = None
        self.events: list = []
        self.extra: dict = {}
        self._lanes = []
        self._started = utc_now_iso()

    def summary(self, state, wall_s: float, complete: bool) -> RunSummary:
        extra = {"sumocfg": str(self.scenario.sumocfg), "duration_s": self.scenario.duration_s,
                 "scale": self.scenario.scale,
                 "analysis": dataclasses.asdict(self.cfg), "hfttc_rows": self.hfttc.rows,
                 "conflicts_by_criterion": self.by_criterion(), **self.extra}
        if state.window_wall_s > 0 and state.window_begin_s is not None:  # warm-up and report excluded
            analysed_s = state.simulated_s - state.window_begin_s + DT_S  # steps of DT_S from window_begin_s
            extra["analysis_rate"] = {"window_wall_s": state.window_wall_s, "analysed_s": analysed_s,
                                      "wall_per_simulated_s": state.window_wall_s / analysed_s}
        if state.thread_steps:  # auto threads following the load: analysis steps at each count
            extra["threads"] = {"steps_at": state.thread_steps}
        if state.interrupted:
            extra["stopped"] = state.interrupted
        if self.scenario.auto_warmup:
            extra["warmup"] = {"chosen_s": getattr(state, "warmup_s", None), "rule": "automatic: the vehicle "
                               "count grew by at most 2 % over 60 s (bounded at 900 s)"}
        return RunSummary(scenario=self.scenario.name, seed=self.scenario.seed, versions=collect_versions(),
                          simulated_s=state.simulated_s, wall_s=wall_s, vehicles=len(state.vehicles),
                          analysis_steps=state.analysis_steps, conflicts=state.conflicts, complete=complete,
                          started_utc=self._started, extra=extra)

    def by_criterion(self) -> dict[str, int]:
        """Conflicts of the HF-TTC set and of the classic-TTC (SSAM) set, and of each criterion alone."""
        n = {c.value: sum(e.criterion == c.value for e in self.events) for c in Criterion}
        return {"hfttc_set": sum(n[c] for c in HF_SET), "classic_set": sum(n[c] for c in CLASSIC_SET), **n}

    def open(self, state) -> None:
        write_summary(self.dir / "summary.json", self.summary(state, 0.0, complete=False))
        self.ssm.open()
        self.hfttc.open()
        if self.trj is not None:
            self.trj.open()

    def set_network(self, net_file: Path) -> None:
        self._lanes = lane_shapes(net_file)
        if self.cfg.outputs.write_trj:
            xy = np.concatenate([shape for _, _, shape in self._lanes]) if self._lanes else np.zeros((1, 2))
            self.trj = TrjWriter(self.dir / "trajectories.trj", (*xy.min(axis=0), *xy.max(axis=0)))

    def write_frame(self, frame) -> None:
        """Every analysed simulation step's vehicles into ``trajectories.trj`` (with ``write_trj``)."""
        if self.trj is not None:
            self.trj.write(frame)

    def write_distributions(self, time_s, hosts, ambient, prob, hfttc) -> None:
        if len(hosts):
            self.hfttc.write(time_s, hosts, ambient, tuple(self.cfg.horizon.behaviours), prob, hfttc)

    def write_events(self, events) -> int:
        for e in events:
            self.ssm.write(e)
        self.events.extend(events)
        self.network.add_conflicts(events)
        return len(events)

    def _card(self) -> dict | None:
        """The validation card of the run's checkpoint (None when it has none or it cannot be read)."""
        try:
            return load_card(card_path(resolve(self.cfg.predictor.checkpoint)))
        except UserError:
            return None

    def _crashes(self, complete: bool) -> tuple[str, dict]:
        """The expected-crashes section and summary entry (:func:`~sumo_ai2.report.crash_card.crash_card`):
        skipped for an interrupted run (its user asked to stop; ``sumo-ai2 crashes`` estimates it later), and a
        failure of the fit costs the section, never the run's outputs."""
        if not complete:
            reason = "not estimated: the run was interrupted (sumo-ai2 crashes RUN estimates it)"
            return f"<h2>Expected crashes</h2><p>{reason}.</p>", {"verdict": reason}
        try:
            return crash_card(self.dir)
        except Exception as exc:  # noqa: BLE001 - the estimate is an addition; the run's files come first
            reason = f"no estimate ({type(exc).__name__}: {exc})"
            return f"<h2>Expected crashes</h2><p class='warn'>{html.escape(reason)}</p>", {"verdict": reason}

    def close(self, state, wall_s: float, snapshots, complete: bool) -> None:
        """Close the streams, write the tables, the report and the final summary."""
        self.ssm.close(interrupted=None if complete else KeyboardInterrupt())
        self.hfttc.close()
        if self.trj is not None:
            self.trj.close()
        conflicts = write_conflicts(self.events, self.dir / "conflicts.parquet", self.dir / "conflicts.csv")
        network = self.network.to_frame()
        write_parquet(self.dir / "network.parquet", network, NETWORK_FORMAT)
        against = None
        if self.base is not None:
            against = (str(self.base.path), against_base(self.base, network))
            self.extra["against_base"] = {"run": against[0], "rates": records(against[1])}
        crash_html, self.extra["crashes"] = self._crashes(complete)
        summary = self.summary(state, wall_s, complete)
        write_report(self.dir / "report.html", summary, conflicts, network, self.network.timeline_frame(),
                     self._lanes, snapshots, validation_card=self._card(), against_base=against,
                     driver_record=load_record(self.extra.get("drivers")), crash_html=crash_html)
        write_summary(self.dir / "summary.json", summary)
