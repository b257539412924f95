"""``sumo-ai2 validate --data KIND:PATH [--frames A:B] --out validation.json``: conflict scores against the
recorded future (:mod:`sumo_ai2.analysis.validation`)."""

from __future__ import annotations

import sys
from pathlib import Path

from sumo_ai2.errors import UserError
from sumo_ai2.jsonio import write_json

HELP = "score HF-TTC and classic TTC against what the recorded trajectories really did (validation.json)"


def add_arguments(parser) -> None:
    from sumo_ai2.analysis.cli_host_plans import add_window_arguments

    add_window_arguments(parser)
    parser.add_argument("--margin-long", type=float, default=5.0, metavar="M",
                        help="longitudinal margin of the near-miss envelope [m] (default 5)")
    parser.add_argument("--margin-lat", type=float, default=0.0, metavar="M",
                        help="lateral margin of the near-miss envelope [m] (default 0)")
    parser.add_argument("--horizon", type=float, default=3.0, metavar="S",
                        help="a near-miss is a breach of the envelope within S seconds (default 3)")
    parser.add_argument("--plot", metavar="FILE.png", help="also write the reliability diagram")
    parser.add_argument("--card", metavar="FILE", help="also add this validation to a checkpoint's validation "
                        "card (e.g. sumo_ai2/checkpoints/highway.validation.json; shown in report.html)")
    parser.add_argument("--card-label", metavar="TEXT", help="the card entry's label (default: --data)")
    parser.add_argument("--fit-calibration", action="store_true",
                        help="fit the recalibration of P(conflict) on these pairs (with --card: and the card's other "
                        "entries) and store it (validation.json 'calibration'; with --card the card's, which the "
                        "analysis then applies); scores it cross-fitted as rule_recalibrated_crossfit")
    parser.add_argument("--out", required=True, help="validation JSON file to write")


def run(args) -> int:
    from sumo_ai2.analysis.config import AnalysisConfig
    from sumo_ai2.analysis.validation import validate
    from sumo_ai2.atomic import atomic_write_bytes
    from sumo_ai2.dynamics import Behaviour
    from sumo_ai2.predict.api import Predictor
    from sumo_ai2.analysis.cli_host_plans import recorded_windows
    from sumo_ai2.report.plots import plot_reliability

    if not 0 < args.horizon <= 5.0:
        raise UserError(f"--horizon {args.horizon}: must be in (0, 5] s (the recorded future is 5 s)")
    if args.margin_long < 0 or args.margin_lat < 0:
        raise UserError("--margin-long / --margin-lat: must be >= 0")
    rec = recorded_windows(args, max_agents=9, radius_m=AnalysisConfig().selection.radius_m)
    predictor = Predictor.load(rec.checkpoint, args.num_threads)
    from sumo_ai2.predict.model_card import load_card, other_stats

    extra = other_stats(load_card(Path(args.card)), args.card_label or args.data) if args.card else []
    doc = validate(rec.batch, rec.slot_lanes(), predictor, AnalysisConfig(), [b.value for b in Behaviour],
                   lane=rec.lane, margin_long_m=args.margin_long, margin_lat_m=args.margin_lat,
                   horizon_s=args.horizon, calibration=predictor.recalibration,
                   fit_calibration=args.fit_calibration, extra=extra)
    if doc["positives"] == 0:
        raise UserError(f"{args.data}: no realized near-miss in the frames given; nothing to validate against")
    doc.update(data=args.data, frames=args.frames, stride_frames=args.stride, checkpoint=rec.checkpoint)
    if args.plot:
        rel = {k: doc["reliability"][k] for k in ("rule", "traditional") if k in doc["reliability"]}
        atomic_write_bytes(Path(args.plot), plot_reliability(rel))
    write_json(args.out, doc)
    if args.card:
        from sumo_ai2.predict.model_card import add_to_card

        add_to_card(Path(args.card), str(rec.checkpoint), doc, args.card_label or args.data)
    for name, s in doc["scores"].items():
        auc, p80, p50 = s["auc"], s["precision_at_recall_0.8"], s["precision_at_recall_0.5"]
        extra = "" if s["ece"] is None else (f", Brier {s['brier']:.4f}, ECE {s['ece']:.3f}, ECE over P >= 0.1 "
                                             f"{s['ece_p_ge_0.1']:.3f}")
        print(f"{name:>22}: AUC {auc:.3f}, precision at recall 0.8 / 0.5 {p80:.3f} / {p50:.3f}{extra}",
              file=sys.stderr)
    for name, floor in doc["ece_p_ge_0.1_floor"].items():
        print(f"{name:>22}: a calibrated score with these P would show ECE over P >= 0.1 of {floor:.3f} here",
              file=sys.stderr)
    for name, d in {"rule": doc["rule_decision"], **doc["rule_decision_recalibrated"]}.items():
        print(f"{name:>22}: P > level flags {d['flagged']} pairs, precision {d['precision']:.3f}, recall "
              f"{d['recall']:.3f}", file=sys.stderr)
    print(f"{doc['pairs']} pairs, {doc['positives']} realized near-misses -> {args.out}", file=sys.stderr)
    return 0
