"""The 10 Hz clock every room shares.

``DT_S`` = 0.1 s: SUMO's step in every run (forced, whatever a ``.sumocfg`` says), the sampling of the trajectory
data (NGSIM, HighD, our recordings) and the frame of the predictor's histories and futures (a checkpoint with other frames is refused by the analyzer,
:class:`~sumo_ai2.analysis.analyzer.Analyzer`).
"""

DT_S = 0.1
HISTORY_STEPS = 30
"""Frames of history the analysis gives the predictor (3 s at :data:`DT_S`)."""
FUTURE_STEPS = 50
"""Frames of the predicted and planned futures (the 5 s horizon of HF-TTC)."""
