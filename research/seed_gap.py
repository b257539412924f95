"""Is the full HGT at least as good as an ablation? Welch's t-interval over training seeds and a margin.

Each training seed of a recipe gives one score at 50 frames on the same held-out windows; the windows are fixed,
so the seed-to-seed spread is the noise that matters (0.01-0.05 m sample sd on our data, as large as some ablation
gaps). ``seed_gap`` compares the full HGT's seeds with an ablation's as two independent samples, with unequal
variances (Welch-Satterthwaite degrees of freedom), and reports the mean gap and its 95 % interval.

**"At least as good"** (the issue's target for the full HGT against each ablation) is judged as a
non-inferiority test, the standard reading of that phrase for noisy comparisons (CONSORT's extension for
non-inferiority trials, Piaggio et al., JAMA 2012): the full HGT is at least as good when the upper end of the
two-sided 95 % interval of mean(HGT) - mean(ablation) lies below a margin delta (a one-sided test at 2.5 %).
A plain comparison of the two means would be a coin toss wherever the true gap is zero (two recipes whose host
plans say the same thing): it passes or fails with probability 1/2 whatever the code does, so it cannot be the
test. Our choice of delta = 0.05 m (``MARGIN_M``), fixed before the verdicts were computed, because:
- it is a quarter of the smallest ablation effect the paper reports at 50 frames (HGT-Kinematic 2.96 m against
  2.75 m for the full HGT, 0.21 m), so a model within the margin keeps at least three quarters of every effect
  the paper claims;
- it is under 2 % of the RMSE at 50 frames on either data set (2.7 m) and under a hundredth of a car length,
  far below the separations the HF-TTC thresholds test (metres);
- it is about two seed standard deviations of one recipe as first measured (0.01-0.03 m), so five seeds a side
  could show it (NGSIM's most probable RMSE later spread 0.03-0.05 m, which takes about twenty).
The verdict is ``"yes"`` (upper end < delta), ``"worse"`` (lower end > delta: the ablation is better by more
than the margin, significantly) or ``"not shown"`` (the interval holds delta); ``"n/a"`` without an interval.

**More seeds after a verdict** are a second look at accumulating data: judging every look at 95 % would make a
false "yes" likelier than 2.5 % (testing until it passes). ``looks`` = K (``--looks``) judges the data as the
last of K equally spaced looks of an O'Brien-Fleming group-sequential design (:func:`research.sequential.
obrien_fleming`): the interval is widened to the final boundary's level (95.2 % for K = 2, 95.5 % for K = 3),
and the design keeps the overall one-sided error at 2.5 %. Verdicts of an earlier look at 95 % are replaced,
not kept: under the design only a row beyond the first boundary (2.797 for the first of two) could have been
decided there, so every row is judged again at the last look. Our choice: the looks count seeds of the recipes
that grow (ten seeds a recipe, then twenty); a recipe whose seeds stay fixed makes its looks unequally spaced,
which the boundary then only approximates.

Our choice: the samples are treated as unpaired. Runs with the same ``train.seed`` share their scene draws and
are positively correlated, so a paired test would be tighter, but only if every column had the same seeds,
which ``tables`` does not require.
"""

from __future__ import annotations

import math
from typing import Callable

from research.sequential import final_look_level
from sumo_ai2.stats import welch

#: Non-inferiority margin [m] for "the full HGT at least as good as each ablation" (see the module docstring).
MARGIN_M = 0.05

#: The scores at 50 frames that are compared: (JSON key, table label, metric document -> value [m]).
MEASURES: tuple[tuple[str, str, Callable[[dict], float]], ...] = (
    ("most_probable", "most probable RMSE@50", lambda m: m["most_probable"]["rmse_m"]["50"]),
    ("best_of_m", "best-of-M RMSE@50", lambda m: m["best_of_m"]["rmse_m"]["50"]),
    ("brier_min_fde", "brier-minFDE", lambda m: m["best_of_m"]["brier_min_fde_m"]),
)


def verdict(low_m: float, high_m: float, margin_m: float = MARGIN_M) -> str:
    """Non-inferiority verdict of an interval [low_m, high_m] of HGT minus ablation: ``"yes"`` when high_m <
    margin_m, ``"worse"`` when low_m > margin_m, ``"not shown"`` otherwise, ``"n/a"`` when a bound is NaN."""
    if math.isnan(low_m) or math.isnan(high_m):
        return "n/a"
    if high_m < margin_m:
        return "yes"
    return "worse" if low_m > margin_m else "not shown"


def seed_gap(full: list[float], ablation: list[float], level: float = 0.95, margin_m: float = MARGIN_M) -> dict:
    """full (n,), ablation (m,) scores [m] of the seeds of two recipes -> {"gap_m", "low_m", "high_m", "p",
    "level", "margin_m", "at_least_as_good"}.

    gap_m = mean(full) - mean(ablation): negative means the full model is better. low_m / high_m bound the
    ``level`` Welch t-interval of that difference and p is the two-sided p-value of "no difference"; all three
    are NaN when either side has fewer than two seeds or both spreads are zero. ``at_least_as_good`` is
    :func:`verdict` of the interval against ``margin_m``.
    """
    w = welch(full, ablation, level)
    return {"gap_m": w["diff"], "low_m": w["low"], "high_m": w["high"], "p": w["p"], "level": level,
            "margin_m": margin_m, "at_least_as_good": verdict(w["low"], w["high"], margin_m)}


def seed_gaps(per: dict[str, list[dict]], margin_m: float = MARGIN_M, looks: int = 1) -> dict[str, dict[str, dict]]:
    """Per-checkpoint metric documents {label: [metrics.json-style model entries]} (with ``"HGT"``) ->
    {ablation: {measure key: :func:`seed_gap`}} for every ablation and every measure of ``MEASURES``, judged as
    the last of ``looks`` O'Brien-Fleming looks (1: a plain 95 % interval)."""
    return _gaps_at(per, margin_m, final_look_level(looks))


def _gaps_at(per: dict[str, list[dict]], margin_m: float, level: float) -> dict[str, dict[str, dict]]:
    """:func:`seed_gaps` at an interval ``level`` already derived from the number of looks."""
    out: dict[str, dict[str, dict]] = {}
    for label, docs in per.items():
        if label == "HGT":
            continue
        for key, _name, value in MEASURES:
            out.setdefault(label, {})[key] = seed_gap([value(m) for m in per["HGT"]], [value(m) for m in docs],
                                                      level, margin_m)
    return out


def design(looks: int) -> str:
    """The phrase naming the group-sequential design of ``looks`` looks ("" for a single look)."""
    return "" if looks == 1 else f"the last of {looks} O'Brien-Fleming looks"


def not_shown(gaps: dict[str, dict[str, dict]]) -> list[str]:
    """"ABLATION MEASURE (VERDICT)" for every entry of :func:`seed_gaps` output whose verdict is not "yes"."""
    names = {key: name for key, name, _value in MEASURES}
    return [f"{label} {names[key]} ({g['at_least_as_good']})" for label, by_measure in gaps.items()
            for key, g in by_measure.items() if g["at_least_as_good"] != "yes"]


def gap_table(per: dict[str, list[dict]], margin_m: float = MARGIN_M, looks: int = 1) -> tuple[dict, list[str]]:
    """(:func:`seed_gaps` of ``per``, Markdown lines of the gap table: one row per ablation and measure, then a
    one-line overall verdict). Nothing (``({}, [])``) unless the full HGT has at least two checkpoints."""
    from sumo_ai2.markdown import cell, interval, markdown_table

    if len(per.get("HGT", ())) < 2:
        return {}, []
    level = final_look_level(looks)  # solving for the boundary once, for the gaps and the labels
    gaps = _gaps_at(per, margin_m, level)
    level = f"{100 * level:.3g} %"
    phrase = design(looks)
    named = f" ({phrase})" if phrase else ""
    rows = [[label, name, f"{len(per['HGT'])} / {len(per[label])}", f"{g['gap_m']:+.3f}",
             interval(g["low_m"], g["high_m"], signed=True), cell(g["p"], 3), g["at_least_as_good"]]
            for label, by_measure in gaps.items() for key, name, _value in MEASURES for g in [by_measure[key]]]
    short = not_shown(gaps)
    overall = ("**the full HGT is at least as good as every ablation on every measure**" if not short else
               "at least as good not shown for: " + "; ".join(short))
    return gaps, [f"Gap to the full HGT at 50 frames over seeds: HGT mean minus ablation mean (m; negative: HGT "
                  f"better), Welch {level} interval{named} and p-value; at least as good = the interval's upper end "
                  f"below the margin {margin_m:.3f} m", "",
                  markdown_table(["Ablation", "Measure", "Seeds (HGT / ablation)", "Gap", f"{level} interval", "p",
                                  f"At least as good (margin {margin_m:.3f} m)"], rows), "",
                  f"Verdict (margin {margin_m:.3f} m{', ' + phrase if phrase else ''}): {overall}.", ""]
