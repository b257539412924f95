"""Which vehicles can collide at a junction: SUMO's junction foe relations (``<request foes>`` of the network).

Rule (documented choice, docs/method.md *Conflicts and events*): two vehicles on different edges whose next junction is the same one (the
junction at the end of a vehicle's normal lane, or the junction whose internal lane it is on) can meet there
only when the links they take through it are foes in the network's right-of-way table, take the same link,
start from the same lane or end on the same lane. Any other pair at a shared junction (two oncoming straight movements, two right turns
from opposite arms) never shares a conflict point and is no HF-TTC candidate. A vehicle's link is the
connection from its lane to its next route edge (from the nearest lane of its edge with one when its own lane
has none: it must change lanes first), or, on an internal lane, the connection through that lane. Where a
link cannot be told (no route ahead, an unknown lane), or at a junction without foes (the shipped highway's
merges and diverges), nothing is dropped.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np


class JunctionLinks:
    """Junction links of a sumolib network read with internal lanes (module docstring).

    ``active`` is False for a network without any foe relation (nothing to filter).
    """

    def __init__(self, net) -> None:
        self._net = net
        self._nodes: list = []
        self._node_index: dict[str, int] = {}
        self._foes: list[np.ndarray] = []  # per node: (L, L) bool, L its links
        self._via: dict[str, tuple] = {}  # internal lane -> (node, link, to lane, from lane)
        self._cache: dict[tuple[str, str], tuple | None] = {}
        for node in net.getNodes():
            foes = getattr(node, "_foes", None) or {}
            if not foes:
                continue
            n = len(foes)
            matrix = np.zeros((n, n), dtype=bool)
            for i in range(n):
                for j in range(n):
                    matrix[i, j] = i in foes and j < len(foes[i]) and node.areFoes(i, j)
            if not matrix.any():
                continue
            k = len(self._nodes)
            self._nodes.append(node)
            self._node_index[node.getID()] = k
            self._foes.append(matrix | matrix.T)
            for edge in node.getIncoming():
                for lane in edge.getLanes():
                    for conn in lane.getOutgoing():
                        via = conn.getViaLaneID()
                        if via:
                            self._via[via] = (k, node.getLinkIndex(conn), conn.getToLane().getID(), lane.getID())
        self.active = bool(self._nodes)

    def link(self, lane_id: str, edges_ahead: Sequence[str]) -> tuple | None:
        """(node index, link index, lane it ends on, lane it starts from) a vehicle on ``lane_id`` takes through its next junction,
        or None (not at a junction with foes, or not to be told)."""
        if lane_id.startswith(":"):
            return self._via.get(lane_id)
        nxt = edges_ahead[0] if len(edges_ahead) else ""
        key = (lane_id, nxt)
        if key in self._cache:
            return self._cache[key]
        out = None
        try:
            lane = self._net.getLane(lane_id)
        except (KeyError, ValueError, IndexError):
            lane = None
        if lane is not None and nxt:
            node = lane.getEdge().getToNode()
            k = self._node_index.get(node.getID())
            if k is not None:
                conns = [c for c in lane.getOutgoing() if c.getTo().getID() == nxt]
                if not conns:
                    others = [c for other in lane.getEdge().getLanes() for c in other.getOutgoing()
                              if c.getTo().getID() == nxt]
                    conns = sorted(others, key=lambda c: abs(c.getFromLane().getIndex() - lane.getIndex()))[:1]
                if conns:
                    index = node.getLinkIndex(conns[0])
                    out = ((k, index, conns[0].getToLane().getID(), conns[0].getFromLane().getID())
                           if index >= 0 else None)
        self._cache[key] = out
        return out

    def links(self, lane_ids: Sequence[str], ahead: Sequence[Sequence[str]]) -> list:
        return [self.link(lane, a) for lane, a in zip(lane_ids, ahead)]

    def can_meet(self, a, b) -> bool:
        """Whether two vehicles with links ``a`` and ``b`` (:meth:`link`) may meet at their junction."""
        if a is None or b is None or a[0] != b[0]:
            return True
        if a[1] == b[1] or a[2] == b[2] or a[3] == b[3]:
            return True
        matrix = self._foes[a[0]]
        return bool(a[1] < len(matrix) and b[1] < len(matrix) and matrix[a[1], b[1]])
