"""One entry point for every trajectory source: ``load_trajectories(kind, path)``.

The table schema itself (column names, dtypes, :func:`validate`) lives in :mod:`sumo_ai2.data.schema` and is
re-exported here. ``KIND:PATH`` strings (``sumo-ai2 evaluate --data ngsim:i80.csv``) are parsed by
:func:`parse_data_spec`.
"""

from __future__ import annotations

import enum
import os

import pandas as pd

from sumo_ai2.data.highd import load_highd
from sumo_ai2.data.ngsim import load_ngsim
from sumo_ai2.clock import DT_S
from sumo_ai2.data.schema import COLUMNS, FORMAT_KEY, FORMAT_VERSION, finalize, validate
from sumo_ai2.data.simulated import load_simulated
from sumo_ai2.errors import UserError

__all__ = [
    "COLUMNS", "DT_S", "FORMAT_KEY", "FORMAT_VERSION", "DataKind", "finalize", "load_trajectories",
    "parse_data_spec", "validate",
]


class DataKind(str, enum.Enum):
    """Trajectory sources: NGSIM raw export CSV, HighD ``NN_tracks.csv``, our Parquet (SUMO recorder)."""

    NGSIM = "ngsim"
    HIGHD = "highd"
    SUMO = "sumo"


def _kind(kind: str | DataKind) -> DataKind:
    try:
        return DataKind(str(getattr(kind, "value", kind)).strip().lower())
    except ValueError:
        known = ", ".join(k.value for k in DataKind)
        raise UserError(f"unknown data kind {kind!r} (expected one of {known})") from None


def load_trajectories(kind: str | DataKind, path: str | os.PathLike) -> pd.DataFrame:
    """Load ``path`` with the loader for ``kind`` and return a validated trajectory table.

    Args:
        kind: ``"ngsim"``, ``"highd"`` or ``"sumo"`` (case-insensitive) or a :class:`DataKind`.
        path: the file (for HighD the ``NN_tracks.csv``; its meta files are found next to it).

    Raises:
        UserError: unknown kind or any loader error.
    """
    loaders = {DataKind.NGSIM: load_ngsim, DataKind.HIGHD: load_highd, DataKind.SUMO: load_simulated}
    return validate(loaders[_kind(kind)](path), path)


def parse_data_spec(spec: str) -> tuple[DataKind, str]:
    """Split ``"KIND:PATH"`` into ``(DataKind, PATH)``; the path may itself contain ``:``.

    Raises:
        UserError: no ``:``, an empty path or an unknown kind.
    """
    kind, sep, path = spec.partition(":")
    if not sep or not path or not kind:
        raise UserError(f"bad data spec {spec!r}: expected KIND:PATH with KIND in "
                        f"{', '.join(k.value for k in DataKind)}")
    return _kind(kind), path
