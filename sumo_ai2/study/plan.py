"""Study files: a base scenario, a parameter grid and replication seeds -> the list of runs to make.

A study file (TOML, ``analyzer/study_*.toml``)::

    [study]
    name = "demand"               # default: the file name without "study_"
    scenario = "free"             # a shipped scenario name, or a scenario .toml relative to this file
    seeds = [1, 2, 3]             # replications: every grid point runs once per seed (default [42])
    workers = 2                   # Dask worker processes on this machine (default 2)

    [set]                         # overrides applied to every run (the keys of `sumo-ai2 run --set`)
    "scenario.duration_s" = 120

    [grid]                        # one list per key; the runs are their cartesian product
    "scenario.scale" = [0.8, 1.0, 1.2]
    "analysis.hf_ttc_threshold_s" = [2.0, 3.0]

Runs are listed in grid order (the last key varies fastest), seeds innermost; the first grid point is the
*base* design the others are compared with. A run's folder is named by a hash of its scenario and overrides
(``run-<10 hex>`` of the *resolved* scenario: every parameter, files relative to the project), so extending the
grid or the seeds later keeps every finished run valid, while editing the base scenario makes its runs new. Every run's scenario is resolved here, before anything runs, so a
bad key or value is a one-line error naming the study file and the key.
"""

from __future__ import annotations

import dataclasses
import hashlib
import itertools
import json
from pathlib import Path

from sumo_ai2.analysis.scenario import load_scenario
from sumo_ai2.errors import UserError
from sumo_ai2.paths import repo_root
from sumo_ai2.tomlio import load_toml

DEFAULT_WORKERS = 2
_STUDY_KEYS = {"name", "scenario", "seeds", "workers"}


@dataclasses.dataclass(frozen=True)
class RunSpec:
    """One run of a study.

    Attributes:
        run_id: folder name inside the study folder: ``run-`` and 10 hex digits of the hash of its resolved
            scenario.
        point: index of its grid point (0 = the base design).
        params: grid key -> value of this point (in the study file's order).
        seed: its SUMO seed.
        overrides: the ``--set KEY=VALUE`` strings of ``sumo-ai2 run`` ([set], then the point, then the seed).
    """

    run_id: str
    point: int
    params: dict
    seed: int
    overrides: tuple[str, ...]


@dataclasses.dataclass(frozen=True)
class Study:
    """A resolved study file: name, base scenario (as given to ``sumo-ai2 run --scenario``), workers, runs."""

    name: str
    scenario: str
    workers: int
    grid: dict
    runs: tuple[RunSpec, ...]
    source: Path


def _toml_value(where: str, key: str, v) -> str:
    """A value as TOML text for ``--set`` (strings quoted, lists bracketed); only TOML's plain kinds."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, float)):
        return repr(v)
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(v, list):
        return "[" + ", ".join(_toml_value(where, key, x) for x in v) + "]"
    raise UserError(f"{where}: {key}: {v!r} is not a number, boolean, string or list")


def _flat(where: str, name: str, table) -> dict:
    """A [set] / [grid] table with dotted keys, quoted ("scenario.scale") or not (scenario.scale)."""
    if not isinstance(table, dict):
        raise UserError(f"{where}: [{name}] must be a table, got {table!r}")
    out = {}
    for key, value in table.items():
        if isinstance(value, dict):
            out.update({f"{key}.{k}": v for k, v in _flat(where, name, value).items()})
        else:
            out[key] = value
    for key in out:
        if key in ("seed", "scenario.seed"):
            raise UserError(f"{where}: {name}.{key}: give the replication seeds as study.seeds")
    return out


def _list_of(where: str, key: str, value, kind) -> list:
    if not isinstance(value, list) or not value:
        raise UserError(f"{where}: {key} must be a non-empty list, got {value!r}")
    if kind is int and not all(isinstance(x, int) and not isinstance(x, bool) for x in value):
        raise UserError(f"{where}: {key} must hold integers, got {value!r}")
    texts = [repr(x) for x in value]
    if len(set(texts)) != len(texts):
        raise UserError(f"{where}: {key} repeats a value: {value!r}")
    return value


def _run_key(resolved) -> str:
    """Hash of a resolved scenario (every parameter, its files relative to the project): the run folder name."""
    doc = dataclasses.asdict(dataclasses.replace(resolved, source=None))
    try:
        doc["sumocfg"] = str(Path(doc["sumocfg"]).relative_to(repo_root()))
    except ValueError:  # a scenario outside the project keeps its absolute path
        doc["sumocfg"] = str(doc["sumocfg"])
    return "run-" + hashlib.sha1(json.dumps(doc, sort_keys=True).encode()).hexdigest()[:10]


def load_study(path: str | Path) -> Study:
    """Read and check a study file, resolving every run's scenario (UserError naming file and key)."""
    path = Path(path)
    data = load_toml(path)
    where = str(path)
    for table in data:
        if table not in ("study", "set", "grid"):
            raise UserError(f"{where}: unknown table [{table}] (known: study, set, grid)")
    head = data.get("study", {})
    if not isinstance(head, dict):
        raise UserError(f"{where}: [study] must be a table")
    unknown = set(head) - _STUDY_KEYS
    if unknown:
        raise UserError(f"{where}: unknown key 'study.{sorted(unknown)[0]}' (known: {', '.join(sorted(_STUDY_KEYS))})")
    if "scenario" not in head or not isinstance(head["scenario"], str):
        raise UserError(f"{where}: study.scenario must name a scenario (a shipped name or a .toml file)")
    scenario = head["scenario"]
    if scenario.endswith((".toml", ".sumocfg")):
        scenario = str((path.resolve().parent / scenario).resolve())
    seeds = _list_of(where, "study.seeds", head.get("seeds", [42]), int)
    workers = head.get("workers", DEFAULT_WORKERS)
    if isinstance(workers, bool) or not isinstance(workers, int) or not 1 <= workers <= 256:
        raise UserError(f"{where}: study.workers must be an integer in [1, 256], got {workers!r}")
    fixed = [f"{k}={_toml_value(where, f'set.{k}', v)}" for k, v in _flat(where, "set", data.get("set", {})).items()]
    grid = {k: _list_of(where, f"grid.{k}", v, None) for k, v in _flat(where, "grid", data.get("grid", {})).items()}
    name = head.get("name", path.stem.removeprefix("study_"))
    if not isinstance(name, str) or not name or "/" in name:
        raise UserError(f"{where}: study.name must be a non-empty name without '/', got {name!r}")
    runs = []
    for point, values in enumerate(itertools.product(*grid.values())):
        params = dict(zip(grid, values))
        sets = [*fixed, *(f"{k}={_toml_value(where, f'grid.{k}', v)}" for k, v in params.items())]
        for seed in seeds:
            overrides = (*sets, f"scenario.seed={seed}")
            try:
                resolved = load_scenario(scenario, list(overrides))
            except UserError as exc:
                raise UserError(f"{where}: run with {', '.join(sets) or 'the base scenario'}: {exc}") from None
            runs.append(RunSpec(_run_key(resolved), point, params, seed, overrides))
    if len({r.run_id for r in runs}) != len(runs):
        raise UserError(f"{where}: two grid points give the same scenario (e.g. 1 and 1.0 for one key)")
    return Study(name=name, scenario=scenario, workers=workers, grid=grid, runs=tuple(runs), source=path)
