#!/usr/bin/env python3
"""Before/after figures of `tpfit fit` (the paper's Figs 9 and 10).

usage: plot_fit.py [--3d] [--title=TEXT] INPUT_POINTS_CSV OUTPUT_POINTS_CSV OUT_PREFIX

Reads the per-station tables written by the evaluation (both sides: the
paper's finite differences on stations at the same spacing) and writes
OUT_PREFIX.png / .svg: a top view of each path coloured by curvature on one
shared colour scale (--3d: an oblique 3-D view, for surface finishing
paths whose curvature lives in z), and curvature along arc length for both.
Large paths are drawn decimated (plot_points.py); points.csv keeps them
whole.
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
COLUMNS = ["run", "x_mm", "y_mm", "z_mm", "path_s_mm", "curvature_per_mm", "corner", "c2", "inflexion_eng"]


def read(path):
    rows = plot_points.read_points(path, COLUMNS)
    rows["x"], rows["y"], rows["z"] = rows["x_mm"], rows["y_mm"], rows["z_mm"]
    rows["k"] = np.nan_to_num(np.abs(rows["curvature_per_mm"]), nan=0.0)
    return rows


def draw_3d(fig, cell, rows, norm, large):
    """The path as 3-D segments coloured by curvature; returns the mappable."""
    from mpl_toolkits.mplot3d.art3d import Line3DCollection
    ax = fig.add_subplot(cell, projection="3d")
    idx = plot_points.kept_stations(rows["run"])
    values = np.maximum(plot_points.bucket_max(rows["k"], idx), FLOOR)
    a, b = idx[:-1], idx[1:]
    same = rows["run"][a] == rows["run"][b]
    segs = np.stack([np.column_stack([rows["x"][a], rows["y"][a], rows["z"][a]]),
                     np.column_stack([rows["x"][b], rows["y"][b], rows["z"][b]])], axis=1)[same]
    lc = Line3DCollection(segs, cmap="turbo", norm=norm, linewidths=0.6, rasterized=large)
    lc.set_array(values[same])
    ax.add_collection3d(lc)
    for coord, setter in (("x", ax.set_xlim), ("y", ax.set_ylim), ("z", ax.set_zlim)):
        lo, hi = float(np.min(rows[coord])), float(np.max(rows[coord]))
        setter(lo, hi if hi > lo else lo + 1e-3)
    ax.set_box_aspect((np.ptp(rows["x"]) or 1, np.ptp(rows["y"]) or 1,
                       max(np.ptp(rows["z"]), 0.15 * max(np.ptp(rows["x"]), np.ptp(rows["y"])))))
    ax.view_init(elev=35, azim=-60)
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    ax.set_zlabel("z (mm)")
    return ax, lc, idx


def main():
    args = sys.argv[1:]
    three_d = "--3d" in args
    titles = [a[len("--title="):] for a in args if a.startswith("--title=")]
    args = [a for a in args if a != "--3d" and not a.startswith("--title=")]
    if len(args) != 3:
        sys.exit(__doc__)
    sys.argv[1:] = args
    before, after = read(sys.argv[1]), read(sys.argv[2])
    large = plot_points.is_large(before) or plot_points.is_large(after)
    top = max(np.percentile(before["k"], 98) if len(before["k"]) else 0.0,
              np.percentile(after["k"], 98) if len(after["k"]) else 0.0, 1e-3)
    norm = LogNorm(vmin=top * 1e-3, vmax=top)
    fig = plt.figure(figsize=(14, 9))
    grid = fig.add_gridspec(2, 2, height_ratios=[3, 1.3])
    for col, (rows, title) in enumerate(((before, "input G01"), (after, "fitted output"))):
        if three_d:
            ax, lc, idx = draw_3d(fig, grid[0, col], rows, norm, large)
            shown = f" (drawn: {len(idx)} of {len(rows['x'])} stations)" if len(idx) < len(rows["x"]) else ""
            ax.set_title(title + shown, fontsize="small")
            plot_points.plain_log(fig.colorbar(lc, ax=ax, label="curvature (1/mm)",
                                               shrink=0.7, pad=0.12).ax.yaxis)
            continue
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
    if titles:
        fig.suptitle(titles[0], fontsize="medium")
    plot_points.layout(fig, large)
    plot_points.save(fig, sys.argv[3], dpi=130, large=large)


if __name__ == "__main__":
    main()
