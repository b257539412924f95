"""Does a driver population collide on a real network? SUMO's own collision output over a scenario.

The pair replay of a calibration (:mod:`sumo_ai2.sim.replay`) has a real, smooth leader and no lane change;
on a network the leaders are simulated drivers too, and cut-ins happen, so a population's reaction delays can
amplify along a queue (string instability) into collisions the replay never sees. This runs a scenario's
``.sumocfg`` with its vehicle types replaced by a given additional file (SUMO's ``--additional-files``
overrides the configuration's) and counts SUMO's collisions (``--collision-output``).
"""

from __future__ import annotations

import subprocess
import tempfile
from pathlib import Path

from lxml import etree

from sumo_ai2.clock import DT_S
from sumo_ai2.sim._libsumo import sumo_binary


def network_collisions(sumocfg: str | Path, vtypes_xml: bytes, end_s: float, seed: int) -> dict:
    """Run ``sumocfg`` until ``end_s`` with ``vtypes_xml`` as its additional file.

    Returns:
        ``{"sumocfg", "end_s", "seed", "collisions", "colliding_pairs", "first_s"}``: SUMO's collision records
        (one per colliding pair and step), the distinct (collider, victim) pairs, the first collision's time.

    Raises:
        RuntimeError: SUMO failed (its last stderr line).
    """
    with tempfile.TemporaryDirectory(prefix="sumo_ai2_collisions_") as tmp:
        additional = Path(tmp) / "vtypes.add.xml"
        additional.write_bytes(vtypes_xml)
        out = Path(tmp) / "collisions.xml"
        done = subprocess.run(
            [str(sumo_binary("sumo")), "-c", str(Path(sumocfg).resolve()), "--additional-files", str(additional),
             "--end", f"{end_s:g}", "--step-length", f"{DT_S}", "--seed", str(seed), "--no-step-log",
             "--no-warnings", "--collision-output", str(out), "--duration-log.statistics", "false"],
            capture_output=True, text=True)
        if done.returncode != 0:
            lines = [ln for ln in done.stderr.strip().splitlines() if ln.strip()]
            raise RuntimeError(f"sumo on {sumocfg}: {lines[-1] if lines else done.returncode}")
        records = list(etree.parse(str(out)).getroot()) if out.stat().st_size else []
    pairs = {(r.get("collider"), r.get("victim")) for r in records}
    return {"sumocfg": str(sumocfg), "end_s": end_s, "seed": seed, "collisions": len(records),
            "colliding_pairs": len(pairs), "first_s": min((float(r.get("time")) for r in records), default=None)}
