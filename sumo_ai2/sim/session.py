"""One libsumo simulation run: start, step, close.

libsumo keeps one simulation per process in global state, and a second ``libsumo.start()`` silently replaces
the first. :class:`SumoSession` therefore keeps a module-level record of the running session and refuses a
second start with :class:`RuntimeError`. Input files are checked before SUMO sees them (exists, well-formed
XML) and SUMO's own refusals (``libsumo.TraCIException`` / ``FatalTraCIError``, at start or later, since SUMO
reads routes incrementally) become a one-line :class:`~sumo_ai2.errors.UserError` naming the scenario's files
and carrying SUMO's message.
"""

from __future__ import annotations

import os
import sys
import tempfile
from collections.abc import Sequence
from pathlib import Path

from lxml import etree

from sumo_ai2.errors import UserError
from sumo_ai2.xmlsafe import refuse_entities
from sumo_ai2.sim._libsumo import libsumo, sumo_binary, use_gui
from sumo_ai2.sim.gui import GUI_WIDTH_PX, ViewClosed, settings_xml
from sumo_ai2.sim.state import state_time_s

GUI_WINDOW = f"{GUI_WIDTH_PX},900"
"""sumo-gui's window size of a ``gui`` session [px]."""

#: The session that currently owns libsumo in this process (None when libsumo is free).
_RUNNING: SumoSession | None = None

#: sumocfg option -> role of the files it names.
_CFG_FILE_OPTIONS = {"net-file": "network", "route-files": "route", "additional-files": "additional"}


def _one_line(text: str) -> str:
    return " ".join(text.split())


def _check_xml(path: Path, role: str) -> None:
    """Raise UserError when a SUMO input file is missing, declares XML entities or is not well-formed XML."""
    if not path.is_file():
        raise UserError(f"{role} file {path}: not found")
    refuse_entities(path, role)
    try:
        etree.parse(str(path), etree.XMLParser(resolve_entities=False, huge_tree=True))
    except etree.XMLSyntaxError as exc:
        raise UserError(f"{role} file {path}: malformed XML: {_one_line(str(exc))}") from None
    except OSError as exc:
        raise UserError(f"{role} file {path}: cannot read: {_one_line(str(exc))}") from None


def _files_of_sumocfg(cfg: Path) -> list[tuple[Path, str]]:
    """The (path, role) of every net/route/additional file a ``.sumocfg`` names (relative to its folder)."""
    root = etree.parse(str(cfg)).getroot()
    found = []
    for element in root.iter():
        role = _CFG_FILE_OPTIONS.get(element.tag if isinstance(element.tag, str) else "")
        if role is None:
            continue
        for name in (element.get("value") or "").split(","):
            if name.strip():
                found.append(((cfg.parent / name.strip()), role))
    return found


class SumoSession:
    """A SUMO run through libsumo; use as a context manager (``with SumoSession(...) as s:``).

    Args:
        sumocfg: a ``.sumocfg`` file; or give ``net`` (and ``routes``/``additional``) directly. Both may be
            given: like on SUMO's command line, explicit files replace the configuration's of that kind.
        net: the ``.net.xml`` network.
        routes: route/flow files.
        additional: additional files (detectors, vTypes, ...).
        seed: SUMO's random seed (equal seeds give identical runs); replaces the configuration's.
        step_length_s: simulation step [s]; replaces the configuration's.
        extra_args: further SUMO options, e.g. ``["--fcd-output", "f.xml", "--device.ssm.probability", "1"]``.
        gui: run sumo-gui over TraCI instead of libsumo (:mod:`~sumo_ai2.sim.gui`): started at once, closed at
            the end; closing its window raises :class:`~sumo_ai2.sim.gui.ViewClosed` from :meth:`step`.
    """

    def __init__(
        self,
        sumocfg: Path | None = None,
        net: Path | None = None,
        routes: Sequence[Path] = (),
        additional: Sequence[Path] = (),
        seed: int = 42,
        step_length_s: float = 0.1,
        extra_args: Sequence[str] = (),
        gui: bool = False,
    ) -> None:
        if sumocfg is None and net is None:
            raise UserError("a SUMO scenario needs a .sumocfg file or a network file")
        if not step_length_s > 0:
            raise UserError(f"step length {step_length_s!r} s: must be > 0")
        self.sumocfg = Path(sumocfg) if sumocfg is not None else None
        self.net = Path(net) if net is not None else None
        self.routes = tuple(Path(p) for p in routes)
        self.additional = tuple(Path(p) for p in additional)
        self.seed = int(seed)
        self.step_length_s = float(step_length_s)
        self.extra_args = tuple(str(a) for a in extra_args)
        self.gui = bool(gui)
        self._started = False
        self._error_log: Path | None = None
        self._gui_settings: Path | None = None

    # ----------------------------------------------------------------------------------------- inputs
    def input_files(self) -> list[tuple[Path, str]]:
        """Every (path, role) the run reads: the configuration, network, route and additional files."""
        files: list[tuple[Path, str]] = []
        if self.sumocfg is not None:
            _check_xml(self.sumocfg, "configuration")
            files.append((self.sumocfg, "configuration"))
            given = {"network": self.net is not None, "route": bool(self.routes),
                     "additional": bool(self.additional)}
            files.extend((p, role) for p, role in _files_of_sumocfg(self.sumocfg) if not given[role])
        if self.net is not None:
            files.append((self.net, "network"))
        files.extend((p, "route") for p in self.routes)
        files.extend((p, "additional") for p in self.additional)
        return files

    @property
    def net_file(self) -> Path:
        """The network file the run uses (from ``net`` or the configuration)."""
        for path, role in self.input_files():
            if role == "network":
                return path
        raise UserError(f"configuration file {self.sumocfg}: names no net-file")

    def command(self) -> list[str]:
        """The SUMO command line this session starts (without the error log)."""
        cmd = [str(sumo_binary("sumo-gui" if self.gui else "sumo"))]
        if self.sumocfg is not None:
            cmd += ["-c", str(self.sumocfg)]
        if self.net is not None:
            cmd += ["-n", str(self.net)]
        if self.routes:
            cmd += ["-r", ",".join(str(p) for p in self.routes)]
        if self.additional:
            cmd += ["-a", ",".join(str(p) for p in self.additional)]
        cmd += ["--seed", str(self.seed), "--step-length", repr(self.step_length_s)]
        cmd += ["--no-step-log", "true", "--verbose", "false", "--duration-log.disable", "true"]
        if self.gui:
            cmd += ["--start", "true", "--quit-on-end", "true", "--window-size", GUI_WINDOW]
        return cmd + list(self.extra_args)

    def _describe(self) -> str:
        return ", ".join(f"{role} {path}" for path, role in self.input_files())

    def _sumo_error(self, exc: Exception, when: str) -> UserError:
        message = _one_line(str(exc))
        if self._error_log is not None and self._error_log.exists():
            lines = self._error_log.read_text(errors="replace").splitlines()
            logged = _one_line(" ".join(line for line in lines if line.startswith("Error")))[:500]
            if logged and logged not in message:
                message = f"{message} {logged}".strip()
            elif not logged and message in ("Process Error", ""):  # rejected while reading its options
                message = f"{message} (SUMO's own reason is printed just above)".strip()
        return UserError(f"SUMO failed {when} ({self._describe()}): {message or 'no message'}")

    # ------------------------------------------------------------------------------------- lifecycle
    def start(self) -> SumoSession:
        """Check the inputs and start SUMO. Raises RuntimeError when libsumo already runs a simulation."""
        global _RUNNING
        if _RUNNING is None:
            use_gui(self.gui)
        ls = libsumo()
        if _RUNNING is not None or ls.isLoaded():
            owner = f" (started from {_RUNNING._describe()})" if _RUNNING is not None else ""
            raise RuntimeError(
                "libsumo already has a running simulation in this process" + owner
                + "; close it first, or run the second simulation in another process"
            )
        for path, role in self.input_files():
            _check_xml(path, role)
        handle, name = tempfile.mkstemp(prefix="sumo_ai2_errors_", suffix=".log")
        os.close(handle)
        self._error_log = Path(name)
        command = self.command() + ["--error-log", name]
        try:
            if self.gui:
                handle, settings = tempfile.mkstemp(prefix="sumo_ai2_gui_", suffix=".xml")
                os.close(handle)
                self._gui_settings = Path(settings)
                self._gui_settings.write_text(settings_xml())
                ls.start(command + ["--gui-settings-file", settings], stdout=sys.stderr)
            else:
                ls.start(command)
        except (ls.TraCIException, ls.FatalTraCIError) as exc:
            error = self._sumo_error(exc, "to start")
            self._discard_log()
            self._close_libsumo()  # a failed start leaves libsumo "loaded"
            use_gui(False)
            raise error from None
        _RUNNING = self
        self._started = True
        return self

    def step(self) -> float:
        """Advance one step; returns the time of the new vehicle states [s] (:attr:`time_s`)."""
        if not self._started:
            raise RuntimeError("SumoSession.step() before start()")
        ls = libsumo()
        try:
            ls.simulationStep()
        except (ls.TraCIException, ls.FatalTraCIError) as exc:
            if self.gui and isinstance(exc, ls.FatalTraCIError):
                self.close()
                raise ViewClosed("the sumo-gui window was closed") from None
            error = self._sumo_error(exc, f"at t = {self.time_s:.2f} s")
            self.close()
            raise error from None
        return state_time_s()

    def close(self) -> None:
        """Close SUMO (writes its outputs) and free libsumo for another session. Idempotent."""
        global _RUNNING
        if not self._started:
            return
        try:
            self._close_libsumo()
        finally:
            self._started = False
            _RUNNING = None
            self._discard_log()
            use_gui(False)

    @staticmethod
    def _close_libsumo() -> None:
        ls = libsumo()
        try:
            ls.close()
        except (ls.TraCIException, ls.FatalTraCIError):
            pass

    def _discard_log(self) -> None:
        for path in (self._error_log, self._gui_settings):
            if path is not None:
                path.unlink(missing_ok=True)
        self._error_log = self._gui_settings = None

    @property
    def running(self) -> bool:
        return self._started

    @property
    def time_s(self) -> float:
        """Time of the current vehicle states [s], as SUMO's outputs label it: libsumo's clock minus one step
        (see :func:`~sumo_ai2.sim.state.state_time_s`); -step_length_s before the first step."""
        return state_time_s() if self._started else -self.step_length_s

    @property
    def clock_s(self) -> float:
        """libsumo's clock, ``simulation.getTime()`` [s]: the time the next step will compute."""
        return float(libsumo().simulation.getTime()) if self._started else 0.0

    @property
    def person_count(self) -> int:
        """Persons (pedestrians, passengers) in the network now; 0 before the start."""
        return int(libsumo().person.getIDCount()) if self._started else 0

    @property
    def min_expected_vehicles(self) -> int:
        """Vehicles running plus still to depart; 0 when the scenario is exhausted."""
        return libsumo().simulation.getMinExpectedNumber() if self._started else 0

    def __enter__(self) -> SumoSession:
        return self.start()

    def __exit__(self, *exc_info: object) -> None:
        self.close()
