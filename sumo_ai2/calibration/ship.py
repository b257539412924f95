"""The shipped car population: a SUMO ``vTypeDistribution`` of drivers drawn from a safety calibration.

SUMO draws one vType of the distribution for every departing vehicle, so a scenario's cars are a sample of the
calibrated population (SUMO's own way to sample driver parameters, as its ``createVehTypeDistribution.py``).
The drivers keep the shipped car's body and desired-speed attributes (length, width, maxSpeed, speedFactor,
colour); the calibration sets only the driver's (car following, reaction, perception).
"""

from __future__ import annotations

import copy
from collections.abc import Mapping
from pathlib import Path

import numpy as np
from lxml import etree

from sumo_ai2.atomic import atomic_write_bytes
from sumo_ai2.calibration.population import FAMILIES, draw_drivers
from sumo_ai2.errors import UserError

CAR_ID = "car"
"""Id of the shipped car (a vType or, calibrated, a vTypeDistribution) in ``routes/vtypes.add.xml``."""
CAR_BODY = {"vClass": "passenger", "length": "4.6", "width": "1.8", "maxSpeed": "50.0",
            "speedFactor": "normc(1.0,0.1,0.7,1.3)", "color": "yellow"}
"""Attributes of every shipped car that are not the driver's."""
SOURCE_PARAM = "sumo_ai2.calibration"
"""``<param>`` key on each drawn vType naming the record it comes from (read by the report's card)."""


def population_element(family: str, hyper: Mapping[str, float], n: int, seed: int, record: str,
                       body: Mapping[str, str] = CAR_BODY) -> etree._Element:
    """``<vTypeDistribution id="car">`` of ``n`` drivers ``car_0`` ... drawn with ``default_rng(seed)``."""
    dist = etree.Element("vTypeDistribution", id=CAR_ID)
    for i, driver in enumerate(draw_drivers(FAMILIES[family], hyper, n, np.random.default_rng(seed))):
        vtype = etree.SubElement(dist, "vType", {"id": f"{CAR_ID}_{i}", **body, **dict(driver.attributes),
                                                 "probability": f"{1.0 / n:.6f}"})
        for key, value in driver.params:
            etree.SubElement(vtype, "param", key=key, value=value)
        etree.SubElement(vtype, "param", key=SOURCE_PARAM, value=record)
    return dist


def population_file_text(dist: etree._Element, note: str) -> bytes:
    """``car_population.add.xml``: one ``<additional>`` holding the distribution."""
    root = etree.Element("additional")
    root.append(etree.Comment(f" {note} "))
    root.append(dist)
    return etree.tostring(root, pretty_print=True, xml_declaration=True, encoding="UTF-8")


def ship(vtypes_path: Path, dist: etree._Element) -> None:
    """Replace the car (``<vType id="car">`` or an earlier distribution) of ``vtypes_path`` by ``dist``, in place."""
    atomic_write_bytes(vtypes_path, shipped_text(vtypes_path, dist))


def shipped_text(vtypes_path: Path, dist: etree._Element) -> bytes:
    """The text of ``vtypes_path`` with its car replaced by a copy of ``dist`` (the file is not changed)."""
    dist = copy.deepcopy(dist)
    try:
        tree = etree.parse(str(vtypes_path), etree.XMLParser(remove_blank_text=False, resolve_entities=False))
    except (OSError, etree.XMLSyntaxError) as exc:
        raise UserError(f"{vtypes_path}: cannot read ({exc})") from None
    root = tree.getroot()
    old = [e for e in root if e.get("id") == CAR_ID]
    if len(old) != 1:
        raise UserError(f"{vtypes_path}: expected one vType or vTypeDistribution with id 'car', found {len(old)}")
    dist.tail = old[0].tail
    root.replace(old[0], dist)
    return etree.tostring(tree, xml_declaration=True, encoding="UTF-8")
