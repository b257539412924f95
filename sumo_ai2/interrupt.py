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
        self._previous = None

    def _handle(self, signum, frame):
        if self.requested:
            raise KeyboardInterrupt
        self.requested = True
        print(self.message, file=sys.stderr, flush=True)

    def __enter__(self) -> "StopRequest":
        if threading.current_thread() is threading.main_thread():
            self._previous = signal.signal(signal.SIGINT, self._handle)
        return self

    def __exit__(self, *exc) -> None:
        if self._previous is not None:
            signal.signal(signal.SIGINT, self._previous)
            self._previous = None

    def check(self) -> None:
        """Raise KeyboardInterrupt when a stop was requested (call between units of work)."""
        if self.requested:
            raise KeyboardInterrupt
