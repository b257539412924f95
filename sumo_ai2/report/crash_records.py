"""The extreme of each encounter of a run folder, for the crash estimates of :mod:`sumo_ai2.report.crashes`.

An **encounter** is an unordered vehicle pair the analysis looked at (a host-ambient pair of ``hfttc.parquet``,
both directions together, or of a ``conflicts.parquet`` row); its **extreme** is the negated measure
``X = -measure`` at its most critical moment [s], ``-inf`` when never recorded:

- ``ttc``, ``ttc2d``, ``pet``: the conflict rows' ``TTC``, ``TTC2D``, ``PET`` (the largest ``X`` over a pair's
  rows). The run records them only below its thresholds (``ttc_threshold_s``, ``pet_threshold_s`` of
  summary.json), so the negated threshold is the **floor** below which the tail is not observed.
- ``hfttc``: from ``hfttc.parquet``, at the pair's critical slice (the direction and analysis step with the
  largest P(HF-TTC <= the rule's ``hf_ttc_threshold_s``), averaged over behaviours as the conflict rule does;
  ties: the smallest mode HF-TTC). Two ways for the modes (``modes``):

  - ``"weighted"``: every (behaviour, mode) of that slice is an observation ``-hfttc_s`` of weight
    ``probability / B`` (behaviours equally likely host plans, modes by their predicted probability): the
    probability-weighted tail, which keeps the less probable but dangerous futures;
  - ``"most-probable"``: one observation, the (behaviour, mode) of largest weight.

An encounter's **edge** is the ``edge`` of its conflict row (the ego's edge at the most critical time); pairs
never flagged have none (``""``) and count only for the network.
"""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np
import pandas as pd

from sumo_ai2.errors import UserError

#: --measure -> (conflicts.parquet column, summary.json rule threshold giving the recording floor).
CLASSIC = {"ttc": ("TTC", "ttc_threshold_s"), "ttc2d": ("TTC2D", "ttc_threshold_s"),
           "pet": ("PET", "pet_threshold_s")}
MEASURES = ("hfttc", *CLASSIC)
MODES = ("weighted", "most-probable")
DEFAULT_HF_TTC_THRESHOLD_S = 3.0


@dataclasses.dataclass(frozen=True)
class Encounters:
    """Observations of the extremes of one or several runs (pooled: encounters numbered across runs).

    Attributes:
        x: (n,) negated measure per observation [s]; w: (n,) weights (each encounter's sum to 1);
        encounter: (n,) encounter index in 0..E-1; time_s: (n,) time of the observation [s].
        edge: (E,) edge per encounter ("" unknown); run: (E,) run index per encounter.
        floor: the negated recording threshold [s] (-inf: every value recorded).
        vehicle_hours: total exposure [veh-h]; edge_vehicle_hours: edge -> exposure [veh-h].
        vehicle_km: distance travelled in that exposure [veh-km] (NaN when a run's network.parquet predates its
        ``vehicle_metres`` column); edge_vehicle_km: edge -> distance [veh-km].
        start_s: (R,) first analysis time of each run [s]; vehicles: distinct vehicles analysed, summed over runs.
    """

    x: np.ndarray
    w: np.ndarray
    encounter: np.ndarray
    time_s: np.ndarray
    edge: np.ndarray
    run: np.ndarray
    floor: float
    vehicle_hours: float
    edge_vehicle_hours: dict
    start_s: np.ndarray
    vehicles: int
    vehicle_km: float = math.nan
    edge_vehicle_km: dict = dataclasses.field(default_factory=dict)

    @property
    def n_encounters(self) -> int:
        return int(self.edge.size)

    def subset(self, keep_encounter: np.ndarray) -> "Encounters":
        """Only the encounters where ``keep_encounter`` (E,) is true, renumbered."""
        new = np.cumsum(keep_encounter) - 1
        rows = keep_encounter[self.encounter]
        return dataclasses.replace(self, x=self.x[rows], w=self.w[rows], encounter=new[self.encounter[rows]],
                                   time_s=self.time_s[rows], edge=self.edge[keep_encounter],
                                   run=self.run[keep_encounter])


def _rule(run: Path) -> dict:
    from sumo_ai2.report import SUMMARY_JSON
    from sumo_ai2.report.summary import read_summary

    if not (run / SUMMARY_JSON).is_file():
        return {}
    rule = read_summary(run / SUMMARY_JSON).extra.get("analysis", {}).get("rule", {})
    return rule if isinstance(rule, dict) else {}


def _pair_keys(a: pd.Series, b: pd.Series) -> pd.Series:
    a, b = a.astype(str), b.astype(str)
    return pd.Series(np.where(a < b, a + "\x00" + b, b + "\x00" + a), index=a.index)


def _critical_slices(h: pd.DataFrame, hf_threshold_s: float, modes: str) -> pd.DataFrame:
    """hfttc.parquet rows -> observations: columns pair, time_s, x, w (see the module docstring)."""
    h = h.assign(pair=_pair_keys(h["host"], h["ambient"]).to_numpy())
    n_beh = h.groupby(["pair", "host", "time_s"], sort=False)["behaviour"].transform("nunique").to_numpy()
    hf = h["hfttc_s"].to_numpy(dtype=float)
    h = h.assign(w=h["probability"].to_numpy(dtype=float) / n_beh, hit=0.0)
    h["hit"] = np.where(hf <= hf_threshold_s, h["w"].to_numpy(), 0.0)
    slices = h.groupby(["pair", "host", "time_s"], sort=False).agg(pc=("hit", "sum"), hmin=("hfttc_s", "min"))
    slices = slices.reset_index().sort_values(["pair", "pc", "hmin", "time_s", "host"],
                                              ascending=[True, False, True, True, True], kind="stable")
    best = slices.drop_duplicates("pair")[["pair", "host", "time_s"]]
    obs = h.merge(best, on=["pair", "host", "time_s"])
    if modes == "most-probable":
        obs = obs.sort_values(["pair", "w"], ascending=[True, False], kind="stable").drop_duplicates("pair")
        obs = obs.assign(w=1.0)
    return pd.DataFrame({"pair": obs["pair"].to_numpy(), "time_s": obs["time_s"].to_numpy(dtype=float),
                         "x": -obs["hfttc_s"].to_numpy(dtype=float), "w": obs["w"].to_numpy(dtype=float)})


def _classic(conf: pd.DataFrame, column: str) -> pd.DataFrame:
    """conflicts rows -> one observation per pair: the largest negated ``column`` (time of that row)."""
    v = conf[column].to_numpy(dtype=float, na_value=np.nan)
    tcol = {"TTC": "tMinTTC", "TTC2D": "tMinTTC2D", "PET": "tPET"}[column]
    t = conf[tcol].to_numpy(dtype=float, na_value=np.nan)
    frame = pd.DataFrame({"pair": _pair_keys(conf["ego"], conf["foe"]).to_numpy(), "x": -v,
                          "time_s": np.where(np.isfinite(t), t, conf["begin_s"].to_numpy(dtype=float))})
    frame = frame[np.isfinite(frame["x"])].sort_values(["pair", "x"], ascending=[True, False], kind="stable")
    return frame.drop_duplicates("pair").assign(w=1.0)


def read_run(run: Path, measure: str, modes: str) -> tuple[pd.DataFrame, pd.DataFrame, dict]:
    """One run folder -> (observations: pair, time_s, x, w; encounters: pair, edge; facts: floor,
    vehicle_hours, edge_vehicle_hours, vehicle_km, edge_vehicle_km, start_s, vehicles). UserError naming the
    file when a table is missing."""
    from sumo_ai2.records.schema import CONFLICTS_FORMAT, HFTTC_FORMAT, NETWORK_FORMAT
    from sumo_ai2.report import CONFLICTS_PARQUET, HFTTC_PARQUET, NETWORK_PARQUET
    from sumo_ai2.report.tables import read_parquet

    if not run.is_dir():
        raise UserError(f"{run}: not a folder")
    rule = _rule(run)
    conf = read_parquet(run / CONFLICTS_PARQUET, CONFLICTS_FORMAT)
    net = read_parquet(run / NETWORK_PARQUET, NETWORK_FORMAT)
    hf = read_parquet(run / HFTTC_PARQUET, HFTTC_FORMAT)[["time_s", "host", "ambient", "behaviour", "probability",
                                                          "hfttc_s"]]
    pairs = pd.Index(_pair_keys(hf["host"], hf["ambient"]).unique()).union(
        pd.Index(_pair_keys(conf["ego"], conf["foe"]).unique()))
    edges = pd.DataFrame({"pair": _pair_keys(conf["ego"], conf["foe"]).to_numpy(),
                          "edge": conf["edge"].fillna("").astype(str).to_numpy()}).drop_duplicates("pair")
    encounters = pd.DataFrame({"pair": pairs}).merge(edges, on="pair", how="left").fillna({"edge": ""})
    if measure == "hfttc":
        obs = _critical_slices(hf, float(rule.get("hf_ttc_threshold_s", DEFAULT_HF_TTC_THRESHOLD_S)), modes)
        floor = -math.inf
    else:
        column, key = CLASSIC[measure]
        obs = _classic(conf, column)
        floor = -float(rule[key]) if key in rule else -math.inf
    by_edge = net.groupby(net["edge"].astype(str))
    seconds = by_edge["vehicle_seconds"].sum()
    metres = by_edge["vehicle_metres"].sum(min_count=1) if "vehicle_metres" in net else seconds * math.nan
    facts = {"floor": floor, "vehicle_hours": float(seconds.sum()) / 3600.0,
             "edge_vehicle_hours": {str(e): float(s) / 3600.0 for e, s in seconds.items()},
             "vehicle_km": float(metres.sum(min_count=1)) / 1000.0,
             "edge_vehicle_km": {str(e): float(m) / 1000.0 for e, m in metres.items()},
             "start_s": float(hf["time_s"].min()) if len(hf) else 0.0,
             "vehicles": int(pd.concat([hf["host"], hf["ambient"]]).nunique())}
    return obs, encounters, facts


def load(runs: list[Path], measure: str, modes: str) -> Encounters:
    """Several run folders (seeds of one design) -> their pooled :class:`Encounters`."""
    xs, ws, encs, ts, edges, run_of, facts = [], [], [], [], [], [], []
    offset = 0
    for r, run in enumerate(runs):
        obs, enc, fact = read_run(Path(run), measure, modes)
        index = pd.Series(np.arange(len(enc)), index=enc["pair"].to_numpy())
        obs = obs[obs["pair"].isin(index.index)]
        xs.append(obs["x"].to_numpy(dtype=float))
        ws.append(obs["w"].to_numpy(dtype=float))
        encs.append(index.loc[obs["pair"].to_numpy()].to_numpy() + offset)
        ts.append(obs["time_s"].to_numpy(dtype=float))
        edges.append(enc["edge"].to_numpy(dtype=object))
        run_of.append(np.full(len(enc), r))
        facts.append(fact)
        offset += len(enc)
    edge_h, edge_km = _summed(facts, "edge_vehicle_hours"), _summed(facts, "edge_vehicle_km")
    floors = {f["floor"] for f in facts}
    if len(floors) > 1:
        raise UserError(f"--measure {measure}: the runs record it below different thresholds "
                        f"({', '.join(f'{-v:g} s' for v in sorted(floors))}); pool runs of one setting")
    return Encounters(x=np.concatenate(xs), w=np.concatenate(ws), encounter=np.concatenate(encs).astype(np.int64),
                      time_s=np.concatenate(ts), edge=np.concatenate(edges).astype(str),
                      run=np.concatenate(run_of), floor=floors.pop(),
                      vehicle_hours=sum(f["vehicle_hours"] for f in facts), edge_vehicle_hours=edge_h,
                      start_s=np.array([f["start_s"] for f in facts]), vehicles=sum(f["vehicles"] for f in facts),
                      vehicle_km=sum(f["vehicle_km"] for f in facts), edge_vehicle_km=edge_km)


def _summed(facts: list[dict], key: str) -> dict[str, float]:
    """Per-edge sums over runs of ``facts[r][key]`` (edge -> value); NaN stays NaN (an unknown run)."""
    out: dict[str, float] = {}
    for f in facts:
        for e, value in f[key].items():
            out[e] = out.get(e, 0.0) + value
    return out
