"""The formats of a recorded trajectory file that ``sumo-ai2 analyze`` reads."""

from __future__ import annotations

from enum import StrEnum


class RecordingKind(StrEnum):
    """A trajectory file's format (``--kind``; members compare equal to their strings)."""

    FCD = "fcd"  # SUMO fcd-output, with its network
    TRJ = "trj"  # SSAM trajectory file
    NGSIM = "ngsim"  # NGSIM raw export
    HIGHD = "highd"  # HighD NN_tracks.csv
    SUMO = "sumo"  # our own Parquet recordings
