"""The report's figures, one function per plot, each returning PNG bytes (matplotlib, Agg backend).

Network plots take the tables written by the run (the map: :mod:`~sumo_ai2.report.map_plot`); pair plots take a
:class:`~sumo_ai2.records.schema.CriticalPairSnapshot` and draw the paper's figures: trajectories with predicted
modes, the hypergraph incidence matrix, and the HF-TTC / HF-ITTC PMF and CDF per host behaviour::

    f(t) = sum_m p_m delta(t - TTC_m),   F(t) = sum_m p_m H(t - TTC_m)      (HF-ITTC likewise, ITTC = 1/TTC)
"""

from __future__ import annotations

import io
from collections.abc import Sequence

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from sumo_ai2.records.schema import ConflictType, CriticalPairSnapshot  # noqa: E402
from sumo_ai2.safety import distributions  # noqa: E402

#: A lane to draw: (edge id, lane id, (K, 2) centre-line shape [m]).
Lane = tuple[str, str, np.ndarray]

DPI = 100
#: Marker and colour per SSAM conflict type.
TYPE_STYLE = {ConflictType.REAR_END.value: ("o", "tab:red"), ConflictType.LANE_CHANGE.value: ("^", "tab:orange"),
               ConflictType.CROSSING.value: ("s", "tab:purple")}


def png_bytes(fig: plt.Figure) -> bytes:
    """Render ``fig`` as PNG and close it."""
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=DPI, bbox_inches="tight")
    plt.close(fig)
    return buf.getvalue()


def plot_timeline(timeline: pd.DataFrame) -> bytes:
    """Vehicles and conflicts per time bin (``timeline`` as from ``NetworkStats.timeline_frame()``): bars span
    their bins (half transparent, so the TET markers at the bins' centres show through), the axis spans the
    bins (the analysed window)."""
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(10, 5), sharex=True)
    begin = timeline["t_begin_s"].to_numpy(float)
    bin_s = float(np.diff(begin).min()) if len(begin) > 1 else 60.0
    mid = (begin + 0.5 * bin_s) / 60.0
    top.plot(mid, timeline["vehicles"], marker=".", color="tab:blue")
    top.set_ylabel("vehicles [count]")
    bottom.bar(mid, timeline["conflicts"], width=0.9 * bin_s / 60.0, color="tab:red", alpha=0.55, label="conflicts")
    if "tet_s" in timeline:
        ax2 = bottom.twinx()
        ax2.plot(mid, timeline["tet_s"], color="k", marker="o", ms=4, label="TET")
        if "expected_tet_s" in timeline:
            ax2.plot(mid, timeline["expected_tet_s"], color="tab:green", marker="s", ms=4, label="expected TET")
        ax2.set_ylabel("TET [s]")
        ax2.set_ylim(bottom=0)
        ax2.legend(loc="best", fontsize=8)
    if len(begin):
        bottom.set_xlim(begin.min() / 60.0, (begin.max() + bin_s) / 60.0)
    bottom.set_ylabel("conflicts [count per bin]")
    bottom.set_xlabel(f"simulation time [min] (bins of {bin_s:g} s, marked at their centres)")
    top.set_title("Vehicles and conflicts over time")
    fig.tight_layout()
    return png_bytes(fig)


#: Behaviour colours; blue (history) and green (true future) are kept for the data, as in the paper's figures.
_BEHAVIOUR_COLOURS = ("tab:red", "tab:orange", "tab:purple", "tab:brown", "tab:pink", "tab:olive", "tab:cyan")


def _behaviour_colours(n: int) -> list[str]:
    return [_BEHAVIOUR_COLOURS[k % len(_BEHAVIOUR_COLOURS)] for k in range(n)]


#: The baseline behaviour drawn underneath the others, dashed (its modes often coincide with theirs).
BASELINE_BEHAVIOUR = "traditional"


def behaviour_styles(behaviours: Sequence[str]) -> list[dict]:
    """Per behaviour how its host plan and ambient modes are drawn, so that none hides another where they
    coincide: :data:`BASELINE_BEHAVIOUR` first (lowest), grey and dashed; the others above it in order, each
    thinner than the one below (a coincident line shows as a coloured core inside a wider one of another
    colour)."""
    colours = _behaviour_colours(len(behaviours))
    order = sorted(range(len(behaviours)), key=lambda b: (behaviours[b] != BASELINE_BEHAVIOUR, b))
    styles: list[dict] = [{} for _ in behaviours]
    for rank, b in enumerate(order):
        wide = (len(order) - 1 - rank) / max(1, len(order) - 1)  # 1 for the lowest, 0 for the top
        base = behaviours[b] == BASELINE_BEHAVIOUR
        styles[b] = {"color": "0.45" if base else colours[b], "ls": "--" if base else "-",
                     "plan_lw": 1.2 + 3.0 * wide, "mode_lw": 1.0 + 3.5 * wide, "zorder": 2 + rank}
    return styles


def plot_pair_trajectories(snap: CriticalPairSnapshot) -> bytes:
    """Host history and plans per behaviour; ambient history, modes (opacity = probability) and true future.
    Behaviours are drawn as :func:`behaviour_styles` says."""
    fig, ax = plt.subplots(figsize=(10, 4.5))
    ax.plot(*snap.host_history_xy_m.T, "--", color="tab:blue", label=f"host {snap.host_id} history")
    ax.plot(*snap.ambient_history_xy_m.T, ":", color="tab:blue", label=f"ambient {snap.ambient_id} history")
    pmax = max(float(snap.probability.max(initial=0.0)), 1e-12)
    for b, (name, st) in enumerate(zip(snap.behaviours, behaviour_styles(snap.behaviours))):
        ax.plot(*snap.host_plans_xy_m[b].T, ls=st["ls"], color=st["color"], lw=st["plan_lw"], zorder=st["zorder"],
                label=f"host plan and ambient modes: {name}")
        for m in range(snap.num_modes):
            alpha = 0.3 + 0.65 * snap.probability[b, m] / pmax
            ax.plot(*snap.ambient_modes_xy_m[b, m].T, ls=st["ls"], color=st["color"], lw=st["mode_lw"],
                    alpha=alpha, zorder=st["zorder"])
    if snap.ambient_future_xy_m is not None:
        ax.plot(*snap.ambient_future_xy_m.T, "-", color="tab:green", lw=2.0, label="ambient true future")
    ax.plot(*snap.host_history_xy_m[-1], "s", color="k", ms=8, label="host now")
    ax.plot(*snap.ambient_history_xy_m[-1], "D", color="k", mfc="none", ms=7, label="ambient now")
    if len(snap.others_xy_m):
        ax.scatter(*snap.others_xy_m.T, c="0.5", s=20, label="other vehicles")
        for vid, (x, y) in zip(snap.others_ids, snap.others_xy_m):
            ax.annotate(vid, (x, y), fontsize=7, color="0.3", xytext=(2, 2), textcoords="offset points")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(f"t = {snap.time_s:.1f} s: host {snap.host_id} vs ambient {snap.ambient_id} "
                 "(ambient modes coloured by host behaviour, opacity = probability)")
    ax.legend(loc="center left", bbox_to_anchor=(1.01, 0.5), fontsize=8)
    return png_bytes(fig)


def plot_incidence(snap: CriticalPairSnapshot) -> bytes:
    """The hypergraph incidence matrix H (rows = vehicles, columns = hyperedges), ones shaded."""
    n, e = snap.incidence.shape
    fig, ax = plt.subplots(figsize=(max(3.0, 0.35 * e + 2.0), max(2.5, 0.3 * n + 1.0)))
    ax.imshow(snap.incidence.astype(float), cmap="Greys", vmin=0, vmax=1, aspect="auto")
    ax.set_yticks(range(n), [str(v) for v in snap.incidence_ids], fontsize=7)
    ax.set_xticks(range(e), [f"u{k + 1}" for k in range(e)], fontsize=7)
    ax.set_xlabel("hyperedge [index]")
    ax.set_ylabel("vehicle [id]")
    ax.set_title(f"Incidence matrix H ({n} x {e})")
    return png_bytes(fig)


def plot_hfttc_distribution(snap: CriticalPairSnapshot) -> bytes:
    """HF-TTC PMF and CDF (top) and HF-ITTC PMF and CDF (bottom), one colour per host behaviour."""
    fig, axes = plt.subplots(2, 2, figsize=(10, 6))
    colours = _behaviour_colours(len(snap.behaviours))
    finite = snap.hfttc_s[np.isfinite(snap.hfttc_s)]
    t_max = max(5.0, float(finite.max(initial=0.0)) * 1.1)
    ittc = distributions.hf_ittc(snap.hfttc_s)
    i_max = max(1.0, float(ittc[np.isfinite(ittc)].max(initial=0.0)) * 1.1)
    for b, name in enumerate(snap.behaviours):
        p = snap.probability[b]
        p_none = float(p[~np.isfinite(snap.hfttc_s[b])].sum())
        for row, (values, top) in enumerate(((snap.hfttc_s[b], t_max), (ittc[b], i_max))):
            x, mass = distributions.atoms(values, p)
            x, mass = x[np.isfinite(x)], mass[np.isfinite(x)]  # HF-TTC inf = no conflict: mass in the legend
            offset = (b - (len(snap.behaviours) - 1) / 2) * 0.01 * top  # keep coincident stems visible
            axes[row, 0].vlines(x + offset, 0, mass, color=colours[b], lw=2)
            axes[row, 0].plot(x + offset, mass, "o", color=colours[b], label=f"{name} (P no conflict {p_none:.2f})")
            grid = np.linspace(0.0, top, 400)
            axes[row, 1].step(grid, distributions.cdf(values, p, grid), where="post", color=colours[b], label=name)
    for row, (label, unit) in enumerate((("HF-TTC", "s"), ("HF-ITTC", "1/s"))):
        axes[row, 0].set_title(f"{label} PMF")
        axes[row, 1].set_title(f"{label} CDF")
        axes[row, 1].set_ylim(0, 1.02)
        for col in range(2):
            axes[row, col].set_xlabel(f"{label} [{unit}]")
    axes[0, 0].legend(fontsize=7)
    axes[0, 1].legend(fontsize=7)
    fig.suptitle(f"t = {snap.time_s:.1f} s, host {snap.host_id}, ambient {snap.ambient_id}")
    fig.tight_layout()
    return png_bytes(fig)


def plot_reliability(reliability: dict[str, dict]) -> bytes:
    """Reliability diagram: observed frequency against mean predicted P(conflict) per bin, one line per score
    (``{name: scoring.reliability(...)}``), with the diagonal of perfect calibration and the counts per bin."""
    fig, (ax, axc) = plt.subplots(2, 1, figsize=(6, 6), sharex=True, gridspec_kw={"height_ratios": [3, 1]})
    ax.plot([0, 1], [0, 1], color="0.6", lw=1, ls="--", label="perfect calibration")
    centres = None
    for name, rel in reliability.items():
        edges = np.asarray(rel["edges"])
        centres = 0.5 * (edges[:-1] + edges[1:])
        mean_p, obs = np.asarray(rel["mean_predicted"], float), np.asarray(rel["observed"], float)
        ok = np.isfinite(mean_p)
        ax.plot(mean_p[ok], obs[ok], marker="o", label=f"{name} (ECE {rel['ece']:.3f})")
        axc.bar(centres, rel["count"], width=0.09, alpha=0.5, label=name)
    ax.set_ylabel("observed frequency of a realized near-miss [-]")
    ax.set_xlim(0, 1)
    ax.set_ylim(0, 1)
    ax.legend(fontsize=8)
    axc.set_yscale("log")
    axc.set_xlabel("predicted P(HF-TTC <= threshold) [-]")
    axc.set_ylabel("pairs per bin [-]")
    return png_bytes(fig)


def plot_driver_cdfs(cdf: dict) -> bytes:
    """Real against simulated CDFs of the time gap per frame and the minimum TTC per pair (a calibration
    record's ``cdf`` block: quantiles at ``levels`` of each side), side by side."""
    levels = np.asarray(cdf["levels"], dtype=float)
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.4))
    for ax, key, label, xmax in ((axes[0], "time_gap_s", "time gap (bumper gap / follower speed) [s]", 4.0),
                                 (axes[1], "min_ttc_s", "minimum TTC per pair [s]", 10.0)):
        for side, style in (("real", dict(color="black", lw=2)), ("simulated", dict(color="tab:blue", ls="--"))):
            q = cdf[key].get(side)
            if q is None:
                continue
            q = np.minimum(np.asarray(q, dtype=float), xmax * 1.5)  # inf (never closing) drawn past the edge
            ax.step(q, levels, where="post", label=side, **style)
        ax.axvline(3.0 if key == "min_ttc_s" else 1.0, color="0.7", lw=0.8)
        ax.set_xlim(0, xmax)
        ax.set_ylim(0, 1)
        ax.set_xlabel(label)
        ax.set_ylabel("share of samples [-]")
        ax.legend(fontsize=8, loc="lower right")
    fig.tight_layout()
    return png_bytes(fig)
