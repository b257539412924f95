"""The offline leader search on frames (sim/frame_leaders.py) against SUMO's own ``getLeader`` on the same run."""

from __future__ import annotations

import numpy as np

from sumo_ai2.paths import repo_root
from sumo_ai2.sim.frame_leaders import FrameLeaders
from sumo_ai2.sim.grade import GradeMap, routes_ahead
from sumo_ai2.sim.leaders import LeaderReader
from sumo_ai2.sim.session import SumoSession
from sumo_ai2.sim.state import FramePuller

RANGE_M = 50.0


def test_frame_leaders_agree_with_sumos_leader_search():
    """On the shipped highway (merge, weave, diverge, junction-internal lanes) from 50 to 70 s: the same leader
    and the same bumper-to-bumper gap for nearly every vehicle that has a leader within 50 m by either."""
    cfg = repo_root() / "routes" / "capacity.sumocfg"
    session = SumoSession(sumocfg=cfg, seed=3, step_length_s=0.1)
    with session:
        search = FrameLeaders(GradeMap(session.net_file), lambda ids, edges: routes_ahead(ids), search_m=100.0)
        puller, reader = FramePuller(), LeaderReader(RANGE_M)
        agree = total = 0
        gap_err = []
        while session.step() < 70.0:
            frame = puller()
            if frame.time_s < 50.0:
                continue
            live, live_gap = reader(frame.ids)
            ours, our_gap = search(frame)
            near = (live_gap <= RANGE_M) | (our_gap <= RANGE_M)
            same = near & (live == ours)
            total += int(near.sum())
            agree += int(same.sum())
            gap_err.extend(np.abs(live_gap[same] - our_gap[same]).tolist())
    assert total > 5000
    assert agree >= 0.995 * total, (agree, total)
    assert max(gap_err) < 1e-3  # SUMO's distance + minGap is the bumper-to-bumper gap
