"""Atomic file writes: a reader never sees a half-written file at the final path.

Every writer of the package (reports, checkpoints, calibration results) writes to a temporary file in the destination folder (same file
system, so :func:`os.replace` is an atomic rename) and renames it only when the content is complete.
"""

from __future__ import annotations

import contextlib
import os
import tempfile
from collections.abc import Iterator
from pathlib import Path

from sumo_ai2.errors import UserError


def temp_path_for(path: str | os.PathLike) -> Path:
    """Reserve a fresh temporary file beside ``path`` (same folder, hidden name; the folder is created). A place
    that cannot be written is a :class:`~sumo_ai2.errors.UserError` naming ``path`` (one line, exit 2)."""
    path = Path(path)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    except OSError as exc:  # a parent that is a file, a read-only or system folder: the user's --out
        raise UserError(f"{path}: cannot write there: {exc.strerror or exc}") from None
    os.close(fd)
    os.chmod(tmp, 0o644)  # mkstemp creates 0600; outputs are meant to be shared
    return Path(tmp)


@contextlib.contextmanager
def atomic_path(path: str | os.PathLike) -> Iterator[Path]:
    """Yield a temporary path beside ``path``; on success rename it onto ``path``, on error delete it.

    Example::

        with atomic_path("out/table.parquet") as tmp:
            frame.to_parquet(tmp)
    """
    path = Path(path)
    tmp = temp_path_for(path)
    try:
        yield tmp
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise
    os.replace(tmp, path)


def atomic_write_bytes(path: str | os.PathLike, data: bytes) -> None:
    """Write ``data`` to ``path`` atomically (flushed and fsynced before the rename)."""
    with atomic_path(path) as tmp:
        with open(tmp, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())


def atomic_write_text(path: str | os.PathLike, text: str, encoding: str = "utf-8") -> None:
    """Write ``text`` to ``path`` atomically."""
    atomic_write_bytes(path, text.encode(encoding))
