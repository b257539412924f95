"""The Dask client of a parallel job (a study's runs, an analysis' time windows): a running scheduler or a local
cluster of worker processes with one thread each."""

from __future__ import annotations

import contextlib
import logging
import signal

from sumo_ai2.errors import UserError


@contextlib.contextmanager
def dask_client(workers: int, scheduler: str | None):
    """A Dask client of a running scheduler, or of a local cluster whose workers ignore SIGINT.

    The workers of a local cluster share the terminal's process group; with SIGINT ignored while they start
    (Python then installs no KeyboardInterrupt handler in them) a Ctrl-C reaches only this process, which
    cancels the tasks and shuts the workers down, and each run then gets its one SIGINT from its worker's end.
    """
    from distributed import Client, LocalCluster

    if scheduler is not None:
        # as for a local cluster: the client's own logging is silenced (a lost scheduler makes it log reconnect
        # tracebacks); failures reach the study through the tasks' results and the connection's state
        for name in [n for n in logging.root.manager.loggerDict if n.startswith("distributed")] + ["distributed"]:
            logging.getLogger(name).setLevel(logging.CRITICAL)
        try:
            client = Client(scheduler, timeout="20s")
        except (OSError, TimeoutError) as exc:
            raise UserError(f"--scheduler {scheduler}: cannot connect ({exc})") from None
        with client:
            yield client
        return
    previous = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        # CRITICAL: on a Ctrl-C shutdown a worker's heartbeat can still log a "Stream is closed" traceback at
        # ERROR level once the scheduler is gone; task failures reach the study through their results instead.
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None,
                               silence_logs=logging.CRITICAL)
    finally:
        signal.signal(signal.SIGINT, previous)
    with cluster, Client(cluster) as client:
        yield client
