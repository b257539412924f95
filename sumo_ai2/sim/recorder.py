"""Write simulated trajectories as the package's trajectory table (Parquet, ``trajectories/1``).

Columns (one row per vehicle per 10 Hz frame): ``track_id`` (SUMO id), ``frame`` (round(t_s / 0.1)),
``t_s``, ``x_m``, ``y_m``, ``z_m`` (centre), ``heading_rad``, ``speed_mps``, ``accel_mps2``, ``length_m``,
``width_m``, ``lane`` (SUMO lane id), ``vclass`` (SUMO class). File metadata: ``sumo_ai2_format =
trajectories/1`` and ``source``.

Memory stays bounded: rows go to a temporary Parquet file in row groups as frames arrive. :meth:`close` then
sorts by (track_id, frame) in bounded memory: it cuts the sorted ids into ranges of about ``sort_chunk_rows``
rows, streams the temporary file once into one part file per range, then sorts each part in memory and
appends it to the output. The output appears (``os.replace``) only when complete. Leaving
``with TrajectoryRecorder(...)`` normally or by Ctrl-C (KeyboardInterrupt) publishes the frames recorded so
far; any other exception (a failed run) discards them, and so does a killed process: an older file at
``path`` stays untouched.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.compute as pc
import pyarrow.parquet as pq

from sumo_ai2.clock import DT_S
from sumo_ai2.errors import UserError
from sumo_ai2.sim.state import VehicleFrame

FORMAT = "trajectories/1"

SCHEMA = pa.schema(
    [("track_id", pa.string()), ("frame", pa.int64()), ("t_s", pa.float64())]
    + [(name, pa.float64()) for name in (
        "x_m", "y_m", "z_m", "heading_rad", "speed_mps", "accel_mps2", "length_m", "width_m")]
    + [("lane", pa.string()), ("vclass", pa.string())]
)


def frame_index(time_s: float) -> int | None:
    """The 10 Hz frame of a simulation time, or None when the time is not on the 10 Hz grid."""
    frame = round(time_s / DT_S)
    return frame if abs(time_s - frame * DT_S) < 1e-6 else None


class TrajectoryRecorder:
    """Collects :class:`VehicleFrame` s and writes the trajectory table to ``path`` on :meth:`close`.

    Args:
        path: output ``.parquet`` file (its folder must exist).
        source: provenance written to the file metadata (e.g. the scenario file and seed).
        row_group_rows: rows per row group (memory held before a write).
        sort_chunk_rows: rows sorted in memory at a time while closing.
    """

    def __init__(
        self, path: Path, source: str, row_group_rows: int = 200_000, sort_chunk_rows: int = 5_000_000
    ) -> None:
        self.path = Path(path)
        if not self.path.parent.is_dir():
            raise UserError(f"output file {self.path}: folder {self.path.parent} does not exist")
        self.source = str(source)
        self.row_group_rows = int(row_group_rows)
        self.sort_chunk_rows = int(sort_chunk_rows)
        self.rows = 0
        self.metadata: dict[str, str] = {}  # further file metadata (key -> text), written on close
        self._pending: list[pa.RecordBatch] = []
        self._pending_rows = 0
        self._tmp_dir = tempfile.TemporaryDirectory(prefix=".rec_", dir=self.path.parent)
        self._raw = Path(self._tmp_dir.name) / "raw.parquet"
        self._writer: pq.ParquetWriter | None = pq.ParquetWriter(self._raw, SCHEMA)

    def append(self, frame: VehicleFrame) -> bool:
        """Record a frame; frames off the 10 Hz grid are skipped (returns False)."""
        if self._writer is None:
            raise RuntimeError("TrajectoryRecorder.append() after close()")
        index = frame_index(frame.time_s)
        if index is None or len(frame) == 0:
            return index is not None
        n = len(frame)
        columns = [
            pa.array(frame.ids, pa.string()),
            pa.array(np.full(n, index, dtype=np.int64)),
            pa.array(np.full(n, index * DT_S)),
            pa.array(frame.xyz_m[:, 0]), pa.array(frame.xyz_m[:, 1]), pa.array(frame.xyz_m[:, 2]),
            pa.array(frame.heading_rad), pa.array(frame.speed_mps), pa.array(frame.accel_mps2),
            pa.array(frame.length_m), pa.array(frame.width_m),
            pa.array(frame.lane_id, pa.string()), pa.array(frame.vclass, pa.string()),
        ]
        self._pending.append(pa.RecordBatch.from_arrays(columns, schema=SCHEMA))
        self._pending_rows += n
        self.rows += n
        if self._pending_rows >= self.row_group_rows:
            self._flush()
        return True

    def _flush(self) -> None:
        if self._pending:
            self._writer.write_table(pa.Table.from_batches(self._pending, SCHEMA))
            self._pending, self._pending_rows = [], 0

    def close(self) -> Path:
        """Sort, write ``path`` atomically and remove the temporary files. Idempotent."""
        if self._writer is None:
            return self.path
        self._flush()
        self._writer.close()
        self._writer = None
        tmp = self.path.with_name(f".{self.path.name}.tmp")
        try:
            self._write_sorted(tmp)
        finally:
            tmp.unlink(missing_ok=True)
            self._tmp_dir.cleanup()
        return self.path

    def _write_sorted(self, tmp: Path) -> None:
        raw = pq.ParquetFile(self._raw)
        groups = range(raw.num_row_groups)
        parts: list[Path] = []
        if self.rows:
            ids = pa.chunked_array([raw.read_row_group(g, columns=["track_id"]).column(0) for g in groups])
            counts = pc.value_counts(ids)
            names = np.asarray(counts.field("values").to_pylist(), dtype=object)
            order = np.argsort(names.astype(str))
            names, rows_per_id = names[order], counts.field("counts").to_numpy()[order]
            part_of_id = (np.cumsum(rows_per_id) - rows_per_id) // max(self.sort_chunk_rows, 1)  # (ids,)
            lookup = pa.array(list(names), pa.string())
            parts = [Path(self._tmp_dir.name) / f"part{p}.parquet" for p in range(int(part_of_id[-1]) + 1)]
            writers = [pq.ParquetWriter(p, SCHEMA) for p in parts]
            for g in groups:
                table = raw.read_row_group(g)
                part = part_of_id[pc.index_in(table.column("track_id"), value_set=lookup).to_numpy()]
                for p in np.unique(part):
                    writers[p].write_table(table.filter(pa.array(part == p)))
            for w in writers:
                w.close()
        metadata = {k.encode(): v.encode() for k, v in self.metadata.items()}
        metadata.update({b"sumo_ai2_format": FORMAT.encode(), b"source": self.source.encode()})
        with pq.ParquetWriter(tmp, SCHEMA.with_metadata(metadata)) as out:
            for p in parts:
                table = pq.read_table(p).sort_by([("track_id", "ascending"), ("frame", "ascending")])
                out.write_table(table, row_group_size=self.row_group_rows)
            if not parts:
                out.write_table(SCHEMA.empty_table())
        os.replace(tmp, self.path)

    def __enter__(self) -> TrajectoryRecorder:
        return self

    def abort(self) -> None:
        """Discard everything recorded; ``path`` is left as it was. Idempotent."""
        if self._writer is not None:
            self._writer.close()
            self._writer = None
            self._tmp_dir.cleanup()

    def __exit__(self, exc_type: type[BaseException] | None, *exc_info: object) -> None:
        if exc_type is None or issubclass(exc_type, KeyboardInterrupt):
            self.close()
        else:
            self.abort()
