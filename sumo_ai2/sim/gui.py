"""The live view of a run in sumo-gui: vehicles coloured by P(conflict), each conflict marked where it is.

A ``--gui`` run drives sumo-gui over TraCI (:func:`~sumo_ai2.sim._libsumo.use_gui`; libsumo's own GUI support is
documented as experimental), so the analysis reads the same states through the same API. After every analysis
step :meth:`LiveView.update` draws, in sumo-gui's view:

- every vehicle in the colour of its current P(conflict) (the largest over its open pairs, host or ambient; 0,
  grey, without one), on the fixed scale :data:`RISK_LEVELS` / :data:`RISK_COLOURS`, with a legend in the view's upper-left corner;
- a ring around both vehicles of each open conflict (``vehicle.highlight``, removed when it closes);
- a marker (POI) at each conflict's place, labelled with the pair, its type and its minimum HF-TTC / TTC so far,
  kept :data:`KEEP_S` after the conflict closes;
- the view centred on the most critical open conflict (the smallest minimum HF-TTC, else TTC) unless the user
  has moved the view: once its centre is not where this class put it, following stops for the run.

sumo-gui's own controls keep working: while it is stopped (its pause button) it does not answer the next step,
so the analysis waits; closing its window ends the TraCI connection, which the session turns into
:class:`ViewClosed`, a stop like Ctrl-C (files closed, ``complete: false``).
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, replace

import numpy as np

from sumo_ai2.sim._libsumo import libsumo

RISK_LEVELS = (0.1, 0.3, 0.5, 0.7, 0.9)
"""Lower edges of the P(conflict) colour classes 1..5; below 0.1 is class 0."""
RISK_COLOURS = (
    (160, 160, 160, 255),  # P < 0.1: analysed, no risk to speak of
    (46, 160, 67, 255),    # 0.1 - 0.3
    (240, 200, 0, 255),    # 0.3 - 0.5
    (255, 128, 0, 255),    # 0.5 - 0.7
    (220, 30, 30, 255),    # 0.7 - 0.9
    (140, 0, 110, 255),    # >= 0.9
)
"""RGBA of the classes (grey, green, yellow, orange, red, purple)."""
MARK_COLOUR = (0, 90, 255, 255)
"""Colour of the conflict markers and of the rings around the vehicles of open conflicts."""
KEEP_S = 3.0
"""How long a conflict's marker stays after the conflict closed [s]."""
FOLLOW_ZOOM = 2200.0
"""sumo-gui zoom (percent) set when the view first follows a conflict: about 230 m across a 1400 px view."""
LEGEND_LAYER = 200.0
"""Drawing layer of the legend (above roads and vehicles)."""
VIEW = "View #0"
"""sumo-gui's main view."""
GUI_WIDTH_PX = 1400
"""Width of sumo-gui's window of a live run (:data:`~sumo_ai2.sim.session.GUI_WINDOW` is built from it) [px]."""


class ViewClosed(KeyboardInterrupt):
    """The sumo-gui window was closed: the run stops as after Ctrl-C (a KeyboardInterrupt, handled the same)."""


def connection_lost(exc: BaseException) -> bool:
    """Whether ``exc`` is TraCI's "connection closed" (sumo-gui's window closed, or its process gone), which any
    call of a GUI session may raise."""
    import traci

    return isinstance(exc, (ViewClosed, traci.exceptions.FatalTraCIError))


def risk_class(p: np.ndarray) -> np.ndarray:
    """Colour class of each P(conflict), shape ``(N,)`` [-] -> ``(N,)`` int in 0..5 (:data:`RISK_LEVELS`)."""
    return np.searchsorted(np.asarray(RISK_LEVELS), np.asarray(p, dtype=np.float64), side="right")


@dataclass(frozen=True)
class ConflictMark:
    """One conflict as the view marks it.

    Attributes:
        ego: host vehicle id.
        foe: the other vehicle's id.
        kind: conflict type (``rear-end``, ``lane-change``, ``crossing``, ...).
        x_m: marker position, network x [m] (where the conflict is most severe so far).
        y_m: network y [m].
        min_hfttc_s: minimum HF-TTC so far [s], None when only classic measures flagged it.
        min_ttc_s: minimum lane TTC so far [s], None when not measured.
        closed_s: simulated time the conflict closed [s], None while open.
    """

    ego: str
    foe: str
    kind: str
    x_m: float
    y_m: float
    min_hfttc_s: float | None = None
    min_ttc_s: float | None = None
    closed_s: float | None = None

    @property
    def key(self) -> str:
        return f"{self.ego} / {self.foe}"

    @property
    def severity_s(self) -> float:
        """What "most critical" sorts by: the minimum HF-TTC, else TTC, else infinity [s]."""
        for value in (self.min_hfttc_s, self.min_ttc_s):
            if value is not None and math.isfinite(value):
                return float(value)
        return math.inf

    def label(self) -> str:
        """The marker's text, e.g. ``a.1 / b.2 rear-end, HF-TTC 1.2 s, TTC 2.0 s``."""
        parts = [f"{self.key} {self.kind}"]
        for name, value in (("HF-TTC", self.min_hfttc_s), ("TTC", self.min_ttc_s)):
            if value is not None and math.isfinite(value):
                parts.append(f"{name} {value:.1f} s")
        return ", ".join(parts)


LABEL_CHAR_PX = (9.0, 22.0)
"""Width of one label character and the label's height in the view [px] (sumo-gui's POI text at size 70)."""


def declutter(marks: Sequence[ConflictMark], metres_per_px: float) -> dict[str, str]:
    """Each mark's label text such that labels do not overlap in the view: most critical first, a mark whose
    full label would overlap a placed one gets its HF-TTC (or TTC) only, and no text if that overlaps too.

    Args:
        marks: the marks drawn.
        metres_per_px: the view's scale [m/px].

    Returns:
        ``{mark.key: text}`` for every mark.
    """
    placed: list[tuple[float, float, float, float]] = []
    out: dict[str, str] = {}
    for m in sorted(marks, key=lambda m: (m.severity_s, m.key)):
        short = f"{m.severity_s:.1f} s" if math.isfinite(m.severity_s) else ""
        out[m.key] = ""
        for text in (m.label(), short):
            half_w = 0.5 * len(text) * LABEL_CHAR_PX[0] * metres_per_px
            box = (m.x_m - half_w, m.y_m - LABEL_CHAR_PX[1] * metres_per_px, m.x_m + half_w, m.y_m)
            if text and not any(box[0] < b[2] and b[0] < box[2] and box[1] < b[3] and b[1] < box[3] for b in placed):
                placed.append(box)
                out[m.key] = text
                break
    return out


def settings_xml() -> str:
    """sumo-gui view settings of a live run: no delay, vehicles in their assigned colour, POI types shown as
    text (the conflict labels)."""
    return (
        '<viewsettings>\n  <scheme name="sumo_ai2 live">\n'
        '    <vehicles vehicleMode="0" vehicleQuality="2" minVehicleSize="1.00" vehicleExaggeration="1.00"/>\n'
        '    <pois poi_minSize="0.00" poi_exaggeration="1.00" poiType_show="1" poiType_size="70.00"'
        ' poiType_color="black" poiType_bgColor="255,255,255,220" poiType_constantSize="1"/>\n'
        '  </scheme>\n  <delay value="0"/>\n</viewsettings>\n')


class LiveView:
    """Draws a run's risk in sumo-gui's view (module docstring). One per run, after the session started."""

    def __init__(self, follow: bool = True, keep_s: float = KEEP_S):
        self.follow = follow
        self.keep_s = keep_s
        self._class: dict[str, int] = {}  # vehicle -> colour class SUMO shows
        self._marks: dict[str, ConflictMark] = {}
        self._rings: dict[str, str] = {}  # vehicle -> id of its highlight polygon
        self._centre: tuple[float, float] | None = None
        self._legend_box: tuple | None = None

    def update(self, t_s: float, risk: Mapping[str, float], open_marks: Sequence[ConflictMark],
               present: Iterable[str] | None = None) -> None:
        """Draw the state after the analysis step at ``t_s``: ``risk`` the P(conflict) of each analysed vehicle,
        ``open_marks`` the open conflicts; a conflict no longer open is marked closed at ``t_s`` and kept
        :attr:`keep_s`. ``present``: the vehicles in the simulation now, when the caller has read them this step
        (else they are asked for)."""
        api = libsumo()
        present = set(api.vehicle.getIDList() if present is None else present)
        boundary = api.gui.getBoundary(VIEW)
        self._colour(api, present, risk)
        live = {m.key: m for m in open_marks}
        for key, old in self._marks.items():
            if key not in live:
                closed = old if old.closed_s is not None else replace(old, closed_s=t_s)
                if t_s - closed.closed_s <= self.keep_s:
                    live[key] = closed
        self._draw_marks(api, live, present, boundary)
        self._follow(api, list(open_marks))
        self._draw_legend(api, boundary)

    def _colour(self, api, present: set[str], risk: Mapping[str, float]) -> None:
        """Every vehicle in the network in its class's colour (0 without a pair); SUMO is told changes only."""
        ids = sorted(present)
        classes = risk_class(np.array([risk.get(v, 0.0) for v in ids])).tolist()
        for vid, cls in zip(ids, classes):
            if self._class.get(vid) != cls:
                api.vehicle.setColor(vid, RISK_COLOURS[cls])
        self._class = dict(zip(ids, classes))

    def _draw_marks(self, api, live: dict[str, ConflictMark], present: set[str], boundary) -> None:
        for key in set(self._marks) - set(live):
            api.poi.remove(f"conflict {key}")
        (x0, _), (x1, _) = boundary
        labels = declutter(list(live.values()), (x1 - x0) / float(GUI_WIDTH_PX))
        for key, mark in live.items():
            poi = f"conflict {key}"
            if key not in self._marks:
                api.poi.add(poi, mark.x_m, mark.y_m, MARK_COLOUR, poiType=labels[key], layer=LEGEND_LAYER - 1,
                            width=4.0, height=4.0)
            else:
                api.poi.setPosition(poi, mark.x_m, mark.y_m)
                api.poi.setType(poi, labels[key])
        self._marks = live
        self._ring(api, {v for m in live.values() if m.closed_s is None for v in (m.ego, m.foe) if v in present})

    def _ring(self, api, vehicles: set[str]) -> None:
        """Rings around ``vehicles`` (SUMO's highlight: a polygon that follows the vehicle), others removed."""
        gone, new = set(self._rings) - vehicles, vehicles - set(self._rings)
        if not gone and not new:
            return
        polygons = set(api.polygon.getIDList())
        for vid in gone:
            polygon = self._rings.pop(vid)
            if polygon in polygons:  # SUMO drops it with a vehicle that left
                api.polygon.remove(polygon)
                polygons.discard(polygon)
        for vid in new:
            api.vehicle.highlight(vid, MARK_COLOUR, -1, -1, -1, 0)
            after = set(api.polygon.getIDList())
            self._rings[vid] = next(iter(after - polygons), f"{vid}_hl0")
            polygons = after

    def _follow(self, api, open_marks: list[ConflictMark]) -> None:
        if not self.follow or not open_marks:
            return
        if self._centre is not None:
            x, y = api.gui.getOffset(VIEW)
            if math.hypot(x - self._centre[0], y - self._centre[1]) > 1.0:
                self.follow = False  # the user moved the view: leave it to them
                return
        else:
            api.gui.setZoom(VIEW, FOLLOW_ZOOM)
        worst = min(open_marks, key=lambda m: (m.severity_s, m.key))
        api.gui.setOffset(VIEW, worst.x_m, worst.y_m)
        self._centre = (worst.x_m, worst.y_m)

    def _draw_legend(self, api, boundary) -> None:
        (x0, y0), (x1, y1) = boundary
        box = (round(x0, 1), round(y0, 1), round(x1, 1), round(y1, 1))
        if box == self._legend_box:
            return
        side = 0.02 * (x1 - x0)
        labels = ["P < 0.1"] + [f"P >= {lvl:g}" for lvl in RISK_LEVELS]
        panel = [(x0 + 0.5 * side, y1 - 0.5 * side), (x0 + 6.5 * side, y1 - 0.5 * side),
                 (x0 + 6.5 * side, y1 - 12.5 * side), (x0 + 0.5 * side, y1 - 12.5 * side)]
        if self._legend_box is None:
            api.polygon.add("legend panel", panel, (255, 255, 255, 230), fill=True, layer=LEGEND_LAYER - 0.5)
        else:
            api.polygon.setShape("legend panel", panel)
        for i, (colour, text) in enumerate(zip(RISK_COLOURS, labels)):
            left, top = x0 + side, y1 - side * (1.0 + 2.0 * i)
            shape = [(left, top), (left + side, top), (left + side, top - side), (left, top - side)]
            poly, poi = f"legend {i}", f"legend {i} text"
            text_at = (left + 4.0 * side, top - 0.3 * side)
            if self._legend_box is None:
                api.polygon.add(poly, shape, colour, fill=True, layer=LEGEND_LAYER)
                api.poi.add(poi, *text_at, (0, 0, 0, 0), poiType=text, layer=LEGEND_LAYER, width=0.1, height=0.1)
            else:
                api.polygon.setShape(poly, shape)
                api.poi.setPosition(poi, *text_at)
        self._legend_box = box

    def screenshot(self, path: str) -> dict:
        """Ask sumo-gui to write the view to ``path`` (PNG; SUMO writes it when it draws the next step) and
        return what it shows: ``{"boundary": [[x0, y0], [x1, y1]], "vehicles": {id: {"x_m", "y_m", "class"}},
        "conflicts": [label, ...]}`` (network coordinates, SUMO's vehicle position = front bumper)."""
        api = libsumo()
        api.gui.screenshot(VIEW, str(path))
        (x0, y0), (x1, y1) = api.gui.getBoundary(VIEW)
        vehicles = {}
        for vid, cls in self._class.items():
            x, y = api.vehicle.getPosition(vid)
            if x0 <= x <= x1 and y0 <= y <= y1:
                vehicles[vid] = {"x_m": float(x), "y_m": float(y), "class": int(cls)}
        return {"boundary": [[float(x0), float(y0)], [float(x1), float(y1)]], "vehicles": vehicles,
                "conflicts": [m.label() for m in self._marks.values()]}
