"""Calibration of SUMO's drivers against recorded car following (``sumo-ai2 calibrate``).

Pure fitting and scoring above :mod:`sumo_ai2.sim`, which keeps the only libsumo code (the replay,
:mod:`sumo_ai2.sim.replay`); the pairs come from :mod:`sumo_ai2.data.pairs`. Two targets:
:mod:`~sumo_ai2.calibration.trajectory` fits one deterministic KraussPS driver to the recorded spacing
(``--target trajectory``), :mod:`~sumo_ai2.calibration.safety` fits a stochastic, heterogeneous driver
population to the recorded safety indicators (:mod:`~sumo_ai2.calibration.indicators`, ``--target safety``).
"""
