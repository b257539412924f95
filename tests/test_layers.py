"""The package's rooms import one way: no arrow runs back up the layer order (issue 20)."""

import ast
from pathlib import Path

import sumo_ai2

ROOT = Path(sumo_ai2.__file__).parent
#: Lower rooms first; a module may import only from its own room and the rooms before it. ``base`` is the
#: package's top-level helper modules (arrays, atomic, errors, jsonio, paths, ...); ``cli`` the entry point.
ORDER = ("base", "dynamics", "safety", "records", "data", "sim", "calibration", "predict", "analysis", "report", "run", "study",
         "cli")
#: Known back-arrows, each with its reason; the list may only shrink.
ALLOWED: set[tuple[str, str]] = set()


def _room(parts) -> str:
    if len(parts) > 1 and (ROOT / parts[0]).is_dir():
        return parts[0]
    return "cli" if parts[0] in ("cli", "__main__") else "base"


def test_imports_run_one_way():
    back = []
    for path in ROOT.rglob("*.py"):
        rel = path.relative_to(ROOT)
        src = _room(rel.with_suffix("").parts)
        for node in ast.walk(ast.parse(path.read_text())):
            names = [node.module] if isinstance(node, ast.ImportFrom) and node.module else \
                [a.name for a in node.names] if isinstance(node, ast.Import) else []
            for name in names:
                if not name.startswith("sumo_ai2."):
                    continue
                dst = _room(name.split(".")[1:])
                if ORDER.index(dst) > ORDER.index(src) and (rel.as_posix(), dst) not in ALLOWED:
                    back.append(f"{rel} ({src}) imports {name} ({dst})")
    assert back == []


def test_only_sim_imports_libsumo_and_sumolib():
    offenders = [str(p.relative_to(ROOT)) for p in ROOT.rglob("*.py") if p.relative_to(ROOT).parts[0] != "sim"
                 and any(isinstance(n, (ast.Import, ast.ImportFrom)) and any(
                     (a.name if isinstance(n, ast.Import) else n.module or "").split(".")[0] in ("libsumo", "sumolib", "traci")
                     for a in n.names) for n in ast.walk(ast.parse(p.read_text())))]
    assert offenders == []


def _imports(rel: str) -> set[str]:
    """The sumo_ai2 modules a package file imports."""
    tree = ast.parse((ROOT / rel).read_text())
    out = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module:
            out.add(node.module)
        elif isinstance(node, ast.Import):
            out.update(a.name for a in node.names)
    return {m for m in out if m.startswith("sumo_ai2.")}


def test_the_road_context_is_a_record_both_sides_share():
    """The step's road context (records/road_context.py) is built in sim/ (sim/roads.py) or from the learnt lanes
    (analysis/learnt_roads.py) and read by the step (analysis/step.py), which never reads the simulation."""
    assert not any(m.startswith(("sumo_ai2.sim", "sumo_ai2.analysis")) for m in _imports("records/road_context.py"))
    assert "sumo_ai2.records.road_context" in _imports("sim/roads.py")
    assert "sumo_ai2.records.road_context" in _imports("analysis/learnt_roads.py")
    for rel in ("analysis/step.py", "analysis/learnt_roads.py", "analysis/prime.py"):
        assert not any(m.startswith("sumo_ai2.sim") and m != "sumo_ai2.sim.history" for m in _imports(rel)), rel
