"""How many CPU threads the analysis uses: torch's (the predictor) and numba's (the compiled kernels).

The analysis step alternates between torch (the predictor) and numba kernels (plans, HF-TTC, extension), never
both at once, so both take the same count. ``num_threads = 0`` (auto) is ``OMP_NUM_THREADS`` when set (a
study's workers set 1 so that parallel runs do not share cores), else the cores this process may use, at most
``AUTO_THREADS_MAX`` (measured on 2 cores: ``benchmarks/bench_run.py --threads``). Where auto gives more than
one thread and nothing fixed the count, a run's analysis steps follow the machine's load (:class:`ThreadTuner`).
"""

from __future__ import annotations

import os
import statistics

AUTO_THREADS_MAX = 2


def _env_threads() -> int | None:
    """``OMP_NUM_THREADS`` when it is set to a positive count, else None."""
    env = os.environ.get("OMP_NUM_THREADS", "")
    return int(env) if env.isdigit() and int(env) > 0 else None


def resolve_threads(num_threads: int = 0) -> int:
    """Threads for ``num_threads``: itself if positive; 0 (auto): see the module docstring."""
    n = int(num_threads)
    if n > 0:
        return n
    env = _env_threads()
    if env is not None:
        return env
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)
    return max(1, min(cores, AUTO_THREADS_MAX))


def tuner_for(num_threads: int = 0) -> "ThreadTuner | None":
    """A :class:`ThreadTuner` between auto's count and one thread, for auto (0) without ``OMP_NUM_THREADS``
    when auto gives more than one; None otherwise (the count is fixed)."""
    n = resolve_threads(num_threads)
    if int(num_threads) > 0 or _env_threads() is not None or n < 2:
        return None
    return ThreadTuner((n, 1))


def set_kernel_threads(n: int) -> None:
    """numba's threads for the kernels' parallel loops (at most the pool numba started with)."""
    import numba

    numba.set_num_threads(max(1, min(int(n), numba.config.NUMBA_NUM_THREADS)))


class ThreadTuner:
    """The thread count of each analysis step, chosen by measuring the steps as they go.

    Why: on 2 cores two threads analysed the default scenario 1.3-1.4x faster than one while both cores were
    free, and 1.7-2.0x slower while another process kept one core busy (each thread then waits for the other
    at every parallel region), one thread being unaffected (``sumo-ai2 run --set warmup_s=420 --duration 10``,
    ``analysis_rate``, two rounds each). Rule: the steps run at the current count, starting with the first of
    ``counts``; the fourth step, and then one step in every ``probe_every``, runs at the next other count
    instead, and if its cost per unit of work (seconds per decoded row) is below ``margin`` times the median of
    the last ``window`` steps at the current count, that count becomes current. A change of load is thus
    followed within ``probe_every`` steps, and the probes of the slower count cost at most 1 / ``probe_every``
    of the steps. The answers do not depend on the count: torch's products split their rows between threads
    and the compiled kernels run rows independently (the incident run's distributions are bit-identical at 1
    and 2 threads: tests/analysis/test_thread_counts.py); only the wall time moves.
    """

    def __init__(self, counts: tuple[int, ...], probe_every: int = 20, window: int = 5, margin: float = 0.9):
        self.counts = tuple(dict.fromkeys(int(c) for c in counts))
        self.current = self.counts[0]
        self.probe_every, self.window, self.margin = int(probe_every), int(window), float(margin)
        self.steps: dict[int, int] = {c: 0 for c in self.counts}  # steps run at each count
        self._recent: list[float] = []  # cost per unit of work of the last steps at the current count
        self._since = 0  # steps since the last probe
        self._probes = 0

    def next_count(self) -> int:
        """The count to run the next step at (then :meth:`record` its time)."""
        self._since += 1
        due = self._since >= self.probe_every or not self._probes
        if len(self.counts) > 1 and due and len(self._recent) >= 3:
            others = [c for c in self.counts if c != self.current]
            self._since, self._probes = 0, self._probes + 1
            return others[(self._probes - 1) % len(others)]
        return self.current

    def record(self, count: int, seconds: float, units: int) -> None:
        """The step run at ``count`` took ``seconds`` for ``units`` of work (e.g. scene slots analysed)."""
        self.steps[count] = self.steps.get(count, 0) + 1
        cost = float(seconds) / max(int(units), 1)
        if count == self.current:
            self._recent = (self._recent + [cost])[-self.window:]
        elif cost < self.margin * statistics.median(self._recent):
            self.current, self._recent = count, [cost]
