"""TOML input shared by the scenario files and the training configs: reading, and ``--set`` values."""

from __future__ import annotations

import os
import sys

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib

from sumo_ai2.errors import UserError


def load_toml(path: str | os.PathLike) -> dict:
    """Parse a TOML file; a missing or malformed file is a UserError naming it."""
    try:
        with open(path, "rb") as fh:
            return tomllib.load(fh)
    except FileNotFoundError:
        raise UserError(f"{path}: file not found") from None
    except OSError as exc:  # a folder, no permission, ...
        raise UserError(f"{path}: cannot read ({exc.strerror or exc})") from None
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        raise UserError(f"{path}: not a valid TOML file: {exc}") from None


def parse_value(text: str):
    """A ``--set KEY=VALUE`` value: parsed as TOML (numbers, booleans, lists, quoted strings), else a bare string."""
    try:
        return tomllib.loads(f"v = {text}")["v"]
    except tomllib.TOMLDecodeError:
        return text
