"""Run orchestration, above the analysis and its writers: the SUMO loop feeding the analyzer (runner), the run
folder's outputs (outputs), and the commands that produce report files (``sumo-ai2 run``, ``validate``)."""
