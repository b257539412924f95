"""``sumo-ai2 export-trj FCD --out FILE.trj``: a SUMO fcd-output as an SSAM trajectory file.

The fcd-output is streamed twice (once for the observation rectangle, once to write); vehicle sizes come from
the vTypes of the configuration's route and additional files (``--sumocfg``) and/or ``--types`` files
(:func:`~sumo_ai2.sim.fcd.vtype_sizes`). Our writer (:mod:`sumo_ai2.report.trj`), not sumolib's converter.
"""

from __future__ import annotations

import sys
from pathlib import Path

HELP = "convert a SUMO fcd-output (.xml or .xml.gz) into an SSAM .trj trajectory file"


def add_arguments(p) -> None:
    p.add_argument("fcd", type=Path, metavar="FCD", help="SUMO fcd-output file (plain or .gz)")
    p.add_argument("--out", type=Path, required=True, metavar="FILE.trj", help=".trj file to write")
    p.add_argument("--sumocfg", type=Path, metavar="CFG",
                   help="the run's .sumocfg: vehicle sizes from its route and additional files")
    p.add_argument("--types", type=Path, action="append", default=[], metavar="FILE",
                   help="a route or additional file with vType definitions (repeatable)")
    p.add_argument("--version", dest="trj_version", type=float, choices=[3.0, 1.04], default=3.0,
                   help="SSAM format version (default 3.0, with z)")
    p.add_argument("--byte-order", choices=["little", "big"], default="little", help="default little")
    p.add_argument("--no-z", action="store_true", help="version 3.0 without elevation")


def run(args) -> int:
    from sumo_ai2.errors import UserError
    from sumo_ai2.report.trj import TrjWriter
    from sumo_ai2.sim.fcd import read_fcd_frames, vtype_sizes
    from sumo_ai2.sim.session import SumoSession

    if not args.fcd.is_file():
        raise UserError(f"{args.fcd}: fcd-output file not found")
    files = list(args.types)
    if args.sumocfg is not None:
        if not args.sumocfg.is_file():
            raise UserError(f"{args.sumocfg}: SUMO configuration not found")
        files += [p for p, role in SumoSession(sumocfg=args.sumocfg).input_files() if role in ("route", "additional")]
    sizes = vtype_sizes(files)
    lo, hi, steps = [float("inf")] * 2, [-float("inf")] * 2, 0
    for frame in read_fcd_frames(args.fcd, sizes):
        steps += 1
        if len(frame):
            lo = [min(lo[k], float(frame.xyz_m[:, k].min()) - 20.0) for k in range(2)]
            hi = [max(hi[k], float(frame.xyz_m[:, k].max()) + 20.0) for k in range(2)]
    if steps == 0 or lo[0] == float("inf"):
        raise UserError(f"{args.fcd}: no vehicle in any timestep; nothing to export")
    vehicles = 0
    with TrjWriter(args.out, (*lo, *hi), version=args.trj_version, with_z=not args.no_z,
                   byte_order=args.byte_order) as w:
        for frame in read_fcd_frames(args.fcd, sizes):
            w.write(frame)
            vehicles += len(frame)
    print(f"{args.out}: {steps} time steps, {vehicles} vehicle records (ids in {args.out}.ids.csv)",
          file=sys.stderr)
    return 0
