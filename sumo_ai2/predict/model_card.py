"""A checkpoint's validation card: how well its P(conflict) predicted realized near-misses on held-out data.

The card is ``<checkpoint>.validation.json`` beside the checkpoint file (``sumo_ai2/checkpoints/highway.
validation.json`` for the shipped ``highway``): ``{"checkpoint": NAME, "validations": [ENTRY, ...]}``, one
entry per held-out data set, each the essentials of a ``sumo-ai2 validate`` document (:func:`card_entry`).
``sumo-ai2 validate ... --card FILE [--card-label TEXT]`` adds (or replaces, for the same label) an entry;
``report.html`` shows the card of the run's checkpoint, so every report says how far its P(conflict) can be
trusted.

Each entry keeps its pairs' cell statistics (``calibration_data``, :func:`~sumo_ai2.predict.recalibration.
cell_stats`), so that ``--fit-calibration`` fits the card's ``calibration`` block (the map of P(conflict) the
analysis applies, :mod:`~sumo_ai2.predict.recalibration`) on every entry's pairs together, with
``fitted_on`` naming the entries.
"""

from __future__ import annotations

import json
from pathlib import Path

from sumo_ai2.errors import UserError
from sumo_ai2.jsonio import write_json

#: The scores a card keeps (the shipped rule, the classic measures it is compared with).
CARD_SCORES = ("rule", "rule_recalibrated", "rule_recalibrated_crossfit", "classic_ttc_2d", "lane_ttc")


def card_path(checkpoint_file: Path) -> Path:
    return Path(checkpoint_file).with_suffix(".validation.json")


def card_entry(doc: dict, label: str) -> dict:
    """The essentials of one validation document (validation.json) under ``label``."""
    return {"label": label, "frames": doc.get("frames"), "pairs": doc["pairs"], "positives": doc["positives"],
            "near_miss": doc["label"], "rule_behaviours": doc["rule_behaviours"],
            "scores": {k: doc["scores"][k] for k in CARD_SCORES if k in doc["scores"]},
            "reliability": {k: doc["reliability"][k] for k in CARD_SCORES if k in doc["reliability"]},
            "rule_decision": {k: v for k, v in doc["rule_decision"].items() if k != "levels"},
            "rule_decision_recalibrated": doc.get("rule_decision_recalibrated", {}),
            "ece_p_ge_0.1_floor": doc.get("ece_p_ge_0.1_floor", {}), "calibration_data": doc.get("calibration_data")}


def other_stats(card: dict | None, label: str) -> list[dict]:
    """The ``calibration_data`` of the card's entries other than ``label`` (the data a fit pools with)."""
    return [v["calibration_data"] for v in (card or {}).get("validations", [])
            if v.get("label") != label and v.get("calibration_data")]


def load_card(path: Path) -> dict | None:
    """The card at ``path``, None when there is none (a damaged card is a one-line error)."""
    if not Path(path).is_file():
        return None
    try:
        card = json.loads(Path(path).read_text())
        if not isinstance(card.get("validations"), list):
            raise ValueError("no 'validations' list")
        return card
    except (ValueError, AttributeError) as exc:
        raise UserError(f"validation card {path}: {exc}") from None


def add_to_card(path: Path, checkpoint: str, doc: dict, label: str) -> dict:
    """Add ``doc`` under ``label`` to the card at ``path`` (created if missing; same label replaced)."""
    card = load_card(path) or {"checkpoint": checkpoint, "validations": []}
    entry = card_entry(doc, label)
    card["validations"] = [v for v in card["validations"] if v.get("label") != label] + [entry]
    if "calibration" in doc:  # fitted on this entry and the card's others (other_stats)
        card["calibration"] = {**doc["calibration"], "fitted_on": [v["label"] for v in card["validations"]
                                                                   if v.get("calibration_data")]}
    write_json(path, card)
    return card


def domain_verdict(domain: dict | None, network: dict, classes_seen=()) -> dict:
    """Whether a run's network (:func:`sumo_ai2.sim.network_profile.profile`) and vehicle classes lie inside a
    checkpoint's training domain (its model card's ``domain``): ``{"inside": bool, "reasons": [..]}``.

    Outside when the network has traffic lights and the domain has none, when its share of fast lanes
    (>= 60 km/h, by length) is below the domain's ``min_fast_share``, or when a vehicle class the domain does
    not list takes part. A checkpoint without a ``domain`` is taken as valid everywhere (a user's own model).
    """
    if not domain:
        return {"inside": True, "reasons": [], "domain": None}
    reasons = []
    if network.get("traffic_lights", 0) and not domain.get("traffic_lights", False):
        reasons.append(f"{network['traffic_lights']} signalised junctions (trained without traffic lights)")
    share, least = network.get("fast_share", 1.0), domain.get("min_fast_share", 0.0)
    if share < least:
        reasons.append(f"{share:.0%} of the lane length is fast (>= 60 km/h); trained on networks with at least "
                       f"{least:.0%}")
    known = set(domain.get("vehicle_classes", ()))
    other = sorted(set(classes_seen) - known) if known else []
    if other:
        reasons.append(f"vehicle classes not in training: {', '.join(other)}")
    return {"inside": not reasons, "reasons": reasons, "domain": domain.get("description", "")}


def checkpoint_domain(checkpoint_file: Path) -> dict | None:
    """The ``domain`` of the model card ``<checkpoint>.json`` beside a checkpoint file (None without one)."""
    path = Path(checkpoint_file).with_suffix(".json")
    if not path.is_file():
        return None
    try:
        return json.loads(path.read_text()).get("domain")
    except (ValueError, AttributeError) as exc:
        raise UserError(f"model card {path}: {exc}") from None
