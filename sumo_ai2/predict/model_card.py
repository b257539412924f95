"""A checkpoint's validation card: how well its P(conflict) predicted realized near-misses on held-out data.

The card is ``<checkpoint>.validation.json`` beside the checkpoint file (``sumo_ai2/checkpoints/highway.
validation.json`` for the shipped ``highway``): ``{"checkpoint": NAME, "validations": [ENTRY, ...]}``, one
entry per held-out data set, each the essentials of a ``sumo-ai2 validate`` document (:func:`card_entry`).
``sumo-ai2 validate ... --card FILE [--card-label TEXT]`` adds (or replaces, for the same label) an entry;
``report.html`` shows the card of the run's checkpoint, so every report says how far its P(conflict) can be
trusted.
"""

from __future__ import annotations

import json
from pathlib import Path

from sumo_ai2.errors import UserError
from sumo_ai2.jsonio import write_json

#: The scores a card keeps (the shipped rule, the classic measures it is compared with).
CARD_SCORES = ("rule", "classic_ttc_2d", "lane_ttc")


def card_path(checkpoint_file: Path) -> Path:
    return Path(checkpoint_file).with_suffix(".validation.json")


def card_entry(doc: dict, label: str) -> dict:
    """The essentials of one validation document (validation.json) under ``label``."""
    return {"label": label, "frames": doc.get("frames"), "pairs": doc["pairs"], "positives": doc["positives"],
            "near_miss": doc["label"], "rule_behaviours": doc["rule_behaviours"],
            "scores": {k: doc["scores"][k] for k in CARD_SCORES if k in doc["scores"]},
            "reliability": {"rule": doc["reliability"]["rule"]}}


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
    write_json(path, card)
    return card
