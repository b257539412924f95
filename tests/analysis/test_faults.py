"""Faults in a single real run: the run (libsumo inside it) killed with SIGKILL, and a full output disk."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest
from lxml import etree

from sumo_ai2.paths import repo_root

RUN = [sys.executable, "-m", "sumo_ai2", "run", "--scenario", "free", "--set", "warmup_s=30", "--no-progress"]
FINAL_NAMES = ("summary.json", "ssm.xml", "hfttc.parquet", "conflicts.parquet", "network.parquet", "report.html")


def _run(out: Path, duration: float, *extra: str) -> subprocess.CompletedProcess:
    return subprocess.run([*RUN, "--duration", str(duration), "--out", str(out), *extra], capture_output=True,
                          text=True, cwd=repo_root(), timeout=600)


def _readable(folder: Path) -> list[str]:
    """The files under final names in ``folder``, each read in full by an independent reader (raises if not)."""
    names = []
    for path in sorted(folder.iterdir()):
        if path.name.startswith("."):
            continue  # a temporary file (written, then renamed into place)
        if path.suffix == ".json":
            json.loads(path.read_text())
        elif path.suffix == ".parquet":
            pd.read_parquet(path)
        elif path.suffix == ".xml":
            etree.parse(str(path))
        names.append(path.name)
    return names


def test_a_killed_run_leaves_no_half_file_and_the_next_overwrite_run_starts_clean(tmp_path):
    out = tmp_path / "run"
    proc = subprocess.Popen([*RUN, "--duration", "60", "--out", str(out)], cwd=repo_root(),
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.time() + 240
    while not list(out.glob(".hfttc.parquet*")) and time.time() < deadline:  # the analysis has started
        time.sleep(0.2)
    time.sleep(3.0)
    proc.send_signal(signal.SIGKILL)  # no handler runs: libsumo, torch and the writers die mid-step
    proc.wait()
    assert json.loads((out / "summary.json").read_text())["complete"] is False
    assert _readable(out) == ["summary.json"]  # streams still under their temporary names, nothing half final
    again = _run(out, 2, "--overwrite")
    assert again.returncode == 0, again.stderr[-2000:]
    assert json.loads((out / "summary.json").read_text())["complete"] is True
    assert set(FINAL_NAMES) <= set(_readable(out))
    assert not [p.name for p in out.iterdir() if p.name.startswith(".")]  # the dead run's temporaries are gone
    assert not list(tmp_path.glob("run.failed-*"))


@pytest.fixture
def small_disk(tmp_path):
    """A 3 MiB tmpfs (root and mount permitted) or a skip saying why."""
    mount = tmp_path / "disk"
    mount.mkdir()
    proc = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=3m", "tmpfs", str(mount)], capture_output=True,
                          text=True)
    if proc.returncode != 0:
        pytest.skip(f"cannot mount a small tmpfs here ({proc.stderr.strip() or 'not root'})")
    yield mount
    subprocess.run(["umount", "-l", str(mount)], check=False)


def test_a_full_disk_is_one_line_and_keeps_the_earlier_output(small_disk):
    out = small_disk / "run"
    first = _run(out, 2)
    assert first.returncode == 0, first.stderr[-2000:]
    before = {p.name: p.read_bytes() for p in out.iterdir()}
    free = os.statvfs(small_disk)
    (small_disk / "filler").write_bytes(bytes(free.f_bavail * free.f_frsize - 64 * 1024))
    again = _run(out, 2, "--overwrite")
    assert again.returncode == 2, again.stderr[-2000:]
    lines = [ln for ln in again.stderr.strip().splitlines() if "pyarrow" not in ln.lower()]
    assert len(lines) == 1 and "no space left" in lines[0] and "Traceback" not in again.stderr, again.stderr
    assert {p.name: p.read_bytes() for p in out.iterdir()} == before  # the good earlier run is untouched
    for failed in small_disk.glob("run.failed-*"):  # the partial rerun: marked incomplete, nothing half final
        assert json.loads((failed / "summary.json").read_text())["complete"] is False
        _readable(failed)
