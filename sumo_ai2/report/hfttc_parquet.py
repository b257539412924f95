"""``hfttc.parquet``: HF-TTC distributions, streamed in row groups.

One row per (analysis time, host, ambient, host behaviour, ambient mode) with columns
:data:`~sumo_ai2.records.schema.HFTTC_COLUMNS`: ``time_s, host, ambient, behaviour, mode, probability,
hfttc_s, hfittc_per_s``. ``hfttc_s = inf`` means the mode does not collide within the horizon
(``hfittc_per_s = 1 / hfttc_s = 0``).

Rows are buffered and written as a row group every ``row_group_rows`` rows through
:class:`pyarrow.parquet.ParquetWriter` into a temporary file that is renamed on close. If the ``with``
body raises, the buffered rows are written, the footer is closed and the file is renamed, so an
interrupted run still leaves a readable file (``summary.json`` says ``complete: false``).

Every ``MERGE_BATCHES`` buffered batches are merged into one (:meth:`HfttcParquetWriter.write_batch`): each
small batch holds Arrow's per-array objects and the NumPy arrays it wraps, about 19 KB of RSS for a step
with a pair or two (measured: 7,200 two-pair steps, an hour of 0.5 s steps in light traffic, +138 MB RSS
unmerged, +20 MB merged, for 8 MB of rows), while row groups stay ``row_group_rows`` long.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path
from types import TracebackType

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq

from sumo_ai2.atomic import temp_path_for
from sumo_ai2.records.schema import FORMAT_KEY, HFTTC_COLUMNS, HFTTC_FORMAT
from sumo_ai2.safety import distributions

#: Arrow schema of hfttc.parquet.
HFTTC_SCHEMA = pa.schema([(name, pa.type_for_alias(t)) for name, t in HFTTC_COLUMNS.items()])
MERGE_BATCHES = 128


def hfttc_batch(
    time_s: float,
    host_ids: Sequence[str],
    ambient_ids: Sequence[str],
    behaviours: Sequence[str],
    probability: np.ndarray,
    hfttc_s: np.ndarray,
) -> pa.RecordBatch:
    """Flatten one analysis step's distributions into rows.

    Args:
        time_s: analysis time [s].
        host_ids, ambient_ids: (P,) ids of the P host-ambient pairs.
        behaviours: (B,) host behaviour names.
        probability: (P, B, M) mode probabilities.
        hfttc_s: (P, B, M) HF-TTC per mode [s] (``inf`` = no collision).

    Returns:
        A record batch of P * B * M rows in (pair, behaviour, mode) order.
    """
    prob = np.asarray(probability, dtype=np.float64)
    ttc = np.asarray(hfttc_s, dtype=np.float64)
    p, b = len(host_ids), len(behaviours)
    if prob.ndim != 3 or prob.shape[:2] != (p, b) or ttc.shape != prob.shape or len(ambient_ids) != p:
        raise ValueError(
            f"expected probability and hfttc_s of shape ({p}, {b}, M) for {p} pairs and {b} behaviours, "
            f"got {prob.shape} and {ttc.shape} with {len(ambient_ids)} ambient ids"
        )
    m = prob.shape[2]
    ittc = distributions.hf_ittc(ttc)
    pair = pa.array(np.repeat(np.arange(p), b * m))  # row -> pair index
    behaviour = pa.array(np.tile(np.repeat(np.arange(b), m), p))  # row -> behaviour index
    columns = [
        pa.array(np.full(p * b * m, float(time_s))),
        pa.array(list(host_ids), pa.string()).take(pair),
        pa.array(list(ambient_ids), pa.string()).take(pair),
        pa.array(list(behaviours), pa.string()).take(behaviour),
        pa.array(np.tile(np.arange(m, dtype=np.int16), p * b)),
        pa.array(prob.reshape(-1)),
        pa.array(ttc.reshape(-1)),
        pa.array(ittc.reshape(-1)),
    ]
    return pa.RecordBatch.from_arrays(columns, schema=HFTTC_SCHEMA)


class HfttcParquetWriter:
    """Stream HF-TTC rows into ``hfttc.parquet``.

    Example::

        with HfttcParquetWriter(run / "hfttc.parquet") as out:
            out.write(time_s, hosts, ambients, behaviours, probability, hfttc_s)
    """

    def __init__(self, path: str | os.PathLike, *, row_group_rows: int = 262_144, source: str = "sumo-ai2"):
        if row_group_rows < 1:
            raise ValueError("row_group_rows must be >= 1")
        self.path = Path(path)
        self.rows = 0
        self.row_group_rows = row_group_rows
        self._source = source
        self._buffer: list[pa.RecordBatch] = []
        self._buffered = 0
        self._tmp: Path | None = None
        self._writer: pq.ParquetWriter | None = None

    def open(self) -> HfttcParquetWriter:
        """Create the temporary file with the schema and file metadata."""
        meta = {FORMAT_KEY: HFTTC_FORMAT, "source": self._source}
        self._tmp = temp_path_for(self.path)
        try:
            self._writer = pq.ParquetWriter(self._tmp, HFTTC_SCHEMA.with_metadata(meta))
        except BaseException:
            self._tmp.unlink(missing_ok=True)
            raise
        return self

    def write(self, time_s: float, host_ids: Sequence[str], ambient_ids: Sequence[str],
              behaviours: Sequence[str], probability: np.ndarray, hfttc_s: np.ndarray) -> None:
        """Append one analysis step (arguments as :func:`hfttc_batch`)."""
        self.write_batch(hfttc_batch(time_s, host_ids, ambient_ids, behaviours, probability, hfttc_s))

    def write_batch(self, batch: pa.RecordBatch) -> None:
        """Append rows that already follow :data:`HFTTC_SCHEMA`."""
        if self._writer is None:
            raise RuntimeError("HfttcParquetWriter is not open")
        if not batch.schema.equals(HFTTC_SCHEMA, check_metadata=False):
            raise ValueError(f"batch schema {batch.schema} differs from the hfttc schema")
        if batch.num_rows:
            self._buffer.append(batch)
            self._buffered += batch.num_rows
        if self._buffered >= self.row_group_rows:
            self.flush()
        elif len(self._buffer) >= MERGE_BATCHES:  # one contiguous batch instead of many small ones
            self._buffer = pa.Table.from_batches(self._buffer).combine_chunks().to_batches()

    def write_table(self, table: pa.Table) -> None:
        """Append the rows of another hfttc.parquet (e.g. a time window's, read with pyarrow)."""
        for batch in table.cast(HFTTC_SCHEMA).to_batches():
            self.write_batch(batch)

    def flush(self) -> None:
        """Write the buffered rows as one row group."""
        if self._buffer and self._writer is not None:
            self._writer.write_table(pa.Table.from_batches(self._buffer), row_group_size=self._buffered)
            self.rows += self._buffered
            self._buffer, self._buffered = [], 0

    def close(self) -> None:
        """Write what is buffered, close the footer and rename the file into place."""
        if self._writer is None:
            return
        try:
            self.flush()
        finally:
            self._writer.close()
            self._writer = None
        os.replace(self._tmp, self.path)

    def __enter__(self) -> HfttcParquetWriter:
        return self.open()

    def __exit__(self, exc_type: type | None, exc: BaseException | None, tb: TracebackType | None) -> None:
        self.close()
