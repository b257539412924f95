"""Fixtures every test folder may use. ``display``: an X display for sumo-gui, the session's own ``$DISPLAY``
or else an Xvfb started for the tests (``.ci/run`` installs Debian's ``xvfb``); without either, the GUI tests
are skipped with the reason."""

from __future__ import annotations

import os
import shutil
import subprocess
import time

import pytest


@pytest.fixture(scope="session")
def display():
    if os.environ.get("DISPLAY"):
        yield os.environ["DISPLAY"]
        return
    binary = shutil.which("Xvfb")
    if binary is None:
        pytest.skip("sumo-gui needs an X display: no $DISPLAY and no Xvfb (apt-get install xvfb)")
    number = 90 + os.getpid() % 900
    server = subprocess.Popen([binary, f":{number}", "-screen", "0", "1600x1200x24", "-nolisten", "tcp"],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 10.0
    while not os.path.exists(f"/tmp/.X11-unix/X{number}") and time.monotonic() < deadline:
        time.sleep(0.05)
    os.environ["DISPLAY"] = f":{number}"
    try:
        yield os.environ["DISPLAY"]
    finally:
        del os.environ["DISPLAY"]
        server.terminate()
        server.wait(timeout=10)
