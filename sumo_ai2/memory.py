"""Giving freed heap memory back to the operating system during long runs, and reusing the largest arrays.

Each analysis step allocates and frees hundreds of MB of small and medium arrays (numpy, torch, Python
objects) from several threads. glibc's malloc keeps what was freed inside its arenas and only returns the
top of the main heap automatically, so a long run's resident memory (RSS) ratchets up by fragmentation even
though nothing is kept: measured on a constant-load soak (``benchmarks/bench_soak.py --scale 0.6``, about
370 vehicles), RSS rose by about 22 MB per simulated minute while ``malloc_trim(0)`` brought it back to
within a few MB of where it was. :func:`release_free_memory` calls ``malloc_trim(0)`` (glibc only; a no-op
elsewhere); the analyzer calls it every simulated minute of analysis.

Between those trims freed memory should be *reused*, not returned: by default glibc gives the top of the heap
back as soon as more than twice its (adaptive) mmap threshold is free, and serves large arrays by fresh
``mmap`` calls, so every step's temporaries come from new pages that the kernel must zero: on the default
scenario a quarter of the analysis' CPU time was system time (33 s of 118 s for 40 steps) and two processes
side by side (time windows on two workers) slowed each other by 1.4x. :func:`reuse_freed_memory` (called when
an analyzer is made) keeps freed memory in the heap (trim threshold 4 GiB, top pad 256 MiB) and puts arrays up
to 32 MiB there (glibc's largest mmap threshold), measured 118 -> 96 s wall and 33 -> 3 s system time on that
run; the trim every simulated minute still hands back what a step no longer needs. Arrays larger than that
(the predicted modes of a step) are kept from step to step in a :class:`Scratch`.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import functools

import numpy as np


@functools.cache
def _malloc_trim():
    try:
        libc = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6")
        trim = libc.malloc_trim
    except (OSError, AttributeError):  # not glibc (musl, macOS): nothing to call
        return None
    trim.argtypes, trim.restype = [ctypes.c_size_t], ctypes.c_int
    return trim


def release_free_memory() -> bool:
    """Return the free pages of every malloc arena to the OS (``malloc_trim(0)``); True if memory was released."""
    trim = _malloc_trim()
    return bool(trim(0)) if trim is not None else False


M_TRIM_THRESHOLD, M_TOP_PAD, M_MMAP_THRESHOLD = -1, -2, -3  # glibc's mallopt parameters (malloc.h)
TRIM_THRESHOLD_B, TOP_PAD_B, MMAP_THRESHOLD_B = 4 << 30, 256 << 20, 32 << 20


@functools.cache
def reuse_freed_memory() -> bool:
    """Keep freed heap memory for reuse (module docstring); once per process; True where glibc took it."""
    try:
        mallopt = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6").mallopt
    except (OSError, AttributeError):
        return False
    mallopt.argtypes, mallopt.restype = [ctypes.c_int, ctypes.c_int], ctypes.c_int
    return all(mallopt(param, value) == 1 for param, value in
               ((M_TRIM_THRESHOLD, TRIM_THRESHOLD_B - 1), (M_TOP_PAD, TOP_PAD_B), (M_MMAP_THRESHOLD, MMAP_THRESHOLD_B)))



class Scratch:
    """Large per-step arrays kept from step to step instead of allocated anew.

    An array above the mmap threshold (32 MiB) is served by a fresh ``mmap`` whose pages the kernel zeroes on
    first touch and takes back on ``free``: the default scenario's predicted modes, (S, B, N, M, 51, 2) float32
    (what the analysis step keeps, :func:`~sumo_ai2.analysis.step.analyse`), are about 65 MB a step. ``get(name, shape)`` returns an *uninitialised* array of that shape backed by the
    buffer kept under ``name``, grown by a quarter when a larger one is asked for. The caller owns the
    contents until its next ``get`` of the same name: nothing that outlives the step may keep a view of it.
    """

    def __init__(self) -> None:
        self._buffers: dict[str, np.ndarray] = {}

    def get(self, name: str, shape: tuple[int, ...], dtype=np.float64) -> np.ndarray:
        size = int(np.prod(shape))
        buf = self._buffers.get(name)
        if buf is None or buf.size < size or buf.dtype != np.dtype(dtype):
            buf = np.empty(size + size // 4, dtype)
            self._buffers[name] = buf
        return buf[:size].reshape(shape)
