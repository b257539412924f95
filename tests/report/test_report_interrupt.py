"""An interrupted run still leaves a parseable ssm.xml and a readable hfttc.parquet (and no temp files)."""

from __future__ import annotations

import numpy as np
import pyarrow.parquet as pq
import pytest
import sumolib
from lxml import etree

from sumo_ai2.report.hfttc_parquet import HfttcParquetWriter, hfttc_batch
from sumo_ai2.records.schema import FORMAT_KEY, HFTTC_FORMAT
from sumo_ai2.report.ssm_xml import SsmXmlWriter


def _step(k: int, p: int = 3, b: int = 2, m: int = 4):
    """Analysis step k: P pairs x B behaviours x M modes; mode 0 never collides."""
    hosts = [f"h{i}" for i in range(p)]
    ambs = [f"a{i}" for i in range(p)]
    prob = np.full((p, b, m), 1.0 / m)
    ttc = 1.0 + 0.1 * k + np.arange(p * b * m, dtype=float).reshape(p, b, m) / 10.0
    ttc[..., 0] = np.inf
    return 0.1 * k, hosts, ambs, ["last-step", "average"], prob, ttc


def test_interrupted_writers_leave_valid_files(tmp_path, events):
    xml, parquet = tmp_path / "ssm.xml", tmp_path / "hfttc.parquet"
    with pytest.raises(KeyboardInterrupt):
        with SsmXmlWriter(xml) as ssm, HfttcParquetWriter(parquet, row_group_rows=50) as hf:
            for k in range(10):  # 24 rows per step: two full row groups, then 48 rows buffered
                hf.write(*_step(k))
                if k < 3:
                    ssm.write(events[k])
            raise KeyboardInterrupt
    assert sorted(p.name for p in tmp_path.iterdir()) == ["hfttc.parquet", "ssm.xml"]
    etree.parse(str(xml))  # well-formed
    assert [c.ego for c in sumolib.xml.parse(str(xml), "conflict")] == ["f0", "f1", "f2"]
    assert "interrupted (KeyboardInterrupt)" in xml.read_text()
    f = pq.ParquetFile(parquet)
    assert f.metadata.num_rows == 240
    assert f.metadata.num_row_groups == 4
    assert f.schema_arrow.metadata[FORMAT_KEY.encode()] == HFTTC_FORMAT.encode()
    table = f.read().to_pandas()
    t, hosts, ambs, behaviours, prob, ttc = _step(9)
    last = table[table["time_s"] == t]
    np.testing.assert_array_equal(last["hfttc_s"], ttc.reshape(-1))
    np.testing.assert_array_equal(last["hfittc_per_s"], 1.0 / ttc.reshape(-1))
    assert list(last["host"][:8]) == ["h0"] * 8 and list(last["behaviour"][:5]) == ["last-step"] * 4 + ["average"]
    assert list(last["mode"][:5]) == [0, 1, 2, 3, 0]


def test_empty_run_gives_an_empty_valid_parquet(tmp_path):
    path = tmp_path / "hfttc.parquet"
    with HfttcParquetWriter(path):
        pass
    assert pq.ParquetFile(path).metadata.num_rows == 0
    assert list(pq.read_table(path).column_names) == ["time_s", "host", "ambient", "behaviour", "mode",
                                                      "probability", "hfttc_s", "hfittc_per_s"]


def test_bad_shapes_are_refused():
    t, hosts, ambs, behaviours, prob, ttc = _step(0)
    with pytest.raises(ValueError, match="shape"):
        hfttc_batch(t, hosts, ambs, behaviours, prob, ttc[:, :, :2])
    with pytest.raises(ValueError, match="shape"):
        hfttc_batch(t, hosts[:2], ambs, behaviours, prob, ttc)
