"""Configuration of an analysis run: what is analysed, how, and when a pair is in conflict.

:class:`AnalysisConfig` is made of frozen parts: :class:`Selection` (hosts and their candidate ambient
vehicles), :class:`ConflictRule` (thresholds of the HF-TTC and classic conflict sets, encounters),
:class:`Horizon` (host behaviours and the extension past the 5 s horizon), :class:`OutputChoice` (what the run
writes), :class:`PredictorChoice` (checkpoint, threads, device, what to do outside its domain) and
:class:`Runtime` (analysis interval, warm-up). Field names are unique over the parts, so a scenario file or
``--set`` may name a field flat (``ttc_threshold_s``) or with its part (``rule.ttc_threshold_s``);
:meth:`AnalysisConfig.of` and :meth:`AnalysisConfig.replace` take flat names too. Every field carries its unit
and default (docs/parameters.md lists them); ranges are checked when a scenario is loaded
(:mod:`sumo_ai2.analysis.scenario`). String choices are enums (:class:`enum.StrEnum`: members compare equal to
their strings, which TOML, ``--set`` and summary.json use).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from enum import StrEnum


class Candidates(StrEnum):
    """Which vehicles within the radius can be ambient vehicles (``candidates``)."""

    NETWORK = "network"
    RADIUS = "radius"


class AmbientExtension(StrEnum):
    """How ambient modes are extended past the horizon (``ambient_extension``)."""

    LANE = "lane"
    CONTROLS = "controls"


class OutsideDomain(StrEnum):
    """What a run outside the checkpoint's training domain uses for ambient vehicles (``outside_domain``)."""

    PHYSICS = "physics"
    MODEL = "model"


class Device(StrEnum):
    """Where the predictor runs (``device``)."""

    AUTO = "auto"
    CPU = "cpu"
    CUDA = "cuda"


class Distributions(StrEnum):
    """Which pairs' per-mode rows go to hfttc.parquet (``write_distributions``)."""

    BREACH = "breach"
    ALL = "all"


def choices(kind) -> str:
    """The values of an enum for a message: 'a', 'b' or 'c'."""
    names = [repr(m.value) for m in kind]
    return names[0] if len(names) == 1 else f"{', '.join(names[:-1])} or {names[-1]}"


def _field(default, lo=None, hi=None):
    """A field with its default and its range [lo, hi] (None: unbounded), checked when a scenario is loaded; its
    meaning and unit are written once, in its class's ``Attributes:``."""
    return field(default=default, metadata={"min": lo, "max": hi})


def _enums(obj) -> None:
    """Turn a part's string choices (a test, a caller) into their enum members; ValueError names a bad value."""
    for f in dataclasses.fields(obj):
        kind = f.type if isinstance(f.type, type) else globals().get(str(f.type))
        if isinstance(kind, type) and issubclass(kind, StrEnum):
            value = getattr(obj, f.name)
            if value not in set(kind):
                raise ValueError(f"{f.name} must be {choices(kind)}, got {value!r}")
            object.__setattr__(obj, f.name, kind(value))


@dataclass(frozen=True)
class HostSelection:
    """Which vehicles are hosts (like SUMO's device assignment options). Defaults: all vehicles.

    Attributes:
        share: fraction of vehicles that are hosts, chosen by a seeded hash of the id [0..1] (default 1.0).
        ids: only these vehicle ids (default: none given, no restriction).
        edges: only vehicles currently on these edges (default: no restriction).
    """

    share: float = _field(1.0, 0.0, 1.0)
    ids: tuple[str, ...] = _field(())
    edges: tuple[str, ...] = _field(())


@dataclass(frozen=True)
class Selection:
    """Hosts and the ambient vehicles each host is analysed with.

    Attributes:
        hosts: :class:`HostSelection`.
        radius_m: ambient vehicles within this distance of the host are analysed [m] (default 60).
        max_ambient: at most this many nearest ambient vehicles per host (default 8).
        candidates: which vehicles within ``radius_m`` can be ambient vehicles: "network" (default: only those
            whose edges are related in the road network, :mod:`sumo_ai2.sim.candidates`: not the opposite
            carriageway) or "radius" (every vehicle on the host's level).
        junction_foes: two vehicles on different edges approaching the same junction are HF-TTC candidates only
            when their links through it conflict in the network's right-of-way table (default true;
            :mod:`sumo_ai2.sim.junction_links`).
        dz_max_m: vehicles more than this apart vertically are on different levels and never conflict [m]
            (default 3.0).
    """

    hosts: HostSelection = field(default_factory=HostSelection)
    radius_m: float = _field(60.0, 1.0, 500.0)
    max_ambient: int = _field(8, 1, 64)
    candidates: Candidates = _field(Candidates.NETWORK)
    junction_foes: bool = _field(True)
    dz_max_m: float = _field(3.0, 0.1, 50.0)

    def __post_init__(self):
        _enums(self)


@dataclass(frozen=True)
class ConflictRule:
    """When a pair is in conflict, and how long an encounter lasts.

    Attributes:
        hf_ttc_threshold_s: HF-TTC threshold for conflicts [s] (default 3.0, SUMO's TTC default).
        p_conflict_level: a pair is an HF-TTC conflict while P(conflict), the mean over the behaviour
            hypotheses of P(HF-TTC <= threshold) (:mod:`sumo_ai2.analysis.rule`), exceeds this (default 0.5).
        recalibrate: map P(conflict) by the checkpoint card's recalibration before the level (default true; no
            effect without one; :mod:`sumo_ai2.predict.recalibration`).
        ttc_threshold_s: an encounter is a classic conflict (SUMO's SSM device rule, evaluated every 0.1 s,
            :mod:`~sumo_ai2.analysis.encounters`) while the lane TTC is under this [s] (default 3.0, SUMO's); the
            HF-TTC and classic sets are told apart by each event's ``criterion``.
        drac_threshold_mps2: ... or while the DRAC is above this [m/s^2] (default 3.0, SUMO's).
        pet_threshold_s: ... or when the measured PET is under this [s] (default 2.0, SUMO's). Each measure
            is reported as an encounter's extreme only where it passed its threshold, as the device does.
        ssm_range_m: two vehicles within this distance (or leader and follower within this gap) are in an
            encounter [m] (default 50, SUMO's device range).
        margin_long_m, margin_lat_m: added to the size-based HF-TTC thresholds [m] (default 0).
        merge_gap_s: an encounter ends when its pair has been out of range and not in conflict for longer than
            this [s] (default 1.0).
    """

    hf_ttc_threshold_s: float = _field(3.0, 0.1, 10.0)
    p_conflict_level: float = _field(0.5, 0.0, 1.0)
    recalibrate: bool = _field(True)
    ttc_threshold_s: float = _field(3.0, 0.1, 10.0)
    drac_threshold_mps2: float = _field(3.0, 0.1, 20.0)
    pet_threshold_s: float = _field(2.0, 0.1, 20.0)
    ssm_range_m: float = _field(50.0, 5.0, 500.0)
    margin_long_m: float = _field(0.0, 0.0, 10.0)
    margin_lat_m: float = _field(0.0, 0.0, 5.0)
    merge_gap_s: float = _field(1.0, 0.0, 60.0)


@dataclass(frozen=True)
class Horizon:
    """The futures compared: host behaviours, their extension past the 5 s horizon, stops at signals.

    Attributes:
        behaviours: host behaviour hypotheses (default self_prediction and traditional: the dynamics-based
            behaviours whose plans beat constant velocity on both NGSIM and simulated recordings, plus the
            constant-velocity baseline; ``sumo-ai2 host-plans``). Any of :class:`~sumo_ai2.dynamics.Behaviour`:
            last_step, average, self_prediction (road-aware), traditional, and the paper forms
            last_step_held_yaw, average_held_yaw, self_prediction_path.
        extension_s: beyond-horizon extension of predicted modes past the 5 s horizon [s] (default 2).
        ambient_extension: how ambient modes are extended past the horizon: "lane" (default: along their
            vehicle's lane, keeping only the longitudinal control, :mod:`sumo_ai2.dynamics.lane_extend`; modes
            off any known lane keep their controls) or "controls" (the paper's eq. state_space_horizon: last
            acceleration and yaw rate held). Hosts always extend by their own plan.
        signals: vehicles held by a red traffic light (it shows red for their link and they can stop before
            its line at 9 m/s^2 or less), and vehicles SUMO makes yield (a minor link that is not open for them
            while a foe with the right of way approaches; networks with junction foes only), are planned and
            predicted to stop at the line instead of running into the junction (default true; live runs only;
            :mod:`sumo_ai2.sim.signals`).
    """

    behaviours: tuple[str, ...] = _field(("self_prediction", "traditional"))
    extension_s: float = _field(2.0, 0.0, 10.0)
    ambient_extension: AmbientExtension = _field(AmbientExtension.LANE)
    signals: bool = _field(True)

    def __post_init__(self):
        from sumo_ai2.dynamics import Behaviour

        if not self.behaviours or len(set(self.behaviours)) != len(self.behaviours):
            raise ValueError(f"behaviours must be a non-empty list without repeats, got {list(self.behaviours)}")
        for b in self.behaviours:
            Behaviour(b)  # ValueError names the bad value; the scenario loader turns it into a UserError
        _enums(self)

    @property
    def follows_lane(self) -> bool:
        """Whether a behaviour plans along the host's lane (the hosts' lanes ahead are needed)."""
        from sumo_ai2.dynamics import Behaviour

        return any(Behaviour(b).follows_lane for b in self.behaviours)

    @property
    def extends_along_lanes(self) -> bool:
        """Whether ambient modes are extended past the horizon along their lanes (their lanes are needed)."""
        return self.ambient_extension == AmbientExtension.LANE and self.extension_s > 0


@dataclass(frozen=True)
class OutputChoice:
    """What the run writes beyond its fixed outputs.

    Attributes:
        time_bin_s: time bin of network.parquet [s]; 0 (the default) chooses it from the analysed window: the
            largest of 1, 2, 5, 10, 15, 20, 30, 60, 120, 300 s giving at least 6 bins (10 s on a 60 s window), so
            the report's "Over time" shows the window (:func:`sumo_ai2.run.outputs.time_bin_s`).
        severity_s: TTC severity bins of network.parquet, SSAM's [s] (default 0.5, 1.0, 1.5).
        critical_pairs: number of most critical pairs plotted in report.html (default 5).
        write_distributions: which pairs' per-mode rows go to hfttc.parquet: "breach" (any mode breaches
            within the horizon; default) or "all".
        gzip_ssm: write ``ssm.xml.gz`` (gzip, as SUMO writes its outputs to a ``.gz`` name) instead of
            ``ssm.xml`` (default false).
        write_trj: also write ``trajectories.trj``, every 0.1 s step of the analysed window as an SSAM 3.0
            trajectory file with z (:mod:`sumo_ai2.report.trj`; default false; ``sumo-ai2 run --trj``).
    """

    time_bin_s: float = _field(0.0, 0.0, 86400.0)
    severity_s: tuple[float, ...] = _field((0.5, 1.0, 1.5))
    critical_pairs: int = _field(5, 0, 50)
    write_distributions: Distributions = _field(Distributions.BREACH)
    gzip_ssm: bool = _field(False)
    write_trj: bool = _field(False)

    def __post_init__(self):
        _enums(self)


@dataclass(frozen=True)
class PredictorChoice:
    """The trajectory predictor of the ambient vehicles.

    Attributes:
        checkpoint: predictor checkpoint, a shipped name (highway, ngsim) or a file (default highway).
        num_threads: torch threads (the compiled kernels take the same), or 0 (default: auto,
            :func:`~sumo_ai2.threads.resolve_threads`: ``OMP_NUM_THREADS`` if set, e.g. by a study's workers,
            else the cores this process may use, at most 2, and then each analysis step at 2 or 1 thread,
            whichever the steps measure faster: :class:`~sumo_ai2.threads.ThreadTuner`). On 2 cores two
            threads were 1.3-1.4x faster than one while both cores were free and 1.7-2.0x slower while another
            process kept one busy; auto followed both (0.82 against 0.79 / 1.15 s per simulated second quiet,
            1.29 against 2.31 / 1.30 s loaded). The answers are the same bits at any count.
        device: where the predictor runs: "auto" (default: a CUDA GPU when torch sees one, else the CPU), "cpu"
            or "cuda".
        outside_domain: what a run outside the checkpoint's training domain does (its model card's ``domain``;
            :func:`~sumo_ai2.predict.model_card.domain_verdict`): "physics" (default: ambient vehicles get the
            physics-only constant-acceleration modes, :mod:`sumo_ai2.predict.physics`) or "model" (use the
            checkpoint anyway). Either way the run says so on stderr, in summary.json and in report.html.
    """

    checkpoint: str = _field("highway")
    num_threads: int = _field(0, 0, 64)
    device: Device = _field(Device.AUTO)
    outside_domain: OutsideDomain = _field(OutsideDomain.PHYSICS)

    def __post_init__(self):
        _enums(self)


@dataclass(frozen=True)
class Runtime:
    """When the analysis runs.

    Attributes:
        interval_s: analysis interval in simulated time [s] (default 0.5).
        warmup_s: simulated time before the first analysis step (the network fills up; vehicles seen
            before are not counted) [s] (default 0).
    """

    interval_s: float = _field(0.5, 0.1, 60.0)
    warmup_s: float = _field(0.0, 0.0, 86400.0)


@dataclass(frozen=True)
class AnalysisConfig:
    """Parameters of the streaming analysis, in parts (module docstring)."""

    selection: Selection = field(default_factory=Selection)
    rule: ConflictRule = field(default_factory=ConflictRule)
    horizon: Horizon = field(default_factory=Horizon)
    outputs: OutputChoice = field(default_factory=OutputChoice)
    predictor: PredictorChoice = field(default_factory=PredictorChoice)
    runtime: Runtime = field(default_factory=Runtime)

    @staticmethod
    def parts() -> dict[str, type]:
        """``{part name: its class}``."""
        return {f.name: f.type if isinstance(f.type, type) else globals()[f.type]
                for f in dataclasses.fields(AnalysisConfig)}

    @staticmethod
    def part_of(name: str) -> str | None:
        """The part holding the field ``name`` (flat names are unique over the parts), or None."""
        for part, cls in AnalysisConfig.parts().items():
            if name in {f.name for f in dataclasses.fields(cls)}:
                return part
        return None

    @classmethod
    def of(cls, **flat) -> AnalysisConfig:
        """A config from flat field names, e.g. ``AnalysisConfig.of(ttc_threshold_s=4.0)``."""
        return cls().replace(**flat)

    def replace(self, **flat) -> AnalysisConfig:
        """A copy with fields changed by their flat names (``dataclasses.replace`` of the parts)."""
        by_part: dict[str, dict] = {}
        for name, value in flat.items():
            part = self.part_of(name)
            if part is None:
                raise TypeError(f"AnalysisConfig has no field {name!r}")
            by_part.setdefault(part, {})[name] = value
        return dataclasses.replace(self, **{p: dataclasses.replace(getattr(self, p), **v) for p, v in by_part.items()})
