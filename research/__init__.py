"""Research tools of sumo-ai2, run from the repository (not installed): research/README.md."""
