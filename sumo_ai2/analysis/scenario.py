"""Scenario files: TOML in ``analyzer/`` (or any path), or a plain SUMO ``.sumocfg``.

A scenario file has two tables::

    [scenario]                    # what to simulate
    name = "default"
    sumocfg = "../routes/capacity.sumocfg"   # relative to this file
    duration_s = 600.0            # simulated seconds to analyse (default: 600)
    seed = 42                     # SUMO's --seed (default 42)
    scale = 1.0                   # SUMO's --scale: demand factor (default 1)

    [analysis]                    # how to analyse it: every field of AnalysisConfig's parts, with units
    interval_s = 0.5              # flat (field names are unique over the parts) ...
    [analysis.rule]               # ... or in its part's table
    ttc_threshold_s = 3.0
    [analysis.hosts]              # which vehicles are hosts (the selection part's)
    share = 1.0

Unknown keys, wrong types and out-of-range values are :class:`~sumo_ai2.errors.UserError` naming the file and
the key. ``--set KEY=VALUE`` overrides take dotted keys (``analysis.interval_s=1``, ``rule.ttc_threshold_s=4``,
``scenario.seed=3``, ``analysis.hosts.share=0.5``, ``hosts.share=0.5``) or a bare field name (``interval_s=1``);
values are TOML.
"""

from __future__ import annotations

import dataclasses
import enum
import math
import typing
from dataclasses import dataclass
from pathlib import Path

from sumo_ai2.analysis.config import AnalysisConfig, HostSelection, choices
from sumo_ai2.errors import UserError
from sumo_ai2.paths import repo_root
from sumo_ai2.tomlio import load_toml, parse_value

DEFAULT_DURATION_S = 600.0


@dataclass(frozen=True)
class Scenario:
    """A resolved scenario.

    Attributes:
        name: scenario name (file stem by default).
        sumocfg: the SUMO configuration to run.
        duration_s: simulated seconds analysed after the warm-up [s] (default 600).
        seed: SUMO's random seed (default 42).
        scale: demand factor, SUMO's ``--scale`` (vehicles are dropped or duplicated at random; default 1).
        analysis: the analysis parameters.
        source: the TOML file it came from (None for a bare .sumocfg).
        auto_warmup: choose the warm-up from the run (:func:`~sumo_ai2.run.runner.warmup_done`) instead of
            ``analysis.warmup_s``: the default for a bare ``.sumocfg`` unless ``warmup_s`` is set.
        seed_source: where ``seed`` came from: "scenario" (a TOML file or ``--seed``), "configuration" (the
            ``.sumocfg``'s own ``<seed>``) or "default" (42).
    """

    name: str
    sumocfg: Path
    duration_s: float = DEFAULT_DURATION_S
    seed: int = 42
    scale: float = 1.0
    analysis: AnalysisConfig = dataclasses.field(default_factory=AnalysisConfig)
    source: Path | None = None
    auto_warmup: bool = False
    seed_source: str = "scenario"


_SCENARIO_KEYS = {"name": str, "sumocfg": str, "duration_s": float, "seed": int, "scale": float}


def analyzer_dir() -> Path:
    """Folder of the shipped scenario and study definitions."""
    return repo_root() / "analyzer"


def shipped_scenarios() -> list[str]:
    """The runnable scenario files of ``analyzer/``: those with a ``[scenario]`` table (not the training or
    study definitions beside them)."""
    def runnable(path: Path) -> bool:
        try:
            return "scenario" in load_toml(path)
        except UserError:
            return False
    return sorted(p.stem for p in analyzer_dir().glob("*.toml") if runnable(p))


def _convert(where: str, key: str, value, kind):
    """Check/convert one value against a field type (float, int, str, bool, an enum, tuple[...])."""
    origin = typing.get_origin(kind)
    if origin is tuple:
        item = typing.get_args(kind)[0]
        if not isinstance(value, list):
            raise UserError(f"{where}: {key} must be a list, got {value!r}")
        return tuple(_convert(where, key, v, item) for v in value)
    if kind is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise UserError(f"{where}: {key} must be a number, got {value!r}")
        if not math.isfinite(value):
            raise UserError(f"{where}: {key} must be a finite number, got {value!r}")
        return float(value)
    if kind is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise UserError(f"{where}: {key} must be an integer, got {value!r}")
        return value
    if kind is bool and not isinstance(value, bool):
        raise UserError(f"{where}: {key} must be true or false, got {value!r}")
    if kind is str and not isinstance(value, str):
        raise UserError(f"{where}: {key} must be a string, got {value!r}")
    if isinstance(kind, type) and issubclass(kind, enum.Enum):
        if value not in {m.value for m in kind}:
            raise UserError(f"{where}: {key} must be {choices(kind)}, got {value!r}")
        return kind(value)
    return value


def _build(cls, table: dict, where: str, prefix: str):
    hints = typing.get_type_hints(cls)
    fields = {f.name: f for f in dataclasses.fields(cls)}
    kwargs = {}
    for key, value in table.items():
        name = f"{prefix}{key}"
        if key not in fields:
            raise UserError(f"{where}: unknown key {name!r} (known: {', '.join(sorted(fields))})")
        kind = hints[key]
        if dataclasses.is_dataclass(kind):
            if not isinstance(value, dict):
                raise UserError(f"{where}: {name} must be a table")
            kwargs[key] = _build(kind, value, where, f"{name}.")
            continue
        v = _convert(where, name, value, kind)
        lo, hi = fields[key].metadata.get("min"), fields[key].metadata.get("max")
        for x in (v if isinstance(v, tuple) else (v,)):
            if isinstance(x, (int, float)) and ((lo is not None and x < lo) or (hi is not None and x > hi)):
                raise UserError(f"{where}: {name} = {x!r} is out of range [{lo}, {hi}]")
        kwargs[key] = v
    try:
        return cls(**kwargs)
    except ValueError as exc:
        raise UserError(f"{where}: {prefix.rstrip('.') or cls.__name__}: {exc}") from None


def _flat_fields() -> set[str]:
    """Every field name of the analysis parts (unique over them), and the part names."""
    parts = AnalysisConfig.parts()
    return set(parts) | {f.name for cls in parts.values() for f in dataclasses.fields(cls)}


def _build_analysis(table: dict, where: str) -> AnalysisConfig:
    """The ``[analysis]`` table -> :class:`AnalysisConfig`: a field may be named flat (``ttc_threshold_s``) or
    inside its part's table (``[analysis.rule]``); ``hosts`` is the selection's host table either way."""
    parts = AnalysisConfig.parts()
    tables: dict[str, dict] = {p: {} for p in parts}

    def put(part: str, key: str, value) -> None:  # a table named twice (flat and in its part) is merged
        old = tables[part].get(key)
        tables[part][key] = {**old, **value} if isinstance(old, dict) and isinstance(value, dict) else value

    for key, value in table.items():
        if key in parts:
            if not isinstance(value, dict):
                raise UserError(f"{where}: analysis.{key} must be a table")
            for k, v in value.items():
                if AnalysisConfig.part_of(k) != key:
                    known = ", ".join(sorted(f.name for f in dataclasses.fields(parts[key])))
                    raise UserError(f"{where}: unknown key 'analysis.{key}.{k}' (known: {known})")
                put(key, k, v)
            continue
        part = AnalysisConfig.part_of(key)
        if part is None:
            raise UserError(f"{where}: unknown key 'analysis.{key}' (known: {', '.join(sorted(_flat_fields()))})")
        put(part, key, value)
    return AnalysisConfig(**{p: _build(cls, tables[p], where, "analysis.") for p, cls in parts.items()})


def apply_overrides(data: dict, overrides: list[str]) -> dict:
    """Apply ``KEY=VALUE`` overrides to a parsed scenario table (a new dict)."""
    data = {"scenario": dict(data.get("scenario", {})), "analysis": dict(data.get("analysis", {})),
            **{k: v for k, v in data.items() if k not in ("scenario", "analysis")}}
    data["analysis"]["hosts"] = dict(data["analysis"].get("hosts", {}))
    analysis_fields = _flat_fields()
    host_fields = {f.name for f in dataclasses.fields(HostSelection)}
    for item in overrides:
        if "=" not in item:
            raise UserError(f"--set {item!r}: expected KEY=VALUE")
        key, raw = (s.strip() for s in item.split("=", 1))
        parts = key.split(".")
        if len(parts) == 1:
            if key in _SCENARIO_KEYS:
                parts = ["scenario", key]
            elif key in analysis_fields:
                parts = ["analysis", key]
            elif key in host_fields:
                parts = ["analysis", "hosts", key]
            else:
                raise UserError(f"--set {key}: unknown key")
        elif parts[0] not in ("scenario", "analysis") and parts[0] in analysis_fields:
            parts = ["analysis", *parts]  # e.g. hosts.share
        table = data
        for p in parts[:-1]:
            table = table.setdefault(p, {})
            if not isinstance(table, dict):
                raise UserError(f"--set {key}: {p} is not a table")
        table[parts[-1]] = parse_value(raw)
    return data


def scenario_from_table(data: dict, where: str, base_dir: Path, default_name: str) -> Scenario:
    for section in data:
        if section not in ("scenario", "analysis"):
            raise UserError(f"{where}: unknown table [{section}] (known: scenario, analysis)")
    sc = data.get("scenario", {})
    values = {}
    for key, value in sc.items():
        if key not in _SCENARIO_KEYS:
            raise UserError(f"{where}: unknown key 'scenario.{key}' (known: {', '.join(_SCENARIO_KEYS)})")
        values[key] = _convert(where, f"scenario.{key}", value, _SCENARIO_KEYS[key])
    if "sumocfg" not in values:
        raise UserError(f"{where}: missing key 'scenario.sumocfg'")
    cfg = (base_dir / values["sumocfg"]).resolve()
    if not cfg.is_file():
        raise UserError(f"{where}: scenario.sumocfg: file not found: {cfg}")
    duration = values.get("duration_s", DEFAULT_DURATION_S)
    if not 0 < duration <= 86400 * 7:
        raise UserError(f"{where}: scenario.duration_s = {duration!r} is out of range (0, 604800]")
    scale = values.get("scale", 1.0)
    if not 0 < scale <= 10:
        raise UserError(f"{where}: scenario.scale = {scale!r} is out of range (0, 10]")
    analysis = _build_analysis(data.get("analysis", {}), where)
    return Scenario(name=values.get("name", default_name), sumocfg=cfg, duration_s=duration,
                    seed=values.get("seed", 42), scale=scale, analysis=analysis)


def _checked(data: dict, overrides: list[str], where: str, base_dir: Path, name: str,
             labels: dict[str, str] | None) -> Scenario:
    """The scenario of ``data`` with ``overrides``; a bad value is blamed on where it came from: the file (its
    own values are checked first), or the one override that makes it bad (``--set KEY=VALUE``, or the flag that
    ``labels`` names for it, e.g. ``--duration -5``)."""
    scenario_from_table(data, where, base_dir, name)
    for item in overrides:
        origin = (labels or {}).get(item) or f"--set {item}"
        scenario_from_table(apply_overrides(data, [item]), origin, base_dir, name)
    return scenario_from_table(apply_overrides(data, overrides), where, base_dir, name)


def load_scenario(spec: str | None, overrides: list[str] = (), labels: dict[str, str] | None = None) -> Scenario:
    """Resolve ``--scenario NAME|FILE`` (None = ``default``) and apply ``--set`` overrides (``labels``: the
    command-line flag behind an override, for its error messages)."""
    spec = spec or "default"
    path = Path(spec)
    if path.suffix == ".sumocfg":
        return _bare_sumocfg(path, list(overrides), labels)
    if path.suffix != ".toml":
        path = analyzer_dir() / f"{spec}.toml"
        if spec not in shipped_scenarios():
            raise UserError(f"unknown scenario {spec!r} (shipped: {', '.join(shipped_scenarios())}; "
                            "or give a .toml or .sumocfg file)")
    if not path.is_file():
        raise UserError(f"{spec}: scenario file not found")
    scenario = _checked(load_toml(path), list(overrides), str(path), path.resolve().parent, path.stem, labels)
    return dataclasses.replace(scenario, source=path.resolve())


#: ``.sumocfg`` stems too generic to name a scenario: the folder's name is used instead.
GENERIC_STEMS = frozenset({"run", "sim", "simulation", "scenario", "config", "sumo", "osm", "main", "test"})


def _bare_sumocfg(path: Path, overrides: list[str], labels: dict[str, str] | None = None) -> Scenario:
    """A user's ``.sumocfg`` with its own seed (unless ``--seed``), a warm-up chosen from the run (unless
    ``warmup_s`` is set) and its folder's name when the file's is generic (``run.sumocfg``)."""
    from sumo_ai2.sim.sumocfg import read_sumocfg

    if not path.is_file():
        raise UserError(f"{path}: SUMO configuration not found")
    name = path.resolve().parent.name if path.stem.lower() in GENERIC_STEMS else path.stem
    settings = read_sumocfg(path)
    table: dict = {"scenario": {"sumocfg": str(path.resolve()), "name": name}}
    source = "default"
    if settings.seed is not None:
        table["scenario"]["seed"], source = settings.seed, "configuration"
    data = apply_overrides(table, overrides)
    if any(o.split("=", 1)[0].strip() in ("scenario.seed", "seed") for o in overrides):
        source = "scenario"  # --seed
    scenario = _checked(table, overrides, str(path), path.resolve().parent, name, labels)
    auto = "warmup_s" not in data.get("analysis", {})
    return dataclasses.replace(scenario, auto_warmup=auto, seed_source=source)
