"""``summary.json``: what ran and how far it got.

Written atomically when the run starts (``complete: false``) and again at the end; a run that died leaves
the last state it wrote, with ``complete: false``.
"""

from __future__ import annotations

import dataclasses
import datetime as _dt
import importlib.metadata
import json
import os
import platform

from sumo_ai2 import __version__
from sumo_ai2.errors import UserError
from sumo_ai2.jsonio import jsonable, write_json
from sumo_ai2.records.schema import RunSummary

#: Distributions whose versions are recorded.
VERSIONED_PACKAGES = ("numpy", "scipy", "pandas", "pyarrow", "lxml", "matplotlib", "torch", "eclipse-sumo",
                      "libsumo", "sumolib")


def collect_versions() -> dict[str, str]:
    """Versions of sumo-ai2, Python and the main dependencies (without importing them)."""
    out = {"sumo-ai2": __version__, "python": platform.python_version()}
    for name in VERSIONED_PACKAGES:
        try:
            out[name] = importlib.metadata.version(name)
        except importlib.metadata.PackageNotFoundError:
            out[name] = "not installed"
    return out


def utc_now_iso() -> str:
    """Current UTC time as ISO-8601 with seconds (e.g. ``2026-12-13T06:00:00Z``)."""
    return _dt.datetime.now(_dt.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")


def summary_dict(summary: RunSummary) -> dict[str, object]:
    """The JSON object of ``summary`` (non-finite floats become ``null``/``"inf"``, as JSON has none)."""
    return jsonable({**dataclasses.asdict(summary), "written_utc": utc_now_iso()})


def write_summary(path: str | os.PathLike, summary: RunSummary) -> None:
    """Write ``summary.json`` atomically (pretty-printed, keys in field order)."""
    write_json(path, summary_dict(summary))


def read_summary(path: str | os.PathLike) -> RunSummary:
    """Read a ``summary.json`` back; raises :class:`UserError` naming the file or field when malformed."""
    try:
        with open(path, encoding="utf-8") as f:
            data = json.load(f)
    except (OSError, json.JSONDecodeError) as exc:
        raise UserError(f"{path}: cannot read summary ({exc})") from exc
    names = {f.name for f in dataclasses.fields(RunSummary)}
    try:
        return RunSummary(**{k: v for k, v in data.items() if k in names})
    except TypeError as exc:
        raise UserError(f"{path}: malformed summary ({exc})") from exc
