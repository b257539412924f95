"""``ssm.xml``: conflicts in the layout of SUMO's SSM device output, written incrementally.

A script written for SUMO's file reads ours unchanged::

    <SSMLog>
        <conflict begin="20.00" end="43.50" ego="host" foe="amb" conflictType="rear-end" angle="3.00" ...>
            <minTTC time="24.20" position="537.61,-4.80,16.13" type="2" value="1.97" speed="12.40"/>
            <maxDRAC time="24.20" position="..." type="2" value="2.67" speed="12.40"/>
            <PET time="NA" position="NA" type="NA" value="NA" speed="NA"/>
            <minTTC2D time="24.10" position="..." type="2" value="1.90" speed="12.40"/>
            <hfttc behaviour="average" time="24.00" pConflict="0.620" minHFTTC="1.800">
                <mode index="0" probability="0.400" value="1.800" ittc="0.556"/>
                ...
            </hfttc>
        </conflict>
    </SSMLog>

``begin end ego foe`` come first and in SUMO's order, and each element sits on its own line, so
``sumolib.xml.parse_fast`` works too. Our additions (attributes after ``foe``, ``<hfttc>`` children) are
ignored by readers that look only for SUMO's names. SUMO's measures are formatted like SUMO (two decimals,
``NA`` when undefined); HF-TTC ``inf`` is written ``INF``.

The measures mean what the device's mean (:mod:`sumo_ai2.analysis.encounters`): ``minTTC`` is the lane TTC
(follower to leader along the lanes) and ``maxDRAC`` its DRAC, ``PET`` the measured post-encroachment time,
each the extreme over the encounter at 0.1 s resolution and only where it passed its threshold (3 s, 3 m/s^2,
2 s by default; ``NA`` otherwise); ``minTTC2D`` (ours) is the constant-velocity 2-D TTC of the oriented boxes.
``begin``/``end`` span the encounter (the pair within 50 m on one level), as the device's do.

A path ending in ``.gz`` is written gzip-compressed (as SUMO does for its own outputs); every conflict is
flushed with a zlib sync flush, so a killed run leaves a file that ``zcat`` still reads up to its last
conflict. The file is written to a hidden temporary file beside the target and renamed on close. If the body of the
``with`` block raises (Ctrl-C included), the root element is still closed, a comment records the
interruption, and the (parseable, partial) file is renamed into place; ``summary.json`` says the run did not
complete.
"""

from __future__ import annotations

import gzip
import math
import os
from pathlib import Path
from types import TracebackType

from lxml import etree

from sumo_ai2 import __version__
from sumo_ai2.atomic import temp_path_for
from sumo_ai2.records.schema import BehaviourDistribution, ConflictEvent, MeasurePoint
from sumo_ai2.records.ssam import event_conflict_type
from sumo_ai2.safety import distributions

NA = "NA"

#: SUMO's element names for the three measure extremes, then ours (the 2-D TTC).
_MEASURES = (("minTTC", "min_ttc"), ("maxDRAC", "max_drac"), ("PET", "pet"), ("minTTC2D", "min_ttc_2d"))


def _f2(x: float | None) -> str:
    """SUMO's number format (two decimals); NA for None/NaN."""
    if x is None or math.isnan(x):
        return NA
    return f"{x:.2f}"


def _f3(x: float) -> str:
    if math.isnan(x):
        return NA
    if math.isinf(x):
        return "INF" if x > 0 else "-INF"
    return f"{x:.3f}"


def _position(p: MeasurePoint) -> str:
    if p.x_m is None or p.y_m is None:
        return NA
    coords = [p.x_m, p.y_m] + ([] if p.z_m is None or math.isnan(p.z_m) else [p.z_m])
    return ",".join(f"{c:.2f}" for c in coords)


def measure_element(tag: str, p: MeasurePoint) -> etree._Element:
    """``<minTTC time position type value speed/>``; every attribute ``NA`` when the measure is undefined."""
    if not p.defined:
        return etree.Element(tag, time=NA, position=NA, type=NA, value=NA, speed=NA)
    return etree.Element(
        tag,
        time=_f2(p.time_s),
        position=_position(p),
        type=NA if p.type_code is None else str(int(p.type_code)),
        value=_f2(p.value),
        speed=_f2(p.speed_mps),
    )


def _hfttc_element(d: BehaviourDistribution, min_hfttc_s: float | None) -> etree._Element:
    el = etree.Element("hfttc", behaviour=d.behaviour, time=_f2(d.time_s), pConflict=_f3(d.p_conflict))
    if min_hfttc_s is not None:
        el.set("minHFTTC", _f3(float(min_hfttc_s)))
    ittc = distributions.hf_ittc(d.hfttc_s)  # inf -> 0: no collision within the horizon
    for m, (h, p, i) in enumerate(zip(d.hfttc_s, d.probability, ittc)):
        etree.SubElement(el, "mode", index=str(m), probability=_f3(float(p)), value=_f3(float(h)),
                         ittc=_f3(float(i)))
    return el


def conflict_element(event: ConflictEvent) -> etree._Element:
    """Build one ``<conflict>`` element (SUMO's attributes first, then ours)."""
    el = etree.Element("conflict", begin=_f2(event.begin_s), end=_f2(event.end_s), ego=event.ego, foe=event.foe)
    kind = event_conflict_type(event)
    if kind is not None:
        el.set("conflictType", kind)
        el.set("angle", _f2(event.conflict_angle_deg))
    if event.edge:
        el.set("edge", event.edge)
    if event.lane:
        el.set("lane", event.lane)
    el.set("lanePos", _f2(event.lane_pos_m))
    el.set("pConflict", _f3(event.max_p_conflict))
    el.set("criterion", event.criterion)
    for tag, field in _MEASURES:
        el.append(measure_element(tag, getattr(event, field)))
    seen = set()
    for d in event.distributions:
        el.append(_hfttc_element(d, event.min_hfttc_s.get(d.behaviour)))
        seen.add(d.behaviour)
    for behaviour, value in event.min_hfttc_s.items():  # a minimum without a stored distribution
        if behaviour not in seen:
            etree.SubElement(el, "hfttc", behaviour=behaviour, minHFTTC=_f3(float(value)))
    return el


class SsmXmlWriter:
    """Stream :class:`ConflictEvent` records into an SSM-style XML file.

    Use as a context manager (or call :meth:`open` / :meth:`close`)::

        with SsmXmlWriter(run / "ssm.xml") as ssm:
            ssm.write(event)
    """

    def __init__(self, path: str | os.PathLike, *, indent: str = "    ") -> None:
        self.path = Path(path)
        self.count = 0
        self._indent = indent
        self._tmp: Path | None = None
        self._raw = None  # the temporary file itself (under the gzip stream for a .gz path)
        self._file = None
        self._cm = None  # the etree.xmlfile context manager
        self._xf = None  # its incremental writer
        self._root = None  # the <SSMLog> element context

    def open(self) -> SsmXmlWriter:
        """Create the temporary file and write the declaration and the opening ``<SSMLog>``."""
        self._tmp = temp_path_for(self.path)
        try:
            self._raw = self._file = open(self._tmp, "wb")
            if self.path.suffix == ".gz":  # fixed name and mtime in the header: same run, same bytes
                self._file = gzip.GzipFile(filename=self.path.stem, mode="wb", fileobj=self._raw, mtime=0)
            self._file.write(f'<?xml version="1.0" encoding="UTF-8"?>\n\n'
                             f"<!-- generated by sumo-ai2 {__version__} -->\n\n".encode())
            self._cm = etree.xmlfile(self._file, encoding="UTF-8")
            self._xf = self._cm.__enter__()
            self._root = self._xf.element("SSMLog")
            self._root.__enter__()
            self._xf.write("\n")
        except BaseException:
            self._close_files()
            self._tmp.unlink(missing_ok=True)
            self._xf = None
            raise
        return self

    def write(self, event: ConflictEvent) -> None:
        """Append one conflict (flushed to disk, so a killed process loses at most the open element)."""
        if self._xf is None:
            raise RuntimeError("SsmXmlWriter is not open")
        el = conflict_element(event)
        etree.indent(el, space=self._indent, level=1)
        self._xf.write(self._indent, el, "\n")
        self._xf.flush()
        self._file.flush()  # into the OS (a gzip sync flush for .gz)
        self.count += 1

    def close(self, interrupted: BaseException | None = None) -> None:
        """Close ``</SSMLog>`` and rename the file into place (also after an interruption)."""
        if self._xf is None:
            return
        try:
            if interrupted is not None:
                note = f" interrupted ({type(interrupted).__name__}): the file holds the conflicts up to here "
                self._xf.write(self._indent, etree.Comment(note), "\n")
            self._root.__exit__(None, None, None)
            self._cm.__exit__(None, None, None)
            self._file.write(b"\n")
        finally:
            self._close_files()
            self._xf = self._cm = self._root = None
        os.replace(self._tmp, self.path)

    def _close_files(self) -> None:
        for f in (self._file, self._raw):  # the gzip stream first (it writes its trailer), then the file
            if f is not None:
                f.close()
        self._file = self._raw = None

    def __enter__(self) -> SsmXmlWriter:
        return self.open()

    def __exit__(self, exc_type: type | None, exc: BaseException | None, tb: TracebackType | None) -> None:
        self.close(interrupted=exc)
