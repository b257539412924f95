"""No function of the package is longer than ``MAX_LINES`` lines (its signature, docstring and body): a reader
can take in each at once."""

import ast
from pathlib import Path

import sumo_ai2

ROOT = Path(sumo_ai2.__file__).parent
MAX_LINES = 60
#: Known longer functions, each outside this change's rooms; the list may only shrink.
ALLOWED: set[tuple[str, str]] = set()


def test_no_function_is_over_the_limit():
    long = []
    for path in sorted(ROOT.rglob("*.py")):
        rel = path.relative_to(ROOT).as_posix()
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                lines = node.end_lineno - node.lineno + 1
                if lines > MAX_LINES and (rel, node.name) not in ALLOWED:
                    long.append(f"{rel}: {node.name} ({lines} lines)")
    assert long == []


def test_the_allowed_list_only_names_long_functions():
    """An entry of ``ALLOWED`` that is no longer over the limit is taken off."""
    lengths = {}
    for rel, name in ALLOWED:
        for node in ast.walk(ast.parse((ROOT / rel).read_text())):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)) and node.name == name:
                lengths[(rel, name)] = node.end_lineno - node.lineno + 1
    assert all(lengths.get(key, 0) > MAX_LINES for key in ALLOWED), lengths
