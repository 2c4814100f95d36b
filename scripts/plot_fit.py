#!/usr/bin/env python3
"""Before/after figures of `tpfit fit` (the paper's Figs 9 and 10).

usage: plot_fit.py INPUT_POINTS_CSV OUTPUT_POINTS_CSV OUT_PREFIX

Reads the per-station tables written by the evaluation (both sides: the
paper's finite differences on stations at the same spacing) and writes
OUT_PREFIX.png / .svg: a top view of each path coloured by curvature on one
shared colour scale, and curvature along arc length for both. Large paths
are drawn decimated (plot_points.py); points.csv keeps them whole.
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402
from matplotlib.colors import LogNorm  # noqa: E402

import plot_points  # noqa: E402

FLOOR = 1e-6  # 1/mm: curvature shown for straight pieces on the log scale
COLUMNS = ["run", "x_mm", "y_mm", "path_s_mm", "curvature_per_mm", "corner", "c2", "inflexion_eng"]


def read(path):
    rows = plot_points.read_points(path, COLUMNS)
    rows["x"], rows["y"] = rows["x_mm"], rows["y_mm"]
    rows["k"] = np.nan_to_num(np.abs(rows["curvature_per_mm"]), nan=0.0)
    return rows


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    before, after = read(sys.argv[1]), read(sys.argv[2])
    large = plot_points.is_large(before) or plot_points.is_large(after)
    top = max(np.percentile(before["k"], 98) if len(before["k"]) else 0.0,
              np.percentile(after["k"], 98) if len(after["k"]) else 0.0, 1e-3)
    norm = LogNorm(vmin=top * 1e-3, vmax=top)
    fig = plt.figure(figsize=(14, 9))
    grid = fig.add_gridspec(2, 2, height_ratios=[3, 1.3])
    for col, (rows, title) in enumerate(((before, "input G01"), (after, "fitted output"))):
        ax = fig.add_subplot(grid[0, col])
        segs, vals, idx = plot_points.segments(rows, "k", FLOOR)
        lc = LineCollection(segs, cmap="turbo", norm=norm, linewidths=0.8, rasterized=large)
        lc.set_array(vals)
        ax.add_collection(lc)
        ax.autoscale()
        ax.set_aspect("equal")
        for key, marker, color, label in (("corner", "s", "k", "corner / HBP"),
                                          ("c2", "x", "m", "C2 discontinuity"),
                                          ("inflexion_eng", "o", "g", "engineering inflexion")):
            xs, ys, count = plot_points.markers(rows, key)
            if count:
                ax.scatter(xs, ys, s=8, marker=marker, c=color, label=f"{label} ({count})",
                           zorder=3, rasterized=large)
        shown = f" (drawn: {len(idx)} of {len(rows['x'])} stations)" if len(idx) < len(rows["x"]) else ""
        ax.set_title(title + shown, fontsize="small")
        ax.set_xlabel("x (mm)")
        ax.set_ylabel("y (mm)")
        if ax.get_legend_handles_labels()[0]:
            ax.legend(loc="upper right", fontsize=7)
        plot_points.plain_log(fig.colorbar(lc, ax=ax, label="curvature (1/mm)").ax.yaxis)
    ax = fig.add_subplot(grid[1, :])
    for rows, lw, label in ((before, 0.5, "input G01"), (after, 0.7, "fitted")):
        s, k = plot_points.profile(rows, "k")
        ax.semilogy(s, np.maximum(k, FLOOR), lw=lw, label=label)
    plot_points.plain_log(ax.yaxis)
    ax.set_xlabel("path length s (mm)")
    ax.set_ylabel("curvature (1/mm)")
    ax.legend()
    plot_points.layout(fig, large)
    plot_points.save(fig, sys.argv[3], dpi=130, large=large)


if __name__ == "__main__":
    main()
