"""Ctrl-C at safe points: the first SIGINT only asks long work to stop, the second interrupts at once.

A KeyboardInterrupt raised at an arbitrary point can land inside a JIT compilation, a torch kernel, a libsumo
call or a Parquet write, and leave that library in a state that makes the clean-up hang. Inside
``with StopRequest() as stop:`` the first Ctrl-C sets ``stop.requested`` (work loops check it between units
of work and stop there); a second Ctrl-C raises KeyboardInterrupt as usual. Outside the main thread the
handler is not installed and Ctrl-C behaves as usual.
"""

from __future__ import annotations

import signal
import sys
import threading


class StopRequest:
    """Context manager deferring the first SIGINT to ``requested``; see the module docstring."""

    def __init__(self, message: str = "stopping after the current step (Ctrl-C again to abort)"):
        self.requested = False
        self.message = message
        self._previous_handler = None

    def _handle(self, signum, frame):
        if self.requested:
            raise KeyboardInterrupt
        self.requested = True
        print(self.message, file=sys.stderr, flush=True)

    def __enter__(self) -> "StopRequest":
        if threading.current_thread() is threading.main_thread():
            self._previous_handler = signal.signal(signal.SIGINT, self._handle)
        return self

    def __exit__(self, *exc) -> None:
        if self._previous_handler is not None:
            signal.signal(signal.SIGINT, self._previous_handler)
            self._previous_handler = None

    def check(self) -> None:
        """Raise KeyboardInterrupt when a stop was requested (call between units of work)."""
        if self.requested:
            raise KeyboardInterrupt


#: Environment variable naming the process whose death should stop this one (set by ``sumo-ai2 study``).
PARENT_PID_ENV = "SUMO_AI2_STOP_WITH_PID"


def stop_with_parent() -> None:
    """If ``$SUMO_AI2_STOP_WITH_PID`` is set, get one SIGINT when that parent process dies (Linux).

    ``sumo-ai2 study`` starts each run in its own session (so a terminal's Ctrl-C does not reach it twice) and
    sets the variable to the Dask worker's pid: when the study is interrupted and its workers shut down, each
    run gets exactly one SIGINT and stops cleanly after its current step. Uses ``prctl(PR_SET_PDEATHSIG)``,
    called here in the child itself, not between fork and exec; elsewhere than Linux it does nothing. If the
    parent is already gone, the signal is raised at once.
    """
    import os

    pid = os.environ.get(PARENT_PID_ENV)
    if not pid or not sys.platform.startswith("linux"):
        return
    try:
        import ctypes

        ctypes.CDLL(None, use_errno=True).prctl(1, int(signal.SIGINT))  # PR_SET_PDEATHSIG = 1
    except (OSError, AttributeError, ValueError):
        return
    if str(os.getppid()) != pid:
        os.kill(os.getpid(), signal.SIGINT)
