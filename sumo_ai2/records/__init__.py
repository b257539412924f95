"""The records the analysis fills and the writers read (a neutral room: both import it, it imports neither).

- :mod:`~sumo_ai2.records.schema`: conflict events, measure extremes, snapshots, the run summary, table schemas.
- :mod:`~sumo_ai2.records.ssam`: SSAM's conflict classes by angle and severity bins.
- :mod:`~sumo_ai2.records.road_context`: the road context of one analysis step (built in ``sim`` or from the
  learnt lanes in ``analysis``, read by the analysis step).
"""
