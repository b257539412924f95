"""Where a live run's drivers come from: a calibration record, or nobody's (summary.json ``extra.drivers``).

A vType drawn by a safety calibration carries ``<param key="sumo_ai2.calibration" value=RECORD>``
(:mod:`sumo_ai2.calibration.ship`); every other vType (a user's own, the shipped truck, SUMO's default) was never
calibrated to real conflict data, so the conflict counts of its vehicles are relative: good for comparing two
designs on the same traffic, not as absolute rates.
"""

from __future__ import annotations

from collections import Counter

from sumo_ai2.sim._libsumo import libsumo

CALIBRATION_PARAM = "sumo_ai2.calibration"
"""The vType ``<param>`` key naming the calibration record the driver was drawn from."""


class DriverOrigins:
    """Counts departed vehicles by vType (call :meth:`note_departed` after every step) and says what they are."""

    def __init__(self) -> None:
        self._by_type: Counter[str] = Counter()
        self._record: dict[str, str | None] = {}

    def note_departed(self) -> None:
        ls = libsumo()
        for vid in ls.simulation.getDepartedIDList():
            self._by_type[ls.vehicle.getTypeID(vid)] += 1

    def _record_of(self, vtype: str) -> str | None:
        if vtype not in self._record:
            self._record[vtype] = libsumo().vehicletype.getParameter(vtype, CALIBRATION_PARAM) or None
        return self._record[vtype]

    def summary(self) -> dict:
        """``{"vehicles", "calibrated_vehicles", "records", "uncalibrated_types", "verdict", "note"}``."""
        records: Counter[str] = Counter()
        uncalibrated: dict[str, int] = {}
        for vtype, n in sorted(self._by_type.items()):
            record = self._record_of(vtype)
            if record is None:
                uncalibrated[vtype] = n
            else:
                records[record] += n
        total, calibrated = sum(self._by_type.values()), sum(records.values())
        if total and calibrated == total:
            verdict, note = "calibrated", "Every vehicle's driver comes from a calibration to real conflict data."
        elif calibrated:
            share = 100.0 * (total - calibrated) / total
            verdict = "partly calibrated"
            note = (f"{share:.0f} % of the vehicles ({', '.join(uncalibrated)}) have drivers never calibrated to "
                    "real conflict data: their conflict counts are relative.")
        else:
            verdict = "not calibrated"
            note = ("No vehicle type of this scenario was calibrated to real conflict data: conflict counts are "
                    "relative (compare designs on the same traffic, not absolute rates).")
        return {"vehicles": total, "calibrated_vehicles": calibrated, "records": dict(records),
                "uncalibrated_types": uncalibrated, "verdict": verdict, "note": note}
