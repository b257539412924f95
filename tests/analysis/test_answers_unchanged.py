"""The analysis' answers are those of a stored digest (``tests/fixtures/answers_digest.json``): a guard for
restructurings that must not change what the analysis finds.

Four runs cover the step's road contexts: the shared incident run (a live highway run with a network), its
offline analysis (an fcd-output with its network and recorded routes), an NGSIM file (no network: lanes learnt
from the traffic, a flat road) and a short run of the signalised urban grid (vehicles held at red lights and
made to yield, the physics-only predictor). The digest holds every conflict row, the network table and, for
the HF-TTC distributions, one aggregate row per (analysis step, behaviour).

The predictor computes in float32 (torch), whose reductions may round differently on another machine or thread
count: numbers are compared with a relative tolerance of 1e-5 (and 1e-6 absolute), strings and counts exactly.
Regenerate the digest only for a change meant to change the answers: ``SUMO_AI2_WRITE_DIGEST=1 pytest
tests/analysis/test_answers_unchanged.py``.
"""

import json
import os
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from sumo_ai2.cli import main
from sumo_ai2.jsonio import jsonable, write_json
from sumo_ai2.paths import repo_root

FIXTURES = Path(__file__).resolve().parents[1] / "fixtures"
DIGEST = FIXTURES / "answers_digest.json"
WRITE = os.environ.get("SUMO_AI2_WRITE_DIGEST") == "1"


def _table(df: pd.DataFrame, keys: list[str]) -> dict:
    """A table as ``{column: values}``, rows sorted by ``keys`` (missing values as None, inf as "inf")."""
    df = df.sort_values(keys, kind="stable").reset_index(drop=True)
    out = {}
    for col in df.columns:
        values = df[col].astype(object).where(df[col].notna(), None).tolist()
        out[col] = [float(v) if isinstance(v, (float, np.floating)) else
                    (int(v) if isinstance(v, (int, np.integer)) else v) for v in values]
    return out


def _hfttc(df: pd.DataFrame) -> dict:
    """One row per (time_s, behaviour): rows, summed probability, finite HF-TTCs and their sum, summed
    HF-ITTC [1/s]."""
    finite = np.isfinite(df["hfttc_s"].to_numpy(float))
    df = df.assign(finite=finite, hfttc_finite_s=np.where(finite, df["hfttc_s"], 0.0))
    g = df.groupby(["time_s", "behaviour"], sort=True).agg(
        rows=("mode", "size"), probability=("probability", "sum"), finite=("finite", "sum"),
        hfttc_finite_s=("hfttc_finite_s", "sum"), hfittc_per_s=("hfittc_per_s", "sum")).reset_index()
    return _table(g, ["time_s", "behaviour"])


def digest(folder: Path) -> dict:
    """The digest of one run folder: its conflicts, network table, HF-TTC aggregates and step counters."""
    summary = json.loads((folder / "summary.json").read_text())
    extra = summary["extra"]
    return {
        "conflicts": _table(pd.read_parquet(folder / "conflicts.parquet"), ["ego", "foe", "begin_s"]),
        "network": _table(pd.read_parquet(folder / "network.parquet"), ["edge", "lane", "bin"]),
        "hfttc": _hfttc(pd.read_parquet(folder / "hfttc.parquet")),
        "counts": {"conflicts": summary["conflicts"], "analysis_steps": summary["analysis_steps"],
                   "held_at_signals": extra.get("held_at_signals"), "held_to_yield": extra.get("held_to_yield")},
    }


def _same(got, want, where: str) -> None:
    """``got`` equals ``want`` (numbers within the module docstring's tolerance)."""
    if isinstance(want, dict):
        assert isinstance(got, dict) and set(got) == set(want), where
        for k in want:
            _same(got[k], want[k], f"{where}.{k}")
    elif isinstance(want, list):
        assert isinstance(got, list) and len(got) == len(want), f"{where}: {len(got)} rows, {len(want)} stored"
        if want and all(isinstance(v, (int, float)) or v is None or v in ("inf", "-inf") for v in want + got):
            def num(vs):
                return np.array([np.nan if v is None else float(v) for v in vs])
            np.testing.assert_allclose(num(got), num(want), rtol=1e-5, atol=1e-6, equal_nan=True, err_msg=where)
        else:
            assert got == want, where
    else:
        assert got == want, where


@pytest.fixture(scope="module")
def stored():
    return {} if WRITE else json.loads(DIGEST.read_text())


@pytest.fixture(scope="module")
def ngsim(tmp_path_factory):
    out = tmp_path_factory.mktemp("ngsim") / "run"
    assert main(["analyze", str(FIXTURES / "ngsim_pairs_small.csv"), "--out", str(out), "--no-progress"]) == 0
    return out


@pytest.fixture(scope="module")
def urban(tmp_path_factory):
    out = tmp_path_factory.mktemp("urban") / "run"
    assert main(["run", "--no-progress", "--scenario", str(repo_root() / "routes" / "urban.sumocfg"), "--set",
                 "warmup_s=120", "--duration", "10", "--out", str(out)]) == 0
    return out


_collected: dict = {}


@pytest.mark.parametrize("name", ["incident_run", "offline", "ngsim", "urban"])
def test_answers_are_the_stored_ones(name, request, stored):
    got = json.loads(json.dumps(jsonable(digest(request.getfixturevalue(name)))))
    if WRITE:
        _collected[name] = got
        write_json(DIGEST, _collected)
        return
    _same(got, stored[name], name)
