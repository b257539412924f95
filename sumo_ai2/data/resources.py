"""Data files shipped inside the package (``sumo_ai2/resources/``)."""

from __future__ import annotations

import importlib.resources
from pathlib import Path

NGSIM_DEV_NAME = "i80-1600-carfollowing-dev.csv.xz"
"""File name of the NGSIM I-80 development subset (raw export format, xz-compressed)."""
SHIPPED_NGSIM = "shipped:ngsim-dev"
"""How a command's data argument names that subset (``ngsim:shipped:ngsim-dev``)."""


def resource_path(*parts: str) -> Path:
    """Path of a file under ``sumo_ai2/resources/``."""
    return Path(str(importlib.resources.files("sumo_ai2").joinpath("resources", *parts)))


def ngsim_dev_path() -> Path:
    """Path of the shipped NGSIM I-80 16:00-16:15 car-following subset (read it with ``load_ngsim_raw``).

    The file is the raw export's 25-column CSV (feet, 10 Hz, frames < 3900), xz-compressed; pandas
    decompresses it transparently. See ``sumo_ai2/resources/ngsim/README.md`` for the source.
    """
    return resource_path("ngsim", NGSIM_DEV_NAME)
