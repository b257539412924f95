"""Strict JSON output shared by every writer (summary.json, metrics.json, tables, compare, study plans).

JSON has no NaN or infinity: :func:`jsonable` writes NaN as ``null`` and infinities as ``"inf"`` / ``"-inf"``
(as ``summary.json`` always has), and :func:`write_json` writes atomically (temp file, then rename).
"""

from __future__ import annotations

import json
import math
import os
from pathlib import Path

from sumo_ai2.atomic import atomic_write_text
from sumo_ai2.errors import UserError


def jsonable(x: object) -> object:
    """``x`` with NaN as ``None`` and infinities as ``"inf"``/``"-inf"`` (strict JSON), dict keys as strings."""
    if isinstance(x, float) and not math.isfinite(x):
        return None if math.isnan(x) else ("inf" if x > 0 else "-inf")
    if isinstance(x, dict):
        return {str(k): jsonable(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [jsonable(v) for v in x]
    return x


def write_json(path: str | os.PathLike, doc: object) -> None:
    """Write ``doc`` as indented strict JSON (:func:`jsonable`) to ``path`` atomically."""
    atomic_write_text(path, json.dumps(jsonable(doc), indent=2, allow_nan=False) + "\n")


def check_out_path(path: Path) -> None:
    """A command's ``--out FILE`` must name a file in an existing folder: else a one-line UserError."""
    if path.is_dir() or not path.parent.is_dir():
        raise UserError(f"--out {path}: not a file path in an existing folder")


def write_json_out(path: str | os.PathLike, doc: object) -> None:
    """:func:`write_json` for a command's ``--out``: a write that fails is a one-line UserError naming it."""
    try:
        write_json(path, doc)
    except OSError as exc:
        raise UserError(f"--out {path}: cannot write ({exc.strerror or exc})") from None
