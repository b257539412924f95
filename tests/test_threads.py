"""The thread count of the analysis steps: auto's count, and the tuner that follows the machine's load."""

import pytest

from sumo_ai2.threads import ThreadTuner, resolve_threads, tuner_for


def _run(tuner, cost_at, steps):
    """Drive ``tuner`` for ``steps`` steps of 100 units of work whose cost per unit at count c is cost_at(step, c);
    returns the counts it chose."""
    chosen = []
    for k in range(1, steps + 1):
        n = tuner.next_count()
        chosen.append(n)
        tuner.record(n, cost_at(k, n) * 100, 100)
    return chosen


def test_the_fourth_step_and_one_in_20_probe_the_other_count_and_a_faster_one_becomes_current():
    """Two threads cost 1.0 per unit, one thread 0.5 (a co-tenant on one core): the 4th step probes one thread
    and every later step runs there, the 24th and 44th probing two threads again (slower: kept at one)."""
    tuner = ThreadTuner((2, 1))
    chosen = _run(tuner, lambda k, n: 1.0 if n == 2 else 0.5, 50)
    assert chosen[:3] == [2] * 3 and chosen[3] == 1
    assert chosen[4:23] == [1] * 19 and chosen[23] == 2 and chosen[24:43] == [1] * 19 and chosen[43] == 2
    assert tuner.current == 1 and tuner.steps == {2: 5, 1: 45}


def test_a_probe_within_the_margin_does_not_switch_and_the_load_is_followed_back():
    """A probe 5 % faster (inside the 10 % margin) keeps the count; when the load leaves at step 30 (two threads
    0.6, one 1.0 after one thread was current), the next probe of two threads (step 44) switches back."""
    tuner = ThreadTuner((2, 1))
    chosen = _run(tuner, lambda k, n: 1.0 if n == 2 else 0.95, 50)
    assert tuner.current == 2 and [k + 1 for k, n in enumerate(chosen) if n == 1] == [4, 24, 44]
    tuner = ThreadTuner((2, 1))
    chosen = _run(tuner, lambda k, n: (1.0 if n == 2 else 0.5) if k <= 30 else (0.6 if n == 2 else 1.0), 60)
    assert chosen[3] == 1 and chosen[23] == 2 and chosen[43] == 2 and chosen[44:63] == [2] * 16
    assert tuner.current == 2


def test_a_fixed_count_is_not_tuned(monkeypatch):
    monkeypatch.delenv("OMP_NUM_THREADS", raising=False)
    assert tuner_for(1) is None and tuner_for(2) is None
    monkeypatch.setenv("OMP_NUM_THREADS", "1")  # a study's workers
    assert tuner_for(0) is None and resolve_threads(0) == 1
    monkeypatch.delenv("OMP_NUM_THREADS")
    if resolve_threads(0) < 2:
        pytest.skip("one core: auto is one thread")
    tuner = tuner_for(0)
    assert tuner.counts == (resolve_threads(0), 1) and tuner.current == resolve_threads(0)
