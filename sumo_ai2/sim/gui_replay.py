"""A recording shown in sumo-gui (``sumo-ai2 analyze --gui``): every frame's vehicles placed where they were.

sumo-gui runs the recording's network with no demand of its own (:class:`~sumo_ai2.sim.session.SumoSession` with
``gui``); for each frame the recorded vehicles are added (a placeholder one-edge route, their recorded length and
width), moved to their recorded place with ``vehicle.moveToXY(..., keepRoute=2)`` (SUMO's free placement: its
position is the front bumper, its angle degrees clockwise from north) and removed when they leave the file, and
the simulation advances one step, so the view shows the frame. SUMO's own driving never acts: every vehicle is
placed anew each step. The analysis reads the file, not SUMO, so its answers are those without the GUI.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from sumo_ai2.clock import DT_S
from sumo_ai2.sim._libsumo import libsumo
from sumo_ai2.sim.session import SumoSession

ROUTE = "sumo_ai2 recorded"
"""The placeholder route every shown vehicle gets (its first normal edge of the network)."""


class GuiReplay:
    """sumo-gui showing a recording on ``net`` from ``begin_s`` (module docstring); a context manager."""

    def __init__(self, net: Path, begin_s: float):
        begin = math.floor(max(0.0, begin_s) / DT_S) * DT_S
        self.session = SumoSession(net=Path(net), gui=True, extra_args=("--begin", f"{begin:.1f}"))
        self._shown: dict[str, tuple[float, float]] = {}

    def __enter__(self) -> GuiReplay:
        self.session.start()
        api = libsumo()
        edge = next(e for e in api.edge.getIDList() if not e.startswith(":"))
        api.route.add(ROUTE, [edge])
        return self

    def __exit__(self, *exc) -> None:
        self.session.close()

    def show(self, frame) -> None:
        """Place the vehicles of ``frame`` (a :class:`~sumo_ai2.sim.state.VehicleFrame`: centres, heading
        counter-clockwise from +x) and advance sumo-gui one step."""
        api = libsumo()
        ids = list(frame.ids)
        for vid in set(self._shown) - set(ids):
            api.vehicle.remove(vid)
            del self._shown[vid]
        front = frame.xyz_m[:, :2] + 0.5 * frame.length_m[:, None] * np.column_stack(
            [np.cos(frame.heading_rad), np.sin(frame.heading_rad)])
        angle = (90.0 - np.degrees(frame.heading_rad)) % 360.0
        for k, vid in enumerate(ids):
            size = (float(frame.length_m[k]), float(frame.width_m[k]))
            if vid not in self._shown:
                api.vehicle.add(vid, ROUTE, departSpeed="0")
            if self._shown.get(vid) != size:
                api.vehicle.setLength(vid, size[0])
                api.vehicle.setWidth(vid, size[1])
                self._shown[vid] = size
            api.vehicle.moveToXY(vid, "", -1, float(front[k, 0]), float(front[k, 1]), float(angle[k]), keepRoute=2)
        self.session.step()
