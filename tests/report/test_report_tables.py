"""conflicts.parquet / conflicts.csv: one row per event, SSAM names, NA and inf survive a round trip."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pyarrow.parquet as pq
import pytest

from sumo_ai2.records.schema import CONFLICTS_FORMAT, FORMAT_KEY
from sumo_ai2.report.tables import CONFLICT_COLUMNS, conflicts_frame, write_conflicts


def test_columns_and_values(events):
    frame = conflicts_frame(events)
    assert list(frame.columns)[: len(CONFLICT_COLUMNS)] == list(CONFLICT_COLUMNS)
    assert list(frame.columns)[len(CONFLICT_COLUMNS):] == ["min_hfttc_s_average", "min_hfttc_s_last-step"]
    first = frame.iloc[0]
    assert first["TTC"] == pytest.approx(2.8 / 7.0)  # gap / dv
    assert first["MaxDRAC"] == pytest.approx(7.0**2 / (2 * 2.8))  # dv^2 / (2 gap)
    assert (first["ConflictType"], first["encounter_type"], first["tMinTTC"]) == ("rear-end", 2, 10.0)
    assert math.isnan(first["PET"])
    crossing = frame.iloc[-1]
    assert crossing["ConflictType"] == "crossing" and crossing["PET"] == pytest.approx(0.9)
    assert math.isnan(crossing["min_hfttc_s_last-step"])


def test_parquet_and_csv_round_trip(tmp_path, events, make_rear_end):
    inf_event = make_rear_end(0, 2.8, 25.0, 18.0, 10.0)
    inf_event = type(inf_event)(**{**inf_event.__dict__, "min_hfttc_s": {"average": math.inf}})
    frame = write_conflicts([*events, inf_event], tmp_path / "conflicts.parquet", tmp_path / "conflicts.csv")
    back = pd.read_parquet(tmp_path / "conflicts.parquet")
    pd.testing.assert_frame_equal(back, frame)
    assert pq.read_schema(tmp_path / "conflicts.parquet").metadata[FORMAT_KEY.encode()] == CONFLICTS_FORMAT.encode()
    csv = pd.read_csv(tmp_path / "conflicts.csv")
    assert len(csv) == len(events) + 1
    np.testing.assert_allclose(csv["TTC"], frame["TTC"], rtol=1e-12)
    assert csv["PET"].isna().sum() == len(events)  # only the crossing has a PET
    assert csv["min_hfttc_s_average"].iloc[-1] == math.inf
    assert "NA" in (tmp_path / "conflicts.csv").read_text().splitlines()[1].split(",")


def test_no_events_gives_typed_empty_table(tmp_path):
    frame = write_conflicts([], tmp_path / "c.parquet", tmp_path / "c.csv")
    assert len(frame) == 0 and list(frame.columns) == list(CONFLICT_COLUMNS)
    assert pd.read_parquet(tmp_path / "c.parquet").dtypes["TTC"] == np.float64
