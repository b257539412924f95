"""``release_free_memory``: freed heap pages go back to the OS (glibc's malloc_trim)."""

import platform
from pathlib import Path

import pytest

from sumo_ai2.memory import release_free_memory

pytestmark = pytest.mark.skipif(platform.libc_ver()[0] != "glibc", reason="malloc_trim is glibc's")


def rss_bytes() -> int:
    return int(Path("/proc/self/statm").read_text().split()[1]) * 4096


def test_fragmented_free_memory_is_returned():
    """200 MB in 64 KiB blocks (below glibc's mmap threshold, so on the heap); every fourth block is kept, so
    the freed 150 MB are holes that free() alone does not give back; malloc_trim(0) returns most of them."""
    blocks = [bytearray(b"x" * 65536) for _ in range(3200)]
    kept = blocks[::4]
    del blocks
    before = rss_bytes()
    assert release_free_memory()
    after = rss_bytes()
    assert before - after > 0.5 * 150e6
    assert len(kept) == 800
