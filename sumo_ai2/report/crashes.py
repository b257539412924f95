"""Expected crashes from pooled run folders: the ``crashes.json`` document and its estimates.

The extremes come from :mod:`sumo_ai2.report.crash_records`, the fits from :mod:`sumo_ai2.safety.extremes`
and the threshold / block choice from :mod:`sumo_ai2.safety.threshold`. Per area (the network, or one edge):

- POT: ``P(crash per encounter) = zeta_u * GPD_sf(-u)``; expected crashes = that times the encounters;
- block maxima: expected crashes = ``Lambda`` (per block) times the blocks with an observation;
  ``P(crash per encounter)`` = expected crashes / encounters;
- ``crashes_per_million_veh_h`` = expected crashes / the area's vehicle-hours (``vehicle_seconds`` of
  network.parquet) * 1e6, with ``ci95`` its bootstrap interval (that of ``p_crash_per_encounter`` is the same
  scaled by vehicle-hours / 1e6 / encounters).

Each edge uses the network's threshold (or block length): an edge has too few extremes for its own choice,
and one threshold keeps the edges comparable. **Yearly exposure** (:func:`yearly_exposure`): ``X`` veh-h a
year as given, or ``AADT * H / 24 * T`` for AADT vehicles a day whose hourly mean AADT / 24 passes during the
H hours a year the analysed traffic stands for, each vehicle spending the runs' mean time in the network
``T = vehicle-hours / vehicles analysed``. Then crashes per year = crashes per veh-h * X.

**Scale check.** Each estimate is also given per million vehicle-km (the distance the analysed vehicles
travelled, ``vehicle_metres`` of network.parquet) and as a multiple of the US average of all police-reported
crashes on all roads (:data:`US_CRASHES_PER_MILLION_VEH_KM`), the unit the Highway Safety Manual's crash rates
use. It is a yardstick of scale, not a site's expected rate (freeways crash less per km than the average road):
an estimate thousands of times above it is a relative index for ranking, not a crash forecast.
"""

from __future__ import annotations

import math

import numpy as np

from sumo_ai2.report.crash_records import Encounters
from sumo_ai2.safety import extremes, threshold as thr

US_CRASHES_PER_MILLION_VEH_KM = 6.756e6 / (3.262e12 * 1.609344) * 1e6
"""US police-reported crashes per million vehicle-km, all roads, 2019 [1 / (1e6 veh-km)] (about 1.29): 6.756
million crashes (NHTSA, Traffic Safety Facts, Overview of Motor Vehicle Crashes in 2019, DOT HS 813 060) over
about 3.262 trillion vehicle-miles (FHWA; NHTSA's 36,096 deaths at 1.11 per 100 million vehicle-miles)."""
REFERENCE = {"crashes_per_million_veh_km": US_CRASHES_PER_MILLION_VEH_KM,
             "source": "US police-reported crashes, all roads, 2019 (NHTSA DOT HS 813 060; FHWA vehicle-miles)"}


def times_text(ratio: float) -> str:
    """A multiple of the reference to two significant digits, as a reader says it: 1,600x, 12,000x, 0.52x, 0x."""
    r = float(f"{ratio:.2g}")
    return f"{r:,.0f}x" if r >= 10 else f"{r:g}x"


def yearly_exposure(enc: Encounters, veh_h_per_year: float | None = None, aadt: float | None = None,
                    hours_per_year: float | None = None) -> float | None:
    """Yearly exposure [veh-h / year] from ``--exposure-veh-h-per-year`` or ``--aadt --hours-per-year``."""
    if veh_h_per_year is not None:
        return float(veh_h_per_year)
    if aadt is None:
        return None
    mean_h = enc.vehicle_hours / enc.vehicles if enc.vehicles else math.nan
    return float(aadt) * float(hours_per_year) / 24.0 * mean_h


def choose(enc: Encounters, method: str, threshold: str | float, block: str | float) -> dict:
    """The network's threshold (POT) or block length [s] (block maxima) and the diagnostics behind it.

    Returns {"threshold" or "block_s", "candidates", "mrl", "stability", "chosen"} (POT) or {"block_s"}.
    """
    if method == "block":
        return {"block_s": thr.choose_block(enc.x, _times(enc), 0.0, _obs_run(enc)) if block == "auto"
                else float(block)}
    if threshold != "auto":  # a given threshold: no diagnostics to fit (only the report draws them, for "auto")
        return {"threshold": float(threshold), "candidates": np.zeros(0), "mrl": {}, "stability": {}, "chosen": -1}
    cand = thr.candidate_thresholds(enc.x, enc.w, enc.floor)
    stab = thr.stability(enc.x, enc.w, cand)
    mrl = thr.mean_residual_life(enc.x, enc.w, cand)
    chosen = thr.choose_threshold(stab["xi"], stab["xi_low"], stab["xi_high"])
    u = float(cand[chosen]) if chosen >= 0 else math.nan
    return {"threshold": u, "candidates": cand, "mrl": mrl, "stability": stab, "chosen": chosen}


def _obs_run(enc: Encounters) -> np.ndarray:
    return enc.run[enc.encounter]


def _times(enc: Encounters) -> np.ndarray:
    """Observation times measured from their run's first analysis time [s] (blocks start there)."""
    return enc.time_s - enc.start_s[_obs_run(enc)]


def estimate(enc: Encounters, vehicle_hours: float, method: str, choice: dict, *, n_boot: int = 200,
             seed: int = 0, vehicle_km: float = math.nan) -> dict:
    """One area's EST (the issue's shape, plus "crashes_per_million_veh_km" and "times_us_average", null
    without a distance) and "fit" (the fitted parameters, for the report; when estimated also "rate_draws", the
    bootstrap values of crashes per million veh-h)."""
    n = enc.n_encounters
    est = {"encounters": n, "exceedances": 0, "threshold": None, "p_crash_per_encounter": None,
           "crashes_per_million_veh_h": None, "ci95": None, "verdict": extremes.TOO_FEW,
           "crashes_per_million_veh_km": None, "times_us_average": None}
    if method == "pot":
        u = choice["threshold"]
        if not math.isfinite(u) or n == 0:
            return {**est, "fit": {}}
        fit = extremes.pot_estimate(enc.x, enc.w, enc.encounter, n, u, n_boot=n_boot, seed=seed)
        est["exceedances"] = int(np.unique(enc.encounter[enc.x > u]).size)
        scale = n
    else:
        b = choice["block_s"]
        if not math.isfinite(b):
            return {**est, "fit": {}}
        maxima = thr.block_maxima(enc.x, _times(enc), b, 0.0, _obs_run(enc))
        fit = extremes.block_estimate(maxima, n_boot=n_boot, seed=seed)
        est["exceedances"] = int(fit["blocks"])
        fit = {**fit, "p_crash": fit["crashes_per_block"]}
        scale = fit["blocks"]
    crashes, low, high = (fit[k] * scale for k in ("p_crash", "low", "high"))
    est["verdict"] = fit["verdict"]
    if fit["verdict"] != extremes.ESTIMATED or not vehicle_hours > 0:
        return {**est, "fit": fit}
    per = 1e6 / vehicle_hours
    fit["rate_draws"] = fit["draws"] * scale * per  # bootstrap values of crashes per million veh-h
    est.update(threshold=choice.get("threshold"), p_crash_per_encounter=crashes / n,
               crashes_per_million_veh_h=crashes * per,
               ci95=[low * per, high * per] if math.isfinite(low) else None)
    if vehicle_km > 0:
        per_km = crashes / vehicle_km * 1e6
        est.update(crashes_per_million_veh_km=per_km, times_us_average=per_km / US_CRASHES_PER_MILLION_VEH_KM)
    return {**est, "fit": fit}


def crashes_doc(enc: Encounters, runs: int, measure: str, method: str, threshold: str | float = "auto",
                block: str | float = "auto", by: str = "network", *, n_boot: int = 200, seed: int = 0,
                exposure_veh_h_per_year: float | None = None) -> tuple[dict, dict]:
    """-> (crashes.json document, details for the report: {"choice", "fits": {area: fit}}).

    ``edges`` holds every edge with an encounter when ``by == "edge"`` (else it is empty); with a yearly
    exposure the document gains "per_year": {"exposure_veh_h_per_year", "network": [crashes, low, high],
    "edges": {EDGE: [...]}} (null where not estimated).
    """
    choice = choose(enc, method, threshold, block)
    net = estimate(enc, enc.vehicle_hours, method, choice, n_boot=n_boot, seed=seed, vehicle_km=enc.vehicle_km)
    fits = {"network": net.pop("fit")}
    edges = {}
    if by == "edge":
        for edge in sorted(e for e in set(enc.edge.tolist()) if e):
            sub = enc.subset(enc.edge == edge)
            edges[edge] = estimate(sub, enc.edge_vehicle_hours.get(edge, 0.0), method, choice, n_boot=n_boot,
                                   seed=seed, vehicle_km=enc.edge_vehicle_km.get(edge, math.nan))
            fits[edge] = edges[edge].pop("fit")
    doc = {"measure": measure, "method": method, "runs": runs, "vehicle_hours": enc.vehicle_hours,
           "network": net, "edges": edges, "vehicle_km": enc.vehicle_km if enc.vehicle_km > 0 else None,
           "reference": REFERENCE}
    if exposure_veh_h_per_year is not None:
        doc["per_year"] = {"exposure_veh_h_per_year": exposure_veh_h_per_year,
                           "network": _per_year(net, exposure_veh_h_per_year),
                           "edges": {e: _per_year(v, exposure_veh_h_per_year) for e, v in edges.items()}}
    return doc, {"choice": choice, "fits": fits}


def _per_year(est: dict, exposure: float) -> list | None:
    """[crashes, low, high] a year (low/high null without an interval) or None when not estimated."""
    if est["crashes_per_million_veh_h"] is None:
        return None
    scale = exposure / 1e6
    ci = est["ci95"] or [None, None]
    return [est["crashes_per_million_veh_h"] * scale, *(None if c is None else c * scale for c in ci)]
