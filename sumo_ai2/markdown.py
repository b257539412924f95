"""Markdown tables for the command line's printed results (``tables``, ``compare``)."""

from __future__ import annotations

import math
from collections.abc import Sequence


def cell(value: object, digits: int = 3) -> str:
    """A float with ``digits`` decimals (NaN as ``n/a``), anything else as ``str``."""
    if isinstance(value, float):
        return "n/a" if math.isnan(value) else f"{value:.{digits}f}"
    return str(value)


def interval(low: float, high: float, signed: bool = False, digits: int = 3) -> str:
    """``low .. high`` (with ``+`` signs when ``signed``), or ``n/a`` when either bound is NaN."""
    if math.isnan(low) or math.isnan(high):
        return "n/a"
    fmt = f"{'+' if signed else ''}.{digits}f"
    return f"{low:{fmt}} .. {high:{fmt}}"


def markdown_table(header: Sequence[str], rows: Sequence[Sequence[object]], digits: int = 3) -> str:
    """A GitHub-flavoured Markdown table: ``header`` then one line per row, floats via :func:`cell`."""
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(cell(c, digits) for c in r) + " |" for r in rows]
    return "\n".join(lines)
