"""The ``sumo-ai2`` command line.

Each subcommand lives in its own module exposing ``HELP: str``, ``add_arguments(parser)`` and
``run(args) -> int``. Modules are imported lazily so ``sumo-ai2 --help`` stays fast and a subcommand's heavy
dependencies (torch, libsumo) load only when it runs. A :class:`~sumo_ai2.errors.UserError` becomes a
one-line message on stderr and exit status 2; Ctrl-C exits with 130.
"""

from __future__ import annotations

import argparse
import importlib
import sys

from sumo_ai2 import __version__
from sumo_ai2.errors import UserError

#: subcommand name -> module implementing it (HELP, add_arguments, run).
COMMANDS: dict[str, str] = {
    "run": "sumo_ai2.run.cli_run",
    "analyze": "sumo_ai2.run.cli_analyze",
    "train": "sumo_ai2.run.cli_train",
    "evaluate": "sumo_ai2.predict.cli_evaluate",
    "host-plans": "sumo_ai2.analysis.cli_host_plans",
    "validate": "sumo_ai2.run.cli_validate",
    "tables": "sumo_ai2.predict.cli_tables",
    "build-network": "sumo_ai2.sim.cli_network",
    "calibrate": "sumo_ai2.calibration.cli",
    "record": "sumo_ai2.sim.cli_record",
    "compare": "sumo_ai2.report.cli_compare",
    "crashes": "sumo_ai2.report.cli_crashes",
    "export-trj": "sumo_ai2.report.cli_export_trj",
    "study": "sumo_ai2.study.cli",
}


def _available() -> dict[str, object]:
    """Import the subcommand modules that exist in this checkout."""
    found = {}
    for name, module in COMMANDS.items():
        try:
            found[name] = importlib.import_module(module)
        except ModuleNotFoundError as exc:
            if exc.name != module:
                raise
    return found


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="sumo-ai2",
        description="Interaction-aware surrogate safety analysis (HF-TTC) for SUMO simulations.",
    )
    parser.add_argument("--version", action="version", version=f"sumo-ai2 {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name, module in _available().items():
        p = sub.add_parser(name, help=module.HELP, description=module.HELP)
        module.add_arguments(p)
        p.set_defaults(_run=module.run)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if getattr(args, "_run", None) is None:
        parser.print_help()
        return 0
    try:
        return int(args._run(args) or 0)
    except UserError as exc:
        print(f"sumo-ai2 {args.command}: error: {exc}", file=sys.stderr)
        return UserError.exit_code
    except KeyboardInterrupt:
        print(f"sumo-ai2 {args.command}: interrupted", file=sys.stderr)
        return 130
    except OSError as exc:
        if not _disk_full(exc):
            raise
        where = f"{exc.filename}: " if exc.filename else ""
        print(f"sumo-ai2 {args.command}: error: {where}no space left on the output device; files written before "
              "are kept, and no output under its final name is half written", file=sys.stderr)
        return UserError.exit_code


def _disk_full(exc: OSError) -> bool:
    """A full disk or exceeded quota (also pyarrow's OSError, which names errno 28 only in its text)."""
    import errno

    return exc.errno in (errno.ENOSPC, errno.EDQUOT) or "No space left on device" in str(exc)


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
