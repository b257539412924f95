"""SUMO fcd-output files as vehicle frames (streamed with lxml ``iterparse``, never loaded whole).

An fcd-output (``--fcd-output F``, plain or ``.xml.gz``) holds one ``<timestep time>`` per step with one
``<vehicle id x y z angle type speed pos lane slope [acceleration]>`` per vehicle; ``x, y, z`` are the front
bumper's centre and ``angle`` SUMO's compass degrees, converted here as for live frames
(:func:`~sumo_ai2.sim.state.sumo_to_package`). Vehicle sizes are not in the file: they come from the vTypes
of the route and additional files (:func:`vtype_sizes`), SUMO's defaults per vehicle class where a vType
leaves them out, or the file's own ``length``/``width`` attributes when it has them. Without an
``acceleration`` attribute (``--fcd-output.acceleration``) the acceleration is the speed difference to the
vehicle's previous step over the step length (0 at its first step). Persons are skipped.
"""

from __future__ import annotations

import gzip
from dataclasses import dataclass
from collections.abc import Iterable, Iterator, Sequence
from pathlib import Path

import numpy as np
from lxml import etree

from sumo_ai2.errors import UserError
from sumo_ai2.xmlsafe import refuse_entities
from sumo_ai2.sim.state import VehicleFrame, sumo_to_package

#: SUMO's default length and width per vehicle class [m] (the vType defaults of SUMO's documentation).
CLASS_SIZE_M = {
    "passenger": (5.0, 1.8), "private": (5.0, 1.8), "taxi": (5.0, 1.8), "evehicle": (5.0, 1.8),
    "truck": (7.1, 2.4), "trailer": (16.5, 2.55), "bus": (12.0, 2.5), "coach": (14.0, 2.6),
    "delivery": (6.5, 2.16), "emergency": (6.5, 2.16), "authority": (5.0, 1.8), "army": (5.0, 1.8),
    "motorcycle": (2.2, 0.9), "moped": (2.1, 0.8), "bicycle": (1.6, 0.65), "tram": (22.0, 2.4),
    "rail_urban": (36.5, 3.0), "rail": (67.0, 2.84), "rail_electric": (25.0, 2.84),
}
DEFAULT_TYPE = ("DEFAULT_VEHTYPE", 5.0, 1.8, "passenger")


def _open(path: Path):
    return gzip.open(path, "rb") if path.suffix == ".gz" else open(path, "rb")


def vtype_sizes(files: Iterable[Path]) -> dict[str, tuple[float, float, str]]:
    """vType id -> (length, width, vClass) from route/additional files (SUMO's class defaults filled in)."""
    out = {DEFAULT_TYPE[0]: DEFAULT_TYPE[1:]}
    for path in files:
        refuse_entities(path, "vType")
        try:
            with _open(Path(path)) as f:
                for _, el in etree.iterparse(f, tag="vType", resolve_entities=False, no_network=True):
                    vclass = el.get("vClass", "passenger")
                    length, width = CLASS_SIZE_M.get(vclass, CLASS_SIZE_M["passenger"])
                    out[el.get("id")] = (float(el.get("length", length)), float(el.get("width", width)), vclass)
                    el.clear()
        except (etree.XMLSyntaxError, OSError, ValueError) as exc:
            raise UserError(f"{path}: cannot read vTypes: {' '.join(str(exc).split())}") from None
    return out


def _timesteps(path: Path):
    """The ``<timestep>`` elements of an fcd-output, streamed (each cleared after use)."""
    refuse_entities(path, "fcd-output")
    try:
        with _open(Path(path)) as f:
            for _, step in etree.iterparse(f, tag="timestep", resolve_entities=False, no_network=True,
                                           huge_tree=True):
                yield step
                step.clear()
                while step.getprevious() is not None:
                    del step.getparent()[0]
    except etree.XMLSyntaxError as exc:
        raise UserError(f"{path}: malformed fcd-output XML: {' '.join(str(exc).split())}") from None
    except (OSError, EOFError) as exc:  # e.g. a truncated .gz
        raise UserError(f"{path}: cannot read: {exc}") from None


@dataclass(frozen=True)
class FcdScan:
    """What one pass over an fcd-output tells before the analysis: each vehicle's recorded route (its edges in
    the order the file shows it on them, junction-internal edges left out;
    :class:`~sumo_ai2.sim.recorded.RecordedRoutes`), the first and last time [s], the number of timesteps and the
    vehicles of the last one (still on the road when the recording ends)."""

    routes: dict[str, tuple[str, ...]]
    first_s: float
    last_s: float
    steps: int
    last_ids: frozenset[str]


def read_vehroutes(path: Path) -> dict[str, tuple[str, ...]]:
    """Vehicle id -> route edges of a SUMO ``--vehroute-output`` (plain or ``.gz``; the last route of each)."""
    refuse_entities(path, "vehroute-output")
    routes: dict[str, tuple[str, ...]] = {}
    try:
        with _open(Path(path)) as f:
            for _, el in etree.iterparse(f, tag="vehicle", resolve_entities=False, no_network=True):
                edges = [r.get("edges", "") for r in el.iter("route")]
                if edges and edges[-1]:
                    routes[el.get("id")] = tuple(edges[-1].split())
                el.clear()
    except (etree.XMLSyntaxError, OSError, EOFError) as exc:
        raise UserError(f"{path}: cannot read the vehicle routes: {' '.join(str(exc).split())}") from None
    return routes


def _check_step(path: Path, line: int, prev_t: float | None, t: float, step_s: float | None) -> None:
    """Times must increase, by ``step_s`` when given: otherwise a one-line error naming the file and line."""
    if prev_t is None:
        return
    if t <= prev_t:
        raise UserError(f"{path}: line {line}: timestep time {t:g} s does not follow {prev_t:g} s (times must "
                        "increase)")
    if step_s is not None and abs(t - prev_t - step_s) > 1e-6:
        raise UserError(f"{path}: line {line}: step of {t - prev_t:g} s from {prev_t:g} s; the analysis needs "
                        f"{step_s:g} s steps (run SUMO with --step-length {step_s:g})")


def scan_fcd(path: Path, step_s: float | None = None) -> FcdScan:
    """One streamed pass over an fcd-output (:class:`FcdScan`); times checked as by :func:`read_fcd_frames`."""
    routes: dict[str, list[str]] = {}
    first = last = float("nan")
    steps = 0
    ids: list[str] = []
    for step in _timesteps(path):
        ids = []
        try:
            t = float(step.get("time"))
        except (TypeError, ValueError):
            raise UserError(f"{path}: line {step.sourceline}: <timestep> without a numeric time") from None
        _check_step(path, step.sourceline, None if steps == 0 else last, t, step_s)
        first, last = (t if steps == 0 else first), t
        steps += 1
        for v in step.iterchildren("vehicle"):
            ids.append(v.get("id"))
            lane = v.get("lane") or ""
            edge = lane.rpartition("_")[0]
            if not edge or edge.startswith(":"):
                continue
            seen = routes.setdefault(v.get("id"), [])
            if not seen or seen[-1] != edge:
                seen.append(edge)
    return FcdScan({k: tuple(v) for k, v in routes.items()}, first, last, steps, frozenset(ids))


def read_fcd_frames(path: Path, sizes: dict[str, tuple[float, float, str]] | None = None,
                    step_s: float | None = None) -> Iterator[VehicleFrame]:
    """The frames of an fcd-output file, one per ``<timestep>`` (module docstring). Times must increase (and,
    with ``step_s``, by that step): otherwise a one-line error naming the file and line."""
    sizes = sizes or {DEFAULT_TYPE[0]: DEFAULT_TYPE[1:]}
    prev_speed: dict[str, float] = {}
    prev_t, line = None, 0
    try:
        for step in _timesteps(path):
            line = step.sourceline
            t = float(step.get("time"))
            dt = None if prev_t is None else t - prev_t
            _check_step(path, step.sourceline, prev_t, t, step_s)
            prev_t = t
            rows = [v for v in step if v.tag == "vehicle"]
            yield _frame(t, rows, sizes, prev_speed, dt)
    except (TypeError, ValueError, KeyError) as exc:
        raise UserError(f"{path}: line {line}: not an fcd-output timestep ({type(exc).__name__}: {exc})") from None


def _frame(t: float, rows: Sequence, sizes, prev_speed: dict[str, float], dt: float | None) -> VehicleFrame:
    n = len(rows)
    ids = tuple(v.get("id") for v in rows)
    num = {k: np.array([float(v.get(k, "0")) for v in rows]) for k in ("x", "y", "z", "angle", "speed", "pos",
                                                                        "slope")}
    kinds = [sizes.get(v.get("type"), sizes.get(DEFAULT_TYPE[0], DEFAULT_TYPE[1:])) for v in rows]
    length = np.array([float(v.get("length", k[0])) for v, k in zip(rows, kinds)])
    width = np.array([float(v.get("width", k[1])) for v, k in zip(rows, kinds)])
    if n and rows[0].get("acceleration") is not None:
        accel = np.array([float(v.get("acceleration", "0")) for v in rows])
    else:
        accel = np.array([(s - prev_speed[i]) / dt if dt and i in prev_speed else 0.0
                          for i, s in zip(ids, num["speed"])])
    prev_speed.clear()
    prev_speed.update(zip(ids, num["speed"]))
    centre, heading = sumo_to_package(np.column_stack([num["x"], num["y"], num["z"]]).reshape(n, 3), num["angle"],
                                      length)
    lanes = tuple(v.get("lane", "") for v in rows)
    split = [lane.rpartition("_") for lane in lanes]
    return VehicleFrame(
        ids=ids, time_s=t, xyz_m=centre, heading_rad=heading, speed_mps=num["speed"], accel_mps2=accel,
        slope_rad=np.radians(num["slope"]), length_m=length, width_m=width, lane_pos_m=num["pos"],
        lat_pos_m=np.array([float(v.get("posLat", "0")) for v in rows]),
        edge_id=tuple(e if i.isdigit() else lane for (e, _, i), lane in zip(split, lanes)), lane_id=lanes,
        vclass=tuple(k[2] for k in kinds),
        lane_index=np.array([int(i) if i.isdigit() else -1 for _, _, i in split], dtype=np.int64))
