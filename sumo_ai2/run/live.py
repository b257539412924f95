"""A run watched in sumo-gui (``sumo-ai2 run --gui``): the analysis fed to the live view, and its screenshots.

The view itself (colours, markers, legend, following) is :class:`~sumo_ai2.sim.gui.LiveView`, in ``sim/`` with the
rest of the simulation; this module turns the analysis' open conflicts into its markers after each analysis step
and asks for screenshots: every ``every_s`` simulated seconds of the analysed window (``<stem>_<t>s.png`` beside
``screenshot``) and at the last step (``screenshot``), each with ``<name>.view.json`` beside it: the view's
boundary, the vehicles it shows with their colour class, the conflict labels. sumo-gui writes a screenshot when it draws the next step,
so the last one is asked one step before the end.
"""

from __future__ import annotations

import math
import os
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from sumo_ai2.clock import DT_S
from sumo_ai2.errors import UserError
from sumo_ai2.jsonio import write_json
from sumo_ai2.records.schema import ConflictEvent
from sumo_ai2.sim.gui import ConflictMark, LiveView


@dataclass(frozen=True)
class LiveOptions:
    """What ``--gui`` asks for.

    Attributes:
        screenshot: PNG written at the end of the run, or None.
        every_s: also a PNG every so many simulated seconds of the analysed window [s], or None.
        follow: the view follows the most critical open conflict until the user moves it.
    """

    screenshot: Path | None = None
    every_s: float | None = None
    follow: bool = True


def mark_of(event: ConflictEvent) -> ConflictMark:
    """The marker of an open conflict event: at the ego's current place, its smallest HF-TTC over behaviours
    and its minimum lane TTC so far."""
    hf = min(event.min_hfttc_s.values(), default=math.inf)
    ttc = event.min_ttc.value
    x, y = event.last_xy_m
    return ConflictMark(event.ego, event.foe, event.conflict_type or "conflict", float(x), float(y),
                        hf if math.isfinite(hf) else None,
                        float(ttc) if ttc is not None and math.isfinite(ttc) else None)


class LiveRun:
    """Feeds one run's analysis to the live view (module docstring)."""

    def __init__(self, options: LiveOptions):
        self.options = options
        self.view = LiveView(follow=options.follow)
        self._next_shot_s: float | None = None
        self.written: list[Path] = []
        self._t_s = 0.0

    def after_step(self, t_s: float, tracker, window_begin_s: float, last: bool,
                   present: Sequence[str] | None = None) -> None:
        """After the analysis of the step at ``t_s`` (``last``: the run's last step is next; ``present``: the
        vehicles in the simulation, when the caller read them this step)."""
        self._t_s = t_s
        risk, events = tracker.live()
        self.view.update(t_s, risk, [mark_of(e) for e in events], present)
        opts = self.options
        if opts.every_s and opts.screenshot is not None:
            if self._next_shot_s is None:
                self._next_shot_s = window_begin_s
            if t_s >= self._next_shot_s - DT_S / 2:
                self._shoot(opts.screenshot.with_name(f"{opts.screenshot.stem}_{t_s:.1f}s.png"))
                self._next_shot_s += opts.every_s
        if last and opts.screenshot is not None:
            self._shoot(opts.screenshot)

    def final(self) -> None:
        """The end screenshot where the end of the analysis was not known a step ahead (a recording)."""
        if self.options.screenshot is not None and self.options.screenshot not in self.written:
            self._shoot(self.options.screenshot)

    def _shoot(self, path: Path) -> None:
        path.parent.mkdir(parents=True, exist_ok=True)
        shown = self.view.screenshot(str(path.resolve()))
        shown["time_s"] = self._t_s
        write_json(path.with_suffix(".view.json"), shown)
        self.written.append(path)


def add_gui_arguments(p) -> None:
    """The ``--gui`` options of ``run`` and ``analyze``."""
    gui = p.add_argument_group("live view in sumo-gui")
    gui.add_argument("--gui", action="store_true",
                     help="watch the analysis in sumo-gui: vehicles coloured by P(conflict), conflicts marked where "
                          "they are; pausing sumo-gui pauses the analysis, closing it stops it (complete: false)")
    gui.add_argument("--gui-screenshot", type=Path, default=None, metavar="FILE.png",
                     help="with --gui: write the view at the end")
    gui.add_argument("--gui-screenshot-every", type=float, default=None, metavar="S",
                     help="with --gui-screenshot: also every S simulated seconds of the analysed window "
                          "(FILE_<t>s.png beside it)")


def live_options(args) -> LiveOptions | None:
    """The :class:`LiveOptions` of ``--gui`` (None without it); one-line errors for the rest."""
    if not args.gui:
        for flag, value in (("--gui-screenshot", args.gui_screenshot), ("--gui-screenshot-every",
                                                                         args.gui_screenshot_every)):
            if value is not None:
                raise UserError(f"{flag} needs --gui")
        return None
    if not os.environ.get("DISPLAY"):
        raise UserError("--gui needs an X display: $DISPLAY is not set (on a headless machine: xvfb-run sumo-ai2 "
                        "... --gui)")
    every = args.gui_screenshot_every
    if every is not None and (args.gui_screenshot is None or not every > 0):
        raise UserError(f"--gui-screenshot-every {every:g}: needs --gui-screenshot and a positive number of seconds")
    shot = args.gui_screenshot
    if shot is not None and shot.suffix.lower() != ".png":
        raise UserError(f"--gui-screenshot {shot}: sumo-gui writes PNG files here (name it .png)")
    return LiveOptions(screenshot=shot.resolve() if shot is not None else None, every_s=every)
