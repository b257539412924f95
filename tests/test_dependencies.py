"""The pinned SUMO, libsumo, sumolib and pyarrow agree: importing them prints no library warning."""

import importlib.metadata
import subprocess
import sys


def test_sumo_packages_are_one_release():
    versions = {p: importlib.metadata.version(p) for p in ("eclipse-sumo", "libsumo", "sumolib")}
    assert len(set(versions.values())) == 1, versions


def test_importing_libsumo_and_pyarrow_prints_nothing():
    done = subprocess.run([sys.executable, "-c", "import pyarrow, libsumo, sumolib"], capture_output=True, text=True,
                          timeout=120)
    assert done.returncode == 0
    assert done.stdout == "" and "arning" not in done.stderr, done.stdout + done.stderr
