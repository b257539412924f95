"""The report's map of where the conflicts are (:mod:`~sumo_ai2.report.corridor` for the frame).

A corridor is drawn as one straightened strip per direction (position along the road against the lane); any
other network on axes fitted to it (equal scales, the figure shaped like the network). Either way conflicts
are counted per segment or grid cell and type and drawn as markers sized by the count, and the edges are
labelled where there is room, so that markers and labels do not pile up.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pandas as pd
import matplotlib.pyplot as plt
from matplotlib.collections import LineCollection
from matplotlib.lines import Line2D

from sumo_ai2.report import corridor
from sumo_ai2.report.plots import TYPE_STYLE, Lane, png_bytes

#: Marker area [pt²] of the largest count; a count of one is at least :data:`MIN_AREA`.
MAX_AREA, MIN_AREA = 300.0, 12.0
#: Vertical offset of each type's markers inside a lane row, so that types in one cell stay apart.
_TYPE_OFFSET = dict(zip(TYPE_STYLE, (-0.22, 0.22, 0.0)))
#: An edge is labelled when it spans at least this share of the strip (or is among the busiest on a map).
MIN_LABEL_SHARE, MAP_LABELS = 0.035, 8
#: The tallest a map's axes may be [in], so that the first screen holds the map.
MAX_MAP_HEIGHT_IN = 3.2


def _areas(counts: np.ndarray, top: float) -> np.ndarray:
    """Marker areas proportional to the counts (a largest count under 10 keeps its markers small)."""
    return np.maximum(MIN_AREA, MAX_AREA * counts / max(top, 10.0))


def _size_legend(ax, top: int, where: str) -> None:
    """Legend of the conflict types and of what a marker's size means."""
    handles = [Line2D([], [], ls="", marker=m, mfc=c, mec="k", ms=7, label=k) for k, (m, c) in TYPE_STYLE.items()]
    for n in sorted({1, max(1, top // 4), top}):
        handles.append(Line2D([], [], ls="", marker="o", mfc="none", mec="0.3",
                              ms=float(np.sqrt(_areas(np.array([n]), top)[0])), label=f"{n} conflict{'s' * (n > 1)}"))
    ax.legend(handles=handles, loc=where, fontsize=7, ncol=len(handles), frameon=False,
              bbox_to_anchor=(0.5, 1.0), handlelength=2.6, handletextpad=0.6, columnspacing=1.4)


def _draw_cells(ax, cells: pd.DataFrame, x: str, y: str, top: int, offset: bool) -> None:
    for kind, (marker, colour) in TYPE_STYLE.items():
        mine = cells[cells["ConflictType"] == kind]
        if not len(mine):
            continue
        yy = mine[y].to_numpy(float) + (_TYPE_OFFSET[kind] if offset else 0.0)
        ax.scatter(mine[x], yy, s=_areas(mine["count"].to_numpy(float), top), marker=marker, c=colour,
                   edgecolor="k", linewidth=0.5, alpha=0.85, zorder=3)
        for xx, y1, n in zip(mine[x], yy, mine["count"]):
            if n >= max(2, 0.25 * top):
                ax.annotate(str(n), (xx, y1), fontsize=6, ha="center", va="center", zorder=4)


def _strip(lanes: Sequence[Lane], conflicts: pd.DataFrame | None, axis: corridor.Axis) -> bytes:
    table = corridor.lane_table(lanes, axis)
    # the direction lying further to the left of the axis on top, as on a map turned so that the axis points right
    directions = list(table.groupby("direction")["d"].mean().sort_values(ascending=False).index)
    heights = [int(table.loc[table["direction"] == d, "row"].max()) + 1 for d in directions]
    fig, axes = plt.subplots(len(directions), 1, sharex=True, squeeze=False,
                             figsize=(11.5, 1.0 + 0.2 * sum(heights) + 0.3 * len(directions)),
                             gridspec_kw={"height_ratios": heights})
    seg = corridor.segment_m(axis.length_m)
    placed = (corridor.place_on_corridor(conflicts, lanes, axis, table) if conflicts is not None and len(conflicts)
              else pd.DataFrame(columns=["direction", "row", "s", "ConflictType"]))
    placed["segment"] = (np.floor(placed["s"].astype(float) / seg) + 0.5) * seg
    cells = corridor.counts_per_cell(placed, ["direction", "row", "segment"])
    top = int(cells["count"].max()) if len(cells) else 1
    for ax, sign, rows in zip(axes[:, 0], directions, heights):
        mine = table[table["direction"] == sign]
        for lane in mine.itertuples():
            ax.plot([lane.s0, lane.s1], [lane.row, lane.row], color="0.88" if lane.side else "0.8",
                    lw=7, solid_capstyle="butt", zorder=1)
        for edge, spans in mine.groupby("edge"):
            s0, s1 = spans["s0"].min(), spans["s1"].max()
            side = bool(spans["side"].any())
            if not side:
                ax.axvline(s0, color="0.6", lw=0.5, ls=":", zorder=0)
            if (s1 - s0) >= MIN_LABEL_SHARE * axis.length_m:
                y = rows - 1 + 0.36 if side else -0.62
                ax.text(0.5 * (s0 + s1), y, edge, fontsize=7, ha="center", va="center", color="0.25", clip_on=True)
        _draw_cells(ax, cells[cells["direction"] == sign], "segment", "row", top, offset=True)
        labels = [f"lane {r + 1}" for r in range(rows)]
        if mine["side"].any():
            labels[-1] = "ramps, side roads"
        ax.set_yticks(range(rows), labels, fontsize=7)
        # the inner lanes of both directions face each other across the median, as on the road
        ax.set_ylim(*((-0.95, rows - 0.15) if ax is axes[0, 0] and len(directions) > 1 else (rows - 0.15, -0.95)))
        ax.set_ylabel(f"{axis.heading(sign)}\n{'→' if sign > 0 else '←'} [lane]", fontsize=8)
        ax.tick_params(axis="x", labelsize=8)
    axes[-1, 0].set_xlim(-0.01 * axis.length_m, 1.01 * axis.length_m)
    axes[-1, 0].set_xlabel(f"position along the corridor [m] (conflicts counted per {seg:g} m; lane 1 = inner lane)")
    _size_legend(axes[0, 0], top, "lower center")
    axes[0, 0].set_title("Where: conflicts per road segment, lane and type (straightened, one strip per direction)",
                         fontsize=9, pad=22)
    return png_bytes(fig)


def _halfway(shape: np.ndarray) -> np.ndarray:
    """The point halfway along a polyline."""
    cum = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(shape, axis=0).T))])
    return np.array([np.interp(cum[-1] / 2, cum, shape[:, 0]), np.interp(cum[-1] / 2, cum, shape[:, 1])])


def _fitted(lanes: Sequence[Lane], conflicts: pd.DataFrame | None) -> bytes:
    pts = np.concatenate([np.asarray(xy, float)[:, :2] for _, _, xy in lanes])
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    span = np.maximum(hi - lo, 1.0)
    height = float(np.clip(9.5 * span[1] / span[0], 2.0, MAX_MAP_HEIGHT_IN))  # the first screen holds it
    fig, ax = plt.subplots(figsize=(11.5, height + 0.8))
    per_edge = conflicts["edge"].value_counts() if conflicts is not None and len(conflicts) else pd.Series(dtype=int)
    heat = np.array([per_edge.get(edge, 0) for edge, _, _ in lanes], dtype=float)
    lc = LineCollection([np.asarray(xy, float)[:, :2] for _, _, xy in lanes], cmap="YlOrRd", linewidths=2.0)
    lc.set_array(heat)
    lc.set_clim(0, max(1.0, heat.max(initial=0.0)))
    ax.add_collection(lc)
    fig.colorbar(lc, ax=ax, label="conflicts on edge [count]", shrink=0.8, pad=0.01)
    cell = float(span.max()) / 40.0
    top = 1
    if conflicts is not None and len(conflicts):
        xy = corridor.conflict_xy(conflicts)
        ok = np.isfinite(xy).all(axis=1)
        keys = pd.DataFrame({"i": np.floor(xy[ok, 0] / cell), "j": np.floor(xy[ok, 1] / cell), "x": xy[ok, 0],
                             "y": xy[ok, 1], "ConflictType": conflicts["ConflictType"].to_numpy()[ok]})
        cells = keys.groupby(["i", "j", "ConflictType"]).agg(count=("x", "size"), cx=("x", "mean"), cy=("y", "mean"))
        cells = cells.reset_index()  # a marker per cell and type, at its conflicts' mean position
        top = int(cells["count"].max()) if len(cells) else 1
        _draw_cells(ax, cells, "cx", "cy", top, offset=False)
    placed: list[np.ndarray] = []
    for edge in per_edge.index[:MAP_LABELS]:
        shapes = [np.asarray(xy, float)[:, :2] for e, _, xy in lanes if e == edge]
        if not shapes:
            continue
        mid = _halfway(shapes[0])
        if all(np.hypot(*(mid - p)) > 0.06 * span.max() for p in placed):
            placed.append(mid)
            ax.annotate(f"{edge} ({per_edge[edge]})", mid, fontsize=7, xytext=(4, 4), textcoords="offset points",
                        bbox=dict(boxstyle="round,pad=0.15", fc="white", ec="0.7", alpha=0.8), zorder=5)
    ax.set_xlim(lo[0] - 0.03 * span[0], hi[0] + 0.03 * span[0])
    ax.set_ylim(lo[1] - 0.05 * span[1], hi[1] + 0.05 * span[1])
    ax.set_aspect("equal", adjustable="box")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    _size_legend(ax, top, "lower center")
    ax.set_title(f"Where: conflicts per {cell:.0f} m cell and type, edges by conflicts (heat)", fontsize=9, pad=22)
    return png_bytes(fig)


def plot_network_map(lanes: Sequence[Lane], conflicts: pd.DataFrame | None = None) -> bytes:
    """The map (module docstring): a straightened strip for a corridor, else the network on fitted axes."""
    axis = corridor.principal_axis(lanes)
    if axis.aspect >= corridor.CORRIDOR_ASPECT:
        return _strip(lanes, conflicts, axis)
    return _fitted(lanes, conflicts)
