"""The output folder of one run.

By default a run writes into a new folder ``runs/<prefix>-YYYYmmdd-HHMMSS`` (a ``-2``, ``-3``... suffix when
that name is taken). An explicit folder must be empty or missing unless ``overwrite=True``. If the run fails
before it wrote any file, the folder it created is removed again, so no empty or half-made output folder is
left behind.
"""

from __future__ import annotations

import contextlib
import os
import shutil
import time
from collections.abc import Iterator
from pathlib import Path

from sumo_ai2.errors import UserError

#: Default parent folder of timestamped run folders (relative to the working directory).
DEFAULT_RUNS_ROOT = Path("runs")


def _is_temp(name: str) -> bool:
    return name.startswith(".") and name.endswith(".tmp")


def _has_output(folder: Path) -> bool:
    """True when ``folder`` holds anything other than our temporary files."""
    return any(not _is_temp(entry.name) for entry in folder.iterdir())


def _new_timestamped(root: Path, prefix: str) -> Path:
    try:
        root.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise UserError(f"{root}: cannot create the runs folder: {exc.strerror or exc}") from None
    stamp = time.strftime("%Y%m%d-%H%M%S", time.gmtime())
    for k in range(1, 1000):
        candidate = root / (f"{prefix}-{stamp}" if k == 1 else f"{prefix}-{stamp}-{k}")
        try:
            candidate.mkdir()
            return candidate
        except FileExistsError:
            continue
    raise UserError(f"{root}: could not create a new run folder named {prefix}-{stamp}-N")


def create_run_dir(
    out: str | os.PathLike | None = None,
    *,
    runs_root: str | os.PathLike = DEFAULT_RUNS_ROOT,
    prefix: str = "run",
    overwrite: bool = False,
) -> tuple[Path, bool]:
    """Create (or accept) the output folder; return ``(path, created)``.

    Args:
        out: the folder to write into; ``None`` makes a new timestamped folder under ``runs_root``.
        runs_root: parent of timestamped folders.
        prefix: name prefix of timestamped folders (e.g. the scenario name).
        overwrite: allow ``out`` to be a non-empty folder (its files are replaced one by one, atomically).

    Raises:
        UserError: ``out`` is a file, or a non-empty folder and ``overwrite`` is false.
    """
    if out is None:
        return _new_timestamped(Path(runs_root), prefix), True
    path = Path(out)
    if path.exists() and not path.is_dir():
        raise UserError(f"{path}: output path exists and is not a folder")
    if path.is_dir():
        if _has_output(path) and not overwrite:
            raise UserError(f"{path}: output folder is not empty (pass --overwrite to replace its files)")
        return path, False
    try:
        path.mkdir(parents=True)
    except OSError as exc:  # a parent that is a file, an unwritable or read-only place
        raise UserError(f"{path}: cannot create the output folder: {exc.strerror or exc}") from None
    return path, True


@contextlib.contextmanager
def run_dir(
    out: str | os.PathLike | None = None,
    *,
    runs_root: str | os.PathLike = DEFAULT_RUNS_ROOT,
    prefix: str = "run",
    overwrite: bool = False,
) -> Iterator[Path]:
    """Context manager around :func:`create_run_dir`; yields the folder to write into.

    If the body raises before any output file exists in a folder this call created, the folder (and any
    leftover temporary files) is removed. A folder that already holds output is kept: it documents the
    failed run (its ``summary.json`` says ``complete: false``).

    With ``overwrite`` and a non-empty ``out``, the run writes into a fresh hidden sibling folder that replaces
    ``out`` only when the body finishes; if it raises, ``out`` is left as it was and the partial output is
    kept beside it as ``<out>.failed-<time>`` (so a failed rerun never destroys a good earlier run).
    """
    path, created = create_run_dir(out, runs_root=runs_root, prefix=prefix, overwrite=overwrite)
    if overwrite and not created and _has_output(path):
        yield from _replace_when_done(path)
        return
    try:
        yield path
    except BaseException:
        if created and path.is_dir() and not _has_output(path):
            shutil.rmtree(path, ignore_errors=True)
        raise


def _replace_when_done(path: Path) -> Iterator[Path]:
    stamp = time.strftime("%Y%m%d-%H%M%S", time.gmtime())
    work = path.parent / f".{path.name}.new-{stamp}-{os.getpid()}"
    try:
        work.mkdir()
    except OSError as exc:
        raise UserError(f"{path.parent}: cannot write beside the output folder: {exc.strerror or exc}") from None
    try:
        yield work
    except BaseException:
        if _has_output(work):
            work.rename(path.parent / f"{path.name}.failed-{stamp}")
        else:
            shutil.rmtree(work, ignore_errors=True)
        raise
    old = path.parent / f".{path.name}.old-{stamp}-{os.getpid()}"
    path.rename(old)
    work.rename(path)
    shutil.rmtree(old, ignore_errors=True)
