"""How many CPU threads the analysis uses: torch's (the predictor) and numba's (the compiled kernels).

The analysis step alternates between torch (the predictor) and numba kernels (plans, HF-TTC, extension), never
both at once, so both take the same count. ``num_threads = 0`` (auto) is ``OMP_NUM_THREADS`` when set (a
study's workers set 1 so that parallel runs do not share cores), else the cores this process may use, at most
``AUTO_THREADS_MAX`` (measured on 2 cores: ``benchmarks/bench_run.py --threads``).
"""

from __future__ import annotations

import os

AUTO_THREADS_MAX = 2


def resolve_threads(num_threads: int = 0) -> int:
    """Threads for ``num_threads``: itself if positive; 0 (auto): see the module docstring."""
    n = int(num_threads)
    if n > 0:
        return n
    env = os.environ.get("OMP_NUM_THREADS", "")
    if env.isdigit() and int(env) > 0:
        return int(env)
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)
    return max(1, min(cores, AUTO_THREADS_MAX))


def set_kernel_threads(n: int) -> None:
    """numba's threads for the kernels' parallel loops (at most the pool numba started with)."""
    import numba

    numba.set_num_threads(max(1, min(int(n), numba.config.NUMBA_NUM_THREADS)))
