"""Giving freed heap memory back to the operating system during long runs.

Each analysis step allocates and frees hundreds of MB of small and medium arrays (numpy, torch, Python
objects) from several threads. glibc's malloc keeps what was freed inside its arenas and only returns the
top of the main heap automatically, so a long run's resident memory (RSS) ratchets up by fragmentation even
though nothing is kept: measured on a constant-load soak (``benchmarks/bench_soak.py --scale 0.6``, about
370 vehicles), RSS rose by about 22 MB per simulated minute while ``malloc_trim(0)`` brought it back to
within a few MB of where it was. :func:`release_free_memory` calls ``malloc_trim(0)`` (glibc only; a no-op
elsewhere); the analyzer calls it every simulated minute of analysis.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import functools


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
