"""The documentation lists what the code has: every analysis parameter is in docs/parameters.md."""

import dataclasses
import re

from sumo_ai2.analysis.config import AnalysisConfig, HostSelection
from sumo_ai2.paths import repo_root


def test_every_analysis_key_is_documented_with_its_default():
    text = (repo_root() / "docs" / "parameters.md").read_text()
    rows = dict(re.findall(r"^\| `([\w.]+)` \| `([^`]*)` \|", text, flags=re.M))
    for part, cls in AnalysisConfig.parts().items():
        for f in dataclasses.fields(cls):
            if f.name != "hosts":
                assert f.name in rows, f"docs/parameters.md lacks {f.name} ({part})"
    for f in dataclasses.fields(HostSelection):
        assert f"hosts.{f.name}" in rows, f"docs/parameters.md lacks hosts.{f.name}"
    cfg = AnalysisConfig()
    for name in ("interval_s", "radius_m", "hf_ttc_threshold_s", "signals", "junction_foes", "candidates"):
        value = getattr(getattr(cfg, AnalysisConfig.part_of(name)), name)
        shown = rows[name].strip('"')
        assert shown == (str(value).lower() if isinstance(value, bool) else str(value)), name
