"""The report tests' fixtures, built from :mod:`report_records` (a module of its own: ``conftest`` is a name
every test folder has, so tests import the records from there)."""

from __future__ import annotations

import pytest

from report_records import *  # noqa: F403 - the fixtures below use the builders by name


@pytest.fixture(scope="session")
def events() -> list[ConflictEvent]:
    """Five rear-end conflicts (TTC 0.4 .. 2.8 s), one lane-change (angle 45 deg) and one crossing."""
    out = [rear_end_event(k, gap, 25.0, 18.0, 10.0 + 30.0 * k) for k, gap in enumerate((2.8, 5.6, 9.8, 14.0, 19.6))]
    lc = rear_end_event(9, 7.0, 22.0, 20.0, 200.0, lane="E0_1")
    out.append(ConflictEvent(**{**lc.__dict__, "conflict_angle_deg": 45.0, "ego": "lc", "foe": "lc2"}))
    out.append(crossing_event(250.0))
    return out


@pytest.fixture(scope="session")
def lane_shapes() -> list[tuple[str, str, np.ndarray]]:
    return lanes()


@pytest.fixture()
def pair_snapshot() -> CriticalPairSnapshot:
    return snapshot()


@pytest.fixture(scope="session")
def make_snapshot():
    """The :func:`snapshot` factory (for several pairs)."""
    return snapshot


@pytest.fixture()
def make_rear_end():
    """The :func:`rear_end_event` factory."""
    return rear_end_event


@pytest.fixture(scope="session")
def validation_card() -> dict:
    """The shipped ``highway`` checkpoint's validation card."""
    from sumo_ai2.predict.checkpoint import resolve
    from sumo_ai2.predict.model_card import card_path, load_card

    return load_card(card_path(resolve("highway")))

