"""What a recorded trajectory file needs from the network for an offline analysis: each vehicle's route ahead
and a check that the file was recorded on this network.

Routes: a recording shows the edges a vehicle drove (:func:`~sumo_ai2.sim.fcd.scan_fcd`), not the route it was
given; SUMO's vehroute-output beside it (``sumo-ai2 run --fcd`` writes one) gives the given routes, which then
replace the recorded ones. Otherwise the edges after the current one are the recorded ones; for a vehicle still
on the road when the recording ends, the route goes on straight ahead (documented choice: at each edge's end the successor reached
by a connection of direction ``s``, straight, else the first successor in the network's order) until it covers
``reach_m``, so a vehicle's lanes ahead do not end where the file does. A vehicle that left the recording
before its end left the network there: its route ends.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from sumo_ai2.errors import UserError

OFF_LANE_M = 10.0
"""A recorded position further than this (plus half the vehicle's length) from its lane's centre line means
the network is not the recording's [m]."""


class RecordedRoutes:
    """Callable ``(ids, edges)`` -> the route edges after each vehicle's current one (module docstring).

    Args:
        routes: vehicle id -> route edges (junction-internal edges left out), in driving order.
        open_ended: the vehicles still on the road at the recording's end (their routes go on straight ahead).
        net: the sumolib network (internal edges included); None: no continuation.
        reach_m: how far a continuation reaches beyond the recorded route [m].

    ``edges`` are the vehicles' current edges (internal ones included). A vehicle's place on its route only
    moves forward; :meth:`observe` every frame keeps it through junctions and parking (where the frame shows no
    normal edge). A vehicle first seen inside a junction is placed on the route edge that ends there.
    """

    def __init__(self, routes: dict[str, tuple[str, ...]], open_ended=frozenset(), net=None,
                 reach_m: float = 500.0) -> None:
        self._routes = dict(routes)
        self._at: dict[str, int] = {}
        self._net = net
        if net is not None:
            for vid in open_ended:
                if self._routes.get(vid):
                    self._routes[vid] = self._routes[vid] + straight_on(net, self._routes[vid][-1], reach_m)

    def _place(self, vid: str, edge: str) -> int:
        route = self._routes.get(vid, ())
        at = self._at.get(vid)
        if edge and not edge.startswith(":"):
            try:
                at = route.index(edge, at or 0)
            except ValueError:
                pass
        elif at is None and edge.startswith(":") and self._net is not None:  # inside a junction, first seen
            node = edge[1:].rpartition("_")[0]
            for k, e in enumerate(route):
                if self._net.hasEdge(e) and self._net.getEdge(e).getToNode().getID() == node:
                    at = k
                    break
        if at is not None:
            self._at[vid] = at
        return at or 0

    def observe(self, ids: Sequence[str], edges: Sequence[str]) -> None:
        """Follow every vehicle's place on its route (call with every frame, in time order)."""
        for vid, edge in zip(ids, edges):
            self._place(vid, edge)

    def __call__(self, ids: Sequence[str], edges: Sequence[str]) -> list[tuple[str, ...]]:
        out = []
        for vid, edge in zip(ids, edges):
            at = self._place(vid, edge)
            out.append(self._routes.get(vid, ())[at + 1:])
        return out


def straight_on(net, edge_id: str, reach_m: float) -> tuple[str, ...]:
    """The edges after ``edge_id`` straight ahead (module docstring) until they cover ``reach_m`` [m]."""
    out: list[str] = []
    covered = 0.0
    edge = net.getEdge(edge_id) if net.hasEdge(edge_id) else None
    while edge is not None and covered < reach_m and len(out) < 64:
        nxt = None
        for succ, conns in edge.getOutgoing().items():
            if succ.getFunction() == "internal":
                continue
            if any(c.getDirection() == "s" for c in conns):
                nxt = succ
                break
            nxt = nxt or succ
        if nxt is None or nxt.getID() in out:
            break
        out.append(nxt.getID())
        covered += float(nxt.getLength())
        edge = nxt
    return tuple(out)


def _off_lane_m(grade_map, lane_id: str, xy) -> float:
    """Distance [m] of a point from a lane's centre line (its shape)."""
    import sumolib

    shape = grade_map.net.getLane(lane_id).getShape()
    return float(sumolib.geomhelper.distancePointToPolygon(tuple(np.asarray(xy, dtype=float)), shape))


def check_network(grade_map, frame, path, net_file) -> None:
    """A one-line error naming the file, time and vehicle when the frame's vehicles are not on ``grade_map``'s
    lanes: a lane the network lacks, or a position more than ``OFF_LANE_M`` from its lane (another network)."""
    for k, lane in enumerate(frame.lane_id):
        if not lane:
            continue
        where = f"{path}: time {frame.time_s:g} s: vehicle {frame.ids[k]!r}"
        if not grade_map.has_lane(lane):
            raise UserError(f"{where} is on lane {lane!r}, which the network {net_file} does not have (give the "
                            "network the trajectories were recorded on)")
        d = _off_lane_m(grade_map, lane, frame.xyz_m[k, :2])
        if d > OFF_LANE_M + 0.5 * float(frame.length_m[k]):
            raise UserError(f"{where} is {d:.0f} m from its lane {lane!r} in the network {net_file} (give the "
                            "network the trajectories were recorded on)")


#: The trajectory tables' vehicle classes (:class:`~sumo_ai2.data.schema.VehicleClass`) as SUMO names them.
SUMO_CLASS = {"car": "passenger", "truck": "truck", "motorcycle": "motorcycle", "bus": "bus"}


def table_frames(table, step_s: float = 0.1):
    """The frames of a trajectory table (:mod:`sumo_ai2.data.schema`: NGSIM, HighD, our recordings), in time
    order. No network: the edge of a vehicle is its track's source (``track_id`` up to its last ``:``, e.g.
    ``i-80``), its lane ``<edge>_<lane label>`` (SUMO's lane id form), the lane position its x [m], the
    slope 0 and its class SUMO's name (``car`` is ``passenger``). Times must be ``step_s`` apart (10 Hz tables are)."""
    from sumo_ai2.sim.state import VehicleFrame

    table = table.sort_values(["frame", "track_id"], kind="stable")
    track = table["track_id"].to_numpy().astype(str)
    edge = np.char.rpartition(track, ":")[:, 0]
    edge = np.where(edge == "", "road", edge)
    lane_label = table["lane"].to_numpy().astype(str)
    lane = np.char.add(np.char.add(edge, "_"), lane_label)
    index = np.array([int(v) if v.isdigit() else -1 for v in lane_label], dtype=np.int64)
    cols = {c: table[c].to_numpy(np.float64) for c in ("t_s", "x_m", "y_m", "z_m", "heading_rad", "speed_mps",
                                                       "accel_mps2", "length_m", "width_m")}
    vclass = np.array([SUMO_CLASS.get(v, v) for v in table["vclass"].to_numpy().astype(str)])
    frames = table["frame"].to_numpy()
    cuts = np.flatnonzero(np.diff(frames)) + 1
    for rows in np.split(np.arange(len(table)), cuts):
        if not len(rows):
            continue
        yield VehicleFrame(
            ids=tuple(track[rows]), time_s=round(float(cols["t_s"][rows[0]]), 6),
            xyz_m=np.column_stack([cols["x_m"][rows], cols["y_m"][rows], cols["z_m"][rows]]),
            heading_rad=cols["heading_rad"][rows], speed_mps=cols["speed_mps"][rows],
            accel_mps2=cols["accel_mps2"][rows], slope_rad=np.zeros(len(rows)), length_m=cols["length_m"][rows],
            width_m=cols["width_m"][rows], lane_pos_m=cols["x_m"][rows] + 0.5 * cols["length_m"][rows],
            lat_pos_m=np.zeros(len(rows)), edge_id=tuple(edge[rows]), lane_id=tuple(lane[rows]),
            vclass=tuple(vclass[rows]), lane_index=index[rows])


def mark_parked(grade_map, frame, still_mps: float = 0.1):
    """The frame with vehicles parked off the road given lane and edge ``''`` (what libsumo reports for a parked
    vehicle, so they are obstacles and not hosts): an fcd-output names the lane of the parking area, but the
    position of a vehicle standing in an off-road area lies more than half the lane's width (+0.5 m) from the
    lane's centre line."""
    import dataclasses

    rows = np.nonzero(np.asarray(frame.speed_mps) < still_mps)[0]
    parked = []
    for k in rows:
        lane = frame.lane_id[k]
        if not lane or not grade_map.has_lane(lane):
            continue
        width = float(grade_map.net.getLane(lane).getWidth())
        if _off_lane_m(grade_map, lane, frame.xyz_m[k, :2]) > 0.5 * width + 0.5:
            parked.append(k)
    if not parked:
        return frame
    lanes, edges = list(frame.lane_id), list(frame.edge_id)
    for k in parked:
        lanes[k] = edges[k] = ""
    return dataclasses.replace(frame, lane_id=tuple(lanes), edge_id=tuple(edges))
