"""The optimiser of the safety calibration: Optuna's TPE, one study per family, trials on Dask workers.

Trials are stored in an Optuna journal file (``JournalFileBackend``), so a calibration stopped by Ctrl-C, a
crash or a killed machine resumes with the same command: finished trials are kept, trials left running are
marked failed and their candidates asked again first. Each trial is one Dask task
(:func:`~sumo_ai2.calibration.safety.evaluate_task`) that replays the pairs in its worker's own process
(libsumo holds one simulation per process); a task whose worker dies is rerun by Dask on another worker.

Every trial replays the same random streams (common random numbers: replicate ``r`` always draws with
``default_rng([seed, r])`` and SUMO seed ``seed``), so two candidates differ by their parameters only. With one
worker the search is reproducible for a given seed; with several, TPE sees the trials in their finishing order.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Sequence
from pathlib import Path

from sumo_ai2.calibration.population import FAMILIES
from sumo_ai2.calibration.safety import Reference, evaluate_task
from sumo_ai2.data.pairs import Pair

LOCK_GRACE_S = 3
"""Age [s] from which the journal's lock file is taken for a stopped calibration's and broken."""
STARTUP_TRIALS = 16
"""Random trials before TPE models the objective (at most a quarter of the budget)."""


def _quiet_optuna():
    import optuna

    optuna.logging.set_verbosity(optuna.logging.WARNING)
    return optuna


def open_study(journal: Path, family: str, seed: int, trials: int):
    """The family's Optuna study in ``journal`` (created or loaded), with a seeded multivariate TPE sampler."""
    optuna = _quiet_optuna()
    from optuna.storages import JournalStorage
    from optuna.storages.journal import JournalFileBackend, JournalFileOpenLock

    # a killed calibration leaves its lock file behind; a journal write takes milliseconds, so a lock older
    # than LOCK_GRACE_S is stale and is broken (Optuna's default waits 30 s, warning every 10 s)
    lock = JournalFileOpenLock(os.fspath(journal), grace_period=LOCK_GRACE_S)
    storage = JournalStorage(JournalFileBackend(os.fspath(journal), lock_obj=lock))
    sampler = optuna.samplers.TPESampler(seed=seed, multivariate=True,
                                         n_startup_trials=max(1, min(STARTUP_TRIALS, trials // 4)))
    return optuna.create_study(study_name=family, storage=storage, sampler=sampler, direction="minimize",
                               load_if_exists=True)


def _requeue_unfinished(study) -> None:
    """Trials a stopped calibration left running: marked failed, their parameters asked again first."""
    from optuna.trial import TrialState

    for trial in study.get_trials(deepcopy=False, states=(TrialState.RUNNING,)):
        study.tell(trial.number, state=TrialState.FAIL)
        study.enqueue_trial(trial.params, skip_if_exists=False)


def completed(study) -> list:
    from optuna.trial import TrialState

    return study.get_trials(deepcopy=False, states=(TrialState.COMPLETE,))


def search_family(client, family: str, pairs: Sequence[Pair], net: str, ref: Reference, *, trials: int,
                  seeds: int, seed: int, journal: Path, progress: Callable[[int], None] | None = None):
    """Run the family's study until it holds ``trials`` completed trials; returns the study.

    At most as many trials run at once as the cluster has worker threads. A trial whose task fails (other
    than by a lost worker, which Dask retries) is told failed and a new candidate is asked.
    """
    from distributed import wait
    from optuna.trial import TrialState

    study = open_study(journal, family, seed, trials)
    _requeue_unfinished(study)
    bounds = FAMILIES[family].bounds
    done = len(completed(study))
    if progress is not None and done:
        progress(min(done, trials))
    slots = max(1, sum(client.nthreads().values()))
    # hash=False: fresh keys per family. Content-hashed keys are the same for every family of a calibration, and
    # the previous family's release of them can race this scatter, cancelling a trial for "lost dependencies"
    shared_pairs, shared_ref = client.scatter([list(pairs), ref], broadcast=True, hash=False)
    pending: dict = {}
    failures = 0
    while done < trials:
        while len(pending) < slots and done + len(pending) < trials:
            trial = study.ask()
            hyper = {name: trial.suggest_float(name, low, high) for name, (low, high) in bounds.items()}
            future = client.submit(evaluate_task, family, hyper, shared_pairs, net, shared_ref, seeds, seed,
                                   pure=False, key=f"{family}-trial-{trial.number}-{os.getpid()}")
            pending[future] = trial
        finished, _ = wait(list(pending), return_when="FIRST_COMPLETED")
        for future in finished:
            trial = pending.pop(future)
            try:
                result = future.result()
            except Exception as exc:  # noqa: BLE001 - a candidate SUMO refuses is a failed trial, not a crash
                study.tell(trial, state=TrialState.FAIL)
                failures += 1
                if failures > max(10, trials):
                    raise RuntimeError(f"family {family}: {failures} failed trials, last: {exc}") from exc
                continue
            for key in ("terms", "indicators", "ks"):
                trial.set_user_attr(key, result[key])
            study.tell(trial, result["objective"])
            done += 1
            if progress is not None:
                progress(1)
    return study
