"""Car-following pair extraction from the NGSIM raw export (no SUMO needed)."""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from sumo_ai2.data.ngsim import load_ngsim_raw
from sumo_ai2.errors import UserError
from sumo_ai2.data.pairs import extract_pairs, read_pairs, split_pairs, subsample

FIXTURE = Path(__file__).resolve().parents[1] / "fixtures" / "ngsim_pairs_small.csv"
"""Four I-80 vehicles of one platoon, 92 <- 101 <- 113 <- 120; 92's own leader is not in the file."""


def _csv_rows() -> dict[tuple[int, int], dict[str, str]]:
    with open(FIXTURE, newline="") as f:
        return {(int(r["Vehicle_ID"]), int(r["Frame_ID"])): r for r in csv.DictReader(f)}


def test_fixture_pairs_are_the_platoon_links():
    pairs = read_pairs(FIXTURE)
    # (follower, leader, first frame, frames): read off the file by hand; vehicle 92 follows 80, absent here.
    assert [(p.follower_id, p.leader_id, p.first_frame, p.n_frames) for p in pairs] == [
        (101, 92, 671, 323), (113, 101, 691, 335), (120, 113, 709, 337)]


def test_pair_arrays_are_the_recorded_front_positions_in_metres():
    rows = _csv_rows()
    for pair in read_pairs(FIXTURE):
        frames = range(pair.first_frame, pair.first_frame + pair.n_frames)
        lead_y = np.array([float(rows[(pair.leader_id, f)]["Local_Y"]) for f in frames]) * 0.3048
        foll_y = np.array([float(rows[(pair.follower_id, f)]["Local_Y"]) for f in frames]) * 0.3048
        foll_v = np.array([float(rows[(pair.follower_id, f)]["v_Vel"]) for f in frames]) * 0.3048
        assert all(int(rows[(pair.follower_id, f)]["Preceding"]) == pair.leader_id for f in frames)
        np.testing.assert_allclose(pair.spacing_m, lead_y - foll_y, rtol=0, atol=1e-9)
        np.testing.assert_allclose(pair.follower_speed_mps, foll_v, rtol=0, atol=1e-12)
        length_ft = float(rows[(pair.leader_id, pair.first_frame)]["v_length"])
        assert pair.leader_length_m == pytest.approx(length_ft * 0.3048)


def test_a_missing_leader_frame_cuts_the_stretch():
    raw = load_ngsim_raw(FIXTURE)
    raw = raw[~((raw["Vehicle_ID"] == 92) & (raw["Frame_ID"] == 850))]
    # 101 follows 92 over frames 671..993; without 92 at 850 it is 671..849 (179) and 851..993 (143 < 150).
    assert [(p.follower_id, p.first_frame) for p in extract_pairs(raw, 30.0)] == [(113, 691), (120, 709)]
    short = [(p.first_frame, p.n_frames) for p in extract_pairs(raw, 15.0) if p.follower_id == 101]
    assert short == [(671, 179)]


def test_split_by_start_frame_and_subsample():
    pairs = read_pairs(FIXTURE)
    calib, valid = split_pairs(pairs, 700)
    assert [p.follower_id for p in calib] == [101, 113] and [p.follower_id for p in valid] == [120]
    picked = subsample(pairs, 2, seed=3)
    assert len(picked) == 2 and picked == subsample(pairs, 2, seed=3)
    assert [p.first_frame for p in picked] == sorted(p.first_frame for p in picked)
    assert subsample(pairs, None, seed=0) == pairs


def test_missing_file_names_it(tmp_path):
    with pytest.raises(UserError, match="nope.csv"):
        read_pairs(tmp_path / "nope.csv")


def test_missing_preceding_column_names_file_and_column(tmp_path):
    lines = FIXTURE.read_text().splitlines()
    header = lines[0].split(",")
    drop = header.index("Preceding")
    bad = tmp_path / "no_preceding.csv"
    bad.write_text("\n".join(",".join(c for i, c in enumerate(l.split(",")) if i != drop) for l in lines) + "\n")
    with pytest.raises(UserError, match=r"no_preceding\.csv.*'Preceding'"):
        read_pairs(bad)


def test_bad_number_names_the_column(tmp_path):
    lines = FIXTURE.read_text().splitlines()
    cells = lines[5].split(",")
    cells[5] = "twelve"  # Local_Y
    bad = tmp_path / "bad_value.csv"
    bad.write_text("\n".join(lines[:5] + [",".join(cells)] + lines[6:]) + "\n")
    with pytest.raises(UserError, match=r"bad_value\.csv.*'Local_Y'.*twelve"):
        read_pairs(bad)


def test_vehicle_ids_of_another_site_are_not_leaders():
    raw = load_ngsim_raw(FIXTURE)
    other = raw[raw["Vehicle_ID"] != 92].assign(Location="us-101")  # same ids, no vehicle 92 at this site
    both = pd.concat([raw, other], ignore_index=True)
    found = [(p.follower_id, p.leader_id) for p in extract_pairs(both, 30.0)]
    assert sorted(found) == sorted([(101, 92), (113, 101), (120, 113), (113, 101), (120, 113)])
