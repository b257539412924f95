"""``--compare-sumo-ssm``: run SUMO's own SSM device beside the analyzer and compare following conflicts.

The device is equipped on every vehicle with the same thresholds (TTC, DRAC, PET), a 50 m range and its
per-step trajectories (``timeSpan``/``TTCSpan``). After the run, each of our conflict events whose minimum
lane TTC is defined and of following type (SUMO encounter types 2 and 3) is matched with SUMO's
conflicts of the same vehicle pair (either view) whose time span contains our tMinTTC; SUMO's TTC **at that
same time** (nearest step within 0.15 s, where defined) is compared with ours. Reported: counts, matches, and
the median and median absolute difference (ours - SUMO's) [s]; also SUMO's following conflicts with a defined
minimum TTC that no event of ours overlaps.

Both TTCs are gap/dv along the lanes, evaluated every 0.1 s step (ours: :mod:`~sumo_ai2.analysis.encounters`,
with SUMO's own leader search), so the encounter minima are compared too: ``min_matched`` of our following
conflicts have a SUMO conflict of the same pair overlapping in time whose ``minTTC`` is defined, and
``median_abs_min_diff_s`` is the median of |our minTTC - SUMO's minTTC| over them.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
from lxml import etree

FOLLOWING_TYPES = {2, 3}


def ssm_device_args(path: Path, cfg) -> tuple[str, ...]:
    return ("--device.ssm.probability", "1", "--device.ssm.file", str(path),
            "--device.ssm.measures", "TTC DRAC PET",
            "--device.ssm.thresholds", f"{cfg.rule.ttc_threshold_s} {cfg.rule.drac_threshold_mps2} {cfg.rule.pet_threshold_s}",
            "--device.ssm.range", "50", "--device.ssm.extratime", "5", "--device.ssm.write-positions", "true",
            "--device.ssm.trajectories", "true")


def _floats(el, tag: str) -> np.ndarray:
    node = el.find(tag)
    if node is None:
        return np.zeros(0)
    return np.array([math.nan if v == "NA" else float(v) for v in node.get("values", "").split()])


def read_sumo_conflicts(path: Path) -> dict[tuple[str, str], list[dict]]:
    """Unordered pair -> SUMO's conflicts: begin, end, min_ttc, min_ttc_type, time (K,), ttc (K,)."""
    out: dict[tuple[str, str], list[dict]] = {}
    for _, el in etree.iterparse(str(path), tag="conflict"):
        mt = el.find("minTTC")
        value = mt.get("value") if mt is not None else "NA"
        kind = mt.get("type") if mt is not None else "NA"
        a, b = el.get("ego"), el.get("foe")
        out.setdefault((a, b) if a < b else (b, a), []).append({
            "begin": float(el.get("begin")), "end": float(el.get("end")),
            "min_ttc": math.nan if value == "NA" else float(value),
            "min_ttc_type": -1 if kind in (None, "NA") else int(float(kind)),
            "time": _floats(el, "timeSpan"), "ttc": _floats(el, "TTCSpan")})
        el.clear()
    return out


def compare_following(path: Path, events, tolerance_s: float = 0.15) -> dict:
    """Agreement of our lane TTC with SUMO's on following conflicts (see module docstring)."""
    if not Path(path).is_file():
        return {"error": f"{path}: SUMO wrote no SSM file"}
    sumo = read_sumo_conflicts(path)
    ours = [e for e in events if e.min_ttc.defined and e.min_ttc.type_code in FOLLOWING_TYPES]
    diffs, min_diffs = [], []
    for e in ours:
        key = (e.ego, e.foe) if e.ego < e.foe else (e.foe, e.ego)
        near = [c["min_ttc"] for c in sumo.get(key, ()) if math.isfinite(c["min_ttc"])
                and c["begin"] - 0.15 <= e.end_s and e.begin_s <= c["end"] + 0.15]
        if near:
            min_diffs.append(min(abs(e.min_ttc.value - v) for v in near))
    for e in ours:
        key = (e.ego, e.foe) if e.ego < e.foe else (e.foe, e.ego)
        t = e.min_ttc.time_s
        for c in sumo.get(key, ()):
            if c["time"].size == 0 or c["ttc"].size != c["time"].size:
                continue
            k = int(np.argmin(np.abs(c["time"] - t)))
            if abs(c["time"][k] - t) <= tolerance_s and math.isfinite(c["ttc"][k]):
                diffs.append(e.min_ttc.value - c["ttc"][k])
                break
    following = [(key, c) for key, cs in sumo.items() for c in cs
                 if c["min_ttc_type"] in FOLLOWING_TYPES and math.isfinite(c["min_ttc"]) and c["min_ttc"] > 0]
    covered = {((e.ego, e.foe) if e.ego < e.foe else (e.foe, e.ego), e.begin_s, e.end_s) for e in events}
    unmatched = sum(1 for key, c in following
                    if not any(k == key and b - 0.5 <= c["end"] and c["begin"] <= en + 0.5 for k, b, en in covered))
    d = np.asarray(diffs)
    md = np.asarray(min_diffs)
    return {
        "min_matched": len(min_diffs), "median_abs_min_diff_s": float(np.median(md)) if md.size else math.nan,
        "sumo_following_conflicts": len(following), "our_following_conflicts": len(ours), "matched": len(diffs),
        "sumo_without_our_event": unmatched,
        "median_diff_s": float(np.median(d)) if d.size else math.nan,
        "median_abs_diff_s": float(np.median(np.abs(d))) if d.size else math.nan,
    }
