"""``sumo-ai2 host-plans --data KIND:PATH [--frames A:B] --out plans.json``: host-plan accuracy per behaviour.

:func:`recorded_windows` (the windows of a recording with their straight-lane references) is shared with
``sumo-ai2 validate``.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass

import numpy as np

from sumo_ai2.errors import UserError
from sumo_ai2.jsonio import write_json

HELP = "score the host behaviours' plans against the recorded futures (plans.json)"


def add_window_arguments(parser) -> None:
    """--data, --frames, --stride, --checkpoint, --num-threads (shared with ``sumo-ai2 validate``)."""
    parser.add_argument("--data", required=True, metavar="KIND:PATH",
                        help="trajectories: ngsim:FILE.csv, highd:NN_tracks.csv or sumo:FILE.parquet "
                             "(ngsim:shipped:ngsim-dev = the packaged NGSIM dev data)")
    parser.add_argument("--frames", metavar="FIRST:END", help="use only frames FIRST <= frame < END")
    parser.add_argument("--stride", type=int, default=10, metavar="FRAMES",
                        help="one window per host every FRAMES frames (default 10)")
    parser.add_argument("--checkpoint", default=None, metavar="NAME|FILE",
                        help="predictor (default: ngsim for NGSIM/HighD data, highway for SUMO recordings)")
    parser.add_argument("--num-threads", type=int, default=1, help="torch CPU threads (default 1)")


def add_arguments(parser) -> None:
    add_window_arguments(parser)
    parser.add_argument("--out", required=True, help="plans JSON file to write")


def lane_labels(table, track_ids, frames) -> np.ndarray:
    """Lane label of each (track, frame) pair, any shape ('' where the table has no such row)."""
    import pandas as pd

    ids = np.asarray(track_ids, dtype=object)
    lanes = table.set_index(["track_id", "frame"])["lane"]
    want = pd.MultiIndex.from_arrays([ids.ravel(), np.broadcast_to(np.asarray(frames, np.int64), ids.shape).ravel()])
    return lanes.reindex(want).fillna("").to_numpy(dtype=object).reshape(ids.shape)


@dataclass(frozen=True)
class RecordedWindows:
    """Windows of a recording: scenes whose hosts have 3 s of history and 5 s of future, and their lanes.

    Attributes:
        table: the trajectory table (frames sliced). batch: the scenes. lane: the hosts' straight-lane
        references (world frame). checkpoint: the predictor to use.
    """

    table: object
    batch: object
    lane: object
    checkpoint: str

    def host_lanes(self, offset_frames: int = 0) -> np.ndarray:
        """(S,) the hosts' lane labels at t0 + offset."""
        return lane_labels(self.table, self.batch.track_ids[:, 0], self.batch.t0_frame + offset_frames)

    def slot_lanes(self) -> np.ndarray:
        """(S, N) every slot's lane label at t0 ('' for empty slots)."""
        ids = np.where(self.batch.agent_mask, self.batch.track_ids, "")
        return lane_labels(self.table, ids, self.batch.t0_frame[:, None])


def recorded_windows(args, max_agents: int = 1, radius_m: float = 40.0) -> RecordedWindows:
    """The windows of ``args.data`` (``args.frames``, ``args.stride``); UserError when there are none."""
    from sumo_ai2.data.lane_axes import StraightLanes
    from sumo_ai2.data.scenes import SceneConfig, build_scenes
    from sumo_ai2.data.trajectories import parse_data_spec
    from sumo_ai2.predict.cli_evaluate import parse_frames
    from sumo_ai2.predict.dataset import SHIPPED_NGSIM, frame_slice, load_table

    if args.stride < 1:
        raise UserError(f"--stride {args.stride}: must be >= 1")
    kind, path = ("ngsim", SHIPPED_NGSIM) if args.data.endswith(SHIPPED_NGSIM) else parse_data_spec(args.data)
    table = frame_slice(load_table(kind, path), parse_frames(args.frames))
    batch = build_scenes(table, SceneConfig(stride_frames=args.stride, max_agents=max_agents, radius_m=radius_m))
    if len(batch) == 0:
        raise UserError(f"{args.data}: no window with 3 s of history and 5 s of future in the frames given")
    lane_t0 = lane_labels(table, batch.track_ids[:, 0], batch.t0_frame)
    lane = StraightLanes.from_table(table).reference(lane_t0, batch.origin_xy, batch.origin_heading_rad)
    checkpoint = args.checkpoint or ("highway" if kind == "sumo" else "ngsim")
    return RecordedWindows(table, batch, lane, checkpoint)


def run(args) -> int:
    from sumo_ai2.analysis.config import AnalysisConfig
    from sumo_ai2.dynamics import Behaviour
    from sumo_ai2.predict.api import Predictor
    from sumo_ai2.predict.plan_eval import host_plan_table

    rec = recorded_windows(args)
    batch = rec.batch
    ref = rec.lane.rotated(batch.origin_xy, batch.origin_heading_rad)
    predictor = Predictor.load(rec.checkpoint, args.num_threads)
    behaviours = [b.value for b in Behaviour]
    helper = predictor.self_predictor(batch.host_lead_feat, batch.hist_valid[:, 0])
    keeping = rec.host_lanes() == rec.host_lanes(batch.fut_xy.shape[2])
    doc = host_plan_table(batch, ref, behaviours, keeping, helper, default=AnalysisConfig().horizon.behaviours)
    doc.update(data=args.data, frames=args.frames, stride_frames=args.stride, checkpoint=rec.checkpoint)
    write_json(args.out, doc)
    cv = doc["behaviours"]["constant_velocity"]["rmse_m"]["50"]
    for name, m in doc["behaviours"].items():
        print(f"{name:>22}: RMSE@5 s {m['rmse_m']['50']:6.2f} m ({m['rmse_m']['50'] / cv:4.2f} x CV), "
              f"FDE {m['fde_m']:6.2f} m, > 1.8 m sideways {100 * m['lateral_off_share']:5.1f} %", file=sys.stderr)
    print(f"{doc['windows']} windows ({doc['lane_keeping_windows']} keeping their lane) -> {args.out}",
          file=sys.stderr)
    return 0
