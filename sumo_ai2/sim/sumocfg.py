"""What a user's ``.sumocfg`` itself asks for: its seed, its time step, and the output files SUMO would write.

A SUMO configuration is XML whose elements are option names with a ``value`` attribute (grouped in sections such
as ``<random_number>``, ``<time>``, ``<output>``). Read here with lxml, entities never resolved:
- ``seed``: ``<seed value="N"/>`` (``None`` when absent; ``<random value="true"/>`` asks for a random seed,
  which a reproducible run replaces by its own: reported as ``random_seed``);
- ``step_length_s``: ``<step-length value="S"/>`` (``None`` when absent);
- ``outputs``: every output option (:data:`OUTPUT_OPTIONS`) with its file names. A run redirects each into its
  run folder (``--<option> RUN/<file name>``), so a scenario folder is never written by an analysis, and two
  runs never write the same file. Detector outputs named inside additional files (``<e1Detector file=..>``)
  are not redirected: SUMO resolves them relative to the additional file;
- ``gui_settings``: a ``<gui-settings-file>`` (section ``gui_only``). The command-line ``sumo`` still checks
  that file exists (a configuration shipped without it fails to start with "not accessible"); a run has no
  GUI, so it is dropped (``--gui-settings-file ""``).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from lxml import etree

from sumo_ai2.errors import UserError
from sumo_ai2.xmlsafe import refuse_entities

#: SUMO options that name an output file (``sumo --help``, section Output, plus the logs).
OUTPUT_OPTIONS = (
    "output-prefix", "netstate-dump", "full-output", "fcd-output", "emission-output", "battery-output",
    "elechybrid-output", "chargingstations-output", "overheadwiresegments-output", "substations-output",
    "amitran-output", "queue-output", "vtk-output", "summary-output", "person-summary-output",
    "tripinfo-output", "vehroute-output", "personroute-output", "link-output", "railsignal-block-output",
    "bt-output", "lanechange-output", "collision-output", "stop-output", "statistic-output",
    "edgedata-output", "lanedata-output", "save-state.files", "log", "message-log", "error-log",
    "device.ssm.file",
)


@dataclass(frozen=True)
class SumocfgSettings:
    """The parts of a ``.sumocfg`` a run adapts to (module docstring)."""

    seed: int | None = None
    random_seed: bool = False
    step_length_s: float | None = None
    outputs: tuple[tuple[str, str], ...] = ()
    gui_settings: bool = False

    def run_args(self, run_dir: Path) -> tuple[str, ...]:
        """SUMO arguments a run adds: the outputs redirected into ``run_dir``, GUI settings dropped."""
        return self.redirected_outputs(run_dir) + (("--gui-settings-file", "") if self.gui_settings else ())

    def redirected_outputs(self, run_dir: Path) -> tuple[str, ...]:
        """SUMO arguments writing every configured output into ``run_dir`` (same file names)."""
        args: list[str] = []
        for option, value in self.outputs:
            if option == "output-prefix":
                continue  # a prefix of the other names, not a file: dropped with them redirected
            names = [Path(v.strip()).name for v in value.split(",") if v.strip()]
            if names:
                args += [f"--{option}", ",".join(str(run_dir / n) for n in names)]
        return tuple(args)


def read_sumocfg(path: Path) -> SumocfgSettings:
    """Settings of the configuration ``path`` (a clear error naming the file when it is not readable XML)."""
    refuse_entities(path, "configuration")
    try:
        root = etree.parse(str(path), etree.XMLParser(resolve_entities=False, no_network=True)).getroot()
    except (etree.XMLSyntaxError, OSError) as exc:
        raise UserError(f"configuration file {path}: {' '.join(str(exc).split())}") from None
    values = {el.tag: el.get("value") for el in root.iter() if isinstance(el.tag, str) and el.get("value")}
    seed = values.get("seed")
    step = values.get("step-length")
    try:
        seed_i = int(seed) if seed is not None else None
        step_f = float(step) if step is not None else None
    except ValueError:
        raise UserError(f"configuration file {path}: seed {seed!r} or step-length {step!r} is not a number") from None
    return SumocfgSettings(
        seed=seed_i, random_seed=values.get("random", "").lower() in ("true", "1", "yes", "on"),
        step_length_s=step_f,
        outputs=tuple((k, values[k]) for k in OUTPUT_OPTIONS if k in values),
        gui_settings="gui-settings-file" in values)
