"""Quiet access to libsumo and the SUMO installation.

``import libsumo`` prints a pyarrow-version warning to stdout; stdout carries machine-readable output in this
package, so the import happens here once, with stdout sent to stderr. ``SUMO_HOME`` is set from the
``eclipse-sumo`` wheel when the environment does not set it, so SUMO finds its XML schemas and type maps.
"""

from __future__ import annotations

import contextlib
import functools
import os
import sys
from pathlib import Path
from types import ModuleType


@functools.cache
def sumo_home() -> Path:
    """The SUMO installation directory (``$SUMO_HOME`` or the ``eclipse-sumo`` wheel's)."""
    if os.environ.get("SUMO_HOME"):
        return Path(os.environ["SUMO_HOME"])
    import sumo

    os.environ["SUMO_HOME"] = str(sumo.SUMO_HOME)
    return Path(sumo.SUMO_HOME)


def sumo_binary(name: str) -> Path:
    """Absolute path of a SUMO executable (``sumo``, ``netconvert``, ``netgenerate``, ...) of the
    ``eclipse-sumo`` wheel, the same release as libsumo. (``import libsumo`` points ``SUMO_HOME`` at the
    ``sumo-data`` package, which has no binaries, so the environment variable is not used here.)"""
    import sumo

    return Path(sumo.SUMO_HOME) / "bin" / name


_GUI = {"on": False}
"""Whether the running session is sumo-gui driven over TraCI (:func:`use_gui`)."""


def use_gui(on: bool) -> None:
    """Make :func:`libsumo` the TraCI client (``on``) or libsumo again: set by a GUI session's start and close.

    libsumo's own GUI support (``libsumo.start(["sumo-gui", ...])``) is documented as experimental; TraCI drives
    sumo-gui as a separate process with the same API, so every reader of this package works unchanged."""
    _GUI["on"] = bool(on)


def gui_active() -> bool:
    """Whether the simulation API is sumo-gui's TraCI connection."""
    return _GUI["on"]


@functools.cache
def _libsumo_module() -> ModuleType:
    sumo_home()
    with contextlib.redirect_stdout(sys.stderr):
        import libsumo as module
    return module


@functools.cache
def _traci_module() -> ModuleType:
    sumo_home()
    import traci as module

    return module


def libsumo() -> ModuleType:
    """The simulation API: the ``libsumo`` module (imported without writing to stdout), or during a GUI session
    the ``traci`` client module, whose API is the same."""
    return _traci_module() if _GUI["on"] else _libsumo_module()


def vehicle_getter(name: str):
    """The fastest callable for ``libsumo.vehicle.<name>``.

    libsumo's public ``vehicle.getX`` are Python wrappers around SWIG functions ``_libsumo.vehicle_getX``;
    calling the SWIG function directly saves one Python frame per call (about a third of a getter's cost).
    Falls back to the public wrapper when a libsumo build lacks that layout.
    """
    module = libsumo()
    if _GUI["on"]:
        return getattr(module.vehicle, name)
    raw = getattr(sys.modules.get("libsumo._libsumo"), f"vehicle_{name}", None)
    return raw if callable(raw) else getattr(module.vehicle, name)
