"""``python -m research COMMAND``: the research tools (see research/README.md), run from the repository root."""

from __future__ import annotations

import argparse
import importlib
import sys

from sumo_ai2.errors import UserError

COMMANDS = {"gaps": "research.gaps", "response": "research.response"}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m research")
    sub = parser.add_subparsers(dest="command", required=True)
    for name, module in COMMANDS.items():
        mod = importlib.import_module(module)
        mod.add_arguments(sub.add_parser(name, help=mod.HELP, description=mod.__doc__.splitlines()[0]))
    args = parser.parse_args(argv)
    try:
        return int(importlib.import_module(COMMANDS[args.command]).run(args) or 0)
    except UserError as exc:
        print(f"python -m research {args.command}: error: {exc}", file=sys.stderr)
        return UserError.exit_code


if __name__ == "__main__":
    sys.exit(main())
