"""The records the analysis fills and the writers read (a neutral room: both import it, it imports neither).

- :mod:`~sumo_ai2.records.schema`: conflict events, measure extremes, snapshots, the run summary, table schemas.
- :mod:`~sumo_ai2.records.ssam`: SSAM's conflict classes by angle and severity bins.
"""
