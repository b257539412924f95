"""Which vehicles can meet: candidate pairs from the road network (the opposite carriageway is not one).

Rule (documented choice): two vehicles are candidates when their edges are **related**: edge B touches a
junction (node) at most ``reach_m`` from one of edge A's end nodes, distances being shortest paths over the
edges by their lengths in either direction of travel. Every edge, internal junction edges included (they
belong to their junction), is attached to its two end nodes. The relation is symmetric: the node of B within
reach of A's end node x is an end node of B, so x, an end of A, is within reach of B.

What it keeps: the same edge, the edges up- and downstream (following across junctions), the edges of a
merge, diverge or crossing within reach (every edge touching that junction), and a two-way road's other
direction (it shares the road's junctions). What it drops: vehicles on a part of the network that cannot be
reached within ``reach_m`` from the other's, above all the opposite carriageway of a divided motorway, which
is a separate chain of nodes. ``reach_m`` = 250 m covers 5 s at 50 m/s. Vehicles on an edge the network does
not know (a parked vehicle has edge ``''``) are candidates of everyone (an obstacle must never be dropped).
"""

from __future__ import annotations

import heapq
from collections import defaultdict
from collections.abc import Sequence

import numpy as np


class EdgeRelations:
    """Related edges of a sumolib network (module docstring); ``allowed(edges_a, edges_b)`` tests pairs."""

    def __init__(self, net, reach_m: float = 250.0) -> None:
        self.reach_m = float(reach_m)
        graph: dict[str, list[tuple[str, float]]] = defaultdict(list)
        ends: dict[str, tuple[str, str]] = {}
        touching: dict[str, set[str]] = defaultdict(set)
        for edge in net.getEdges(withInternal=True):
            a, b = edge.getFromNode().getID(), edge.getToNode().getID()
            ends[edge.getID()] = (a, b)
            touching[a].add(edge.getID())
            touching[b].add(edge.getID())
            if a != b:
                length = float(edge.getLength())
                graph[a].append((b, length))
                graph[b].append((a, length))
        self._index = {e: k for k, e in enumerate(sorted(ends))}
        n = len(self._index)
        reached = {node: self._within(graph, node) for node in touching}
        keys = []
        for e, (a, b) in ends.items():
            near = reached[a] | reached[b]
            related = {self._index[f] for node in near for f in touching[node]}
            keys.extend(self._index[e] * n + f for f in related)
        self._keys = np.unique(np.asarray(keys, dtype=np.int64))
        self._n = n

    def _within(self, graph, start: str) -> set[str]:
        """Nodes at most ``reach_m`` from ``start`` (Dijkstra, stopped at the reach)."""
        best = {start: 0.0}
        heap = [(0.0, start)]
        while heap:
            d, node = heapq.heappop(heap)
            if d > best.get(node, np.inf):
                continue
            for nxt, length in graph.get(node, ()):
                nd = d + length
                if nd <= self.reach_m and nd < best.get(nxt, np.inf):
                    best[nxt] = nd
                    heapq.heappush(heap, (nd, nxt))
        return set(best)

    def related(self, a: str, b: str) -> bool:
        return bool(self.allowed([a], [b])[0])

    def allowed(self, edges_a: Sequence[str], edges_b: Sequence[str]) -> np.ndarray:
        """(P,) bool: the vehicles on ``edges_a[k]`` and ``edges_b[k]`` can meet (unknown edges: True)."""
        return self.allowed_index(self.index_of(edges_a), self.index_of(edges_b))

    def index_of(self, edges: Sequence[str]) -> np.ndarray:
        """(K,) int64: each edge's index for :meth:`allowed_index` (-1: an edge the network does not know)."""
        return np.fromiter((self._index.get(e, -1) for e in edges), np.int64, len(edges))

    def allowed_index(self, ia: np.ndarray, ib: np.ndarray) -> np.ndarray:
        """:meth:`allowed` of pairs of edge indices (:meth:`index_of`), e.g. looked up once per vehicle."""
        unknown = (ia < 0) | (ib < 0)
        keys = np.where(unknown, 0, ia * self._n + ib)
        pos = np.searchsorted(self._keys, keys)
        hit = (pos < self._keys.size) & (self._keys[np.minimum(pos, self._keys.size - 1)] == keys)
        return unknown | hit
