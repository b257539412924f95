"""What kind of road network a run is on, for the predictor's domain check (read with sumolib).

``profile(net)`` -> ``{"traffic_lights": N, "junctions": {type: count}, "lane_km": total, "fast_share": share}``
where ``fast_share`` is the share of the normal lanes' length whose speed limit is at least
:data:`FAST_MPS` (60 km/h): a motorway network is mostly fast lanes, an urban one is not.
"""

from __future__ import annotations

from collections import Counter

FAST_MPS = 60.0 / 3.6


def profile(net) -> dict:
    """The network's profile (module docstring) of a sumolib network."""
    total = fast = 0.0
    for edge in net.getEdges(withInternal=False):
        for lane in edge.getLanes():
            total += lane.getLength()
            fast += lane.getLength() if lane.getSpeed() >= FAST_MPS - 1e-6 else 0.0
    junctions = Counter(node.getType() for node in net.getNodes())
    return {"traffic_lights": len(net.getTrafficLights()), "junctions": dict(junctions),
            "lane_km": total / 1000.0, "fast_share": fast / total if total > 0 else 0.0}
