"""The report's appendix: the run (``summary.json``, nested options flattened and numbers rounded), the
versions, the analysis parameters (one table per part of the configuration) and the agreement with SUMO's SSM
device."""

from __future__ import annotations

from sumo_ai2.records.schema import RunSummary
from sumo_ai2.report.html_tables import flatten, key_value_table
from sumo_ai2.report.summary import summary_dict


def parameter_tables(params: dict) -> str:
    """One two-column table per part of the analysis configuration (``selection``, ``rule``...), and one of
    the parameters outside any part."""
    flat = flatten(params)
    parts: dict[str, list[tuple[str, object]]] = {}
    for key, value in flat.items():
        part, _, name = key.partition(".")
        parts.setdefault(part if name else "general", []).append((name or part, value))
    return "".join(f"<div>{key_value_table(items, part)}</div>" for part, items in parts.items())


def appendix_section(summary: RunSummary) -> str:
    """The appendix (module docstring)."""
    data = summary_dict(summary)
    versions = data.pop("versions")
    extra = dict(data.pop("extra"))
    params = extra.pop("analysis", None)
    comparison = extra.pop("sumo_ssm_comparison", None)
    rows = [*data.items(), *flatten(extra, "option: ").items()]
    out = (f"<h2>Appendix: run</h2><div class='grid'><div>{key_value_table(rows, 'field')}</div>"
           f"<div>{key_value_table(versions.items(), 'package', 'version')}</div></div>")
    if params:
        out += f"<h3>Analysis parameters</h3><div class='grid'>{parameter_tables(params)}</div>"
    if comparison:
        out += ("<h3>Agreement with SUMO's SSM device (following conflicts, TTC at the same time)</h3>"
                + key_value_table(flatten(comparison).items(), "measure"))
    return out
