"""A run's progress on stderr in two phases: the warm-up, then the analysed window.

Each phase has its own bar in simulated seconds, so the analysis' time left is estimated from the analysis
steps' own pace (tqdm's rate over that bar), not from the fast warm-up steps before it. A bar appears only once
the run has started stepping (after every input check), so a run that fails a check prints only its error.
"""

from __future__ import annotations

import sys


class RunProgress:
    """Callable ``(t, analysing)`` after every SUMO step (simulated time [s], whether the step is in the window).

    Args:
        warmup_s: the warm-up's length [s], or None when it is chosen during the run (automatic warm-up).
        duration_s: the analysed window's length [s].
        disable: print nothing (``--no-progress``).
    """

    def __init__(self, warmup_s: float | None, duration_s: float, disable: bool = False):
        self.warmup_s, self.duration_s, self.disable = warmup_s, duration_s, disable
        self._bar = None
        self._phase: str | None = None
        self._origin = 0.0

    def _open(self, phase: str, total: float | None, origin: float) -> None:
        from tqdm import tqdm

        if self._bar is not None:
            self._bar.close()
        self._phase, self._origin = phase, origin
        fmt = "{desc}: {percentage:3.0f}%|{bar}| {n:.1f}/{total:.0f} sim s [{elapsed}<{remaining}]" if total else \
            "{desc}: {n:.1f} sim s [{elapsed}]"
        self._bar = tqdm(total=total, unit="sim s", disable=self.disable, file=sys.stderr, desc=phase,
                         bar_format=fmt)

    def __call__(self, t: float, analysing: bool) -> None:
        if analysing and self._phase != "analysis":
            self._open("analysis", self.duration_s, t)
        elif not analysing and self._phase is None:
            self._open("warm-up", self.warmup_s or None, 0.0)
        self._bar.update(max(0.0, t - self._origin) - self._bar.n)

    def close(self) -> None:
        if self._bar is not None:
            self._bar.close()
