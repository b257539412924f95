"""``release_free_memory``: freed heap pages go back to the OS (glibc's malloc_trim)."""

import platform
from pathlib import Path

import numpy as np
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


CHURN = """
import resource, sys
import numpy as np
from sumo_ai2.memory import reuse_freed_memory
if sys.argv[1] == "reuse":
    assert reuse_freed_memory()
faults = []
for cycle in range(5):
    before = resource.getrusage(resource.RUSAGE_SELF).ru_minflt
    arrays = [np.ones(1_000_000) for _ in range(10)]  # 10 x 8 MB, touched
    del arrays
    faults.append(resource.getrusage(resource.RUSAGE_SELF).ru_minflt - before)
print(sum(faults[2:]))
"""


def test_freed_memory_is_reused_instead_of_faulted_in_again():
    """An analysis step's pattern: many large temporaries, all freed at the end. By default glibc returns the
    freed top of the heap beyond its trim threshold, so the next step faults part of it in again (measured
    about 5,200 minor faults, 20 MB, a cycle); with reuse_freed_memory the pages stay and later cycles fault
    none."""
    import subprocess
    import sys

    def faults(mode):
        return int(subprocess.run([sys.executable, "-c", CHURN, mode], check=True, capture_output=True,
                                  text=True).stdout.split()[-1])

    default, reused = faults("default"), faults("reuse")
    assert default > 3 * 2_000  # three cycles of about 5,200 pages each
    assert reused < 0.05 * default


def test_scratch_reuses_its_buffer_until_a_larger_one_is_asked_for():
    from sumo_ai2.memory import Scratch

    s = Scratch()
    a = s.get("modes", (4, 3, 51, 2))
    a[...] = 1.0
    b = s.get("modes", (2, 3, 51, 2))  # smaller: the same memory, shaped as asked
    assert b.shape == (2, 3, 51, 2) and np.shares_memory(a, b)
    c = s.get("modes", (5, 3, 51, 2))  # within the quarter's headroom of the first: still the same buffer
    assert np.shares_memory(a, c)
    d = s.get("modes", (9, 3, 51, 2))  # larger: a new buffer
    assert not np.shares_memory(a, d) and d.shape == (9, 3, 51, 2)
    assert not np.shares_memory(d, s.get("other", (9, 3, 51, 2)))  # names are apart
    assert s.get("modes", (9, 3), np.float32).dtype == np.float32
