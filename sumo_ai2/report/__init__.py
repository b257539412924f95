"""Outputs of a run: streaming writers, SSM-style XML, tables, plots and the HTML report.

- :mod:`~sumo_ai2.records.schema`: the records the analysis fills (conflict events, snapshots, summary).
- :mod:`~sumo_ai2.report.ssm_xml`: ``ssm.xml`` (SUMO SSM device layout, streamed).
- :mod:`~sumo_ai2.report.tables`: ``conflicts.parquet`` / ``conflicts.csv``, SSAM summary.
- :mod:`~sumo_ai2.report.hfttc_parquet`: ``hfttc.parquet`` (streamed row groups).
- :mod:`~sumo_ai2.report.network_stats`: ``network.parquet`` accumulator (TET, TIT, counts per edge/lane/bin).
- :mod:`~sumo_ai2.report.summary`: ``summary.json``.
- :mod:`~sumo_ai2.report.plots`, :mod:`~sumo_ai2.report.html_report`: figures and ``report.html``.
- :mod:`~sumo_ai2.report.run_dir`: the output folder (atomic writes: :mod:`sumo_ai2.atomic`).

Submodules are imported on use (matplotlib loads only with the plots).
"""

#: File names inside a run folder.
SSM_XML = "ssm.xml"
CONFLICTS_PARQUET = "conflicts.parquet"
CONFLICTS_CSV = "conflicts.csv"
HFTTC_PARQUET = "hfttc.parquet"
NETWORK_PARQUET = "network.parquet"
SUMMARY_JSON = "summary.json"
REPORT_HTML = "report.html"
