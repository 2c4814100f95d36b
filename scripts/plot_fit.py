#!/usr/bin/env python3
"""Before/after figures of `tpfit fit` (the paper's Figs 9 and 10).

usage: plot_fit.py INPUT_POINTS_CSV OUTPUT_POINTS_CSV OUT_PREFIX

Reads the per-station tables written by the evaluation (input: G01 finite
differences, output: the fitted splines sampled analytically) and writes
OUT_PREFIX.png / .svg: a top view of each path coloured by curvature on one
shared colour scale, and curvature along arc length for both.
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402
from matplotlib.colors import LogNorm  # noqa: E402


def read(path):
    rows = {"run": [], "x": [], "y": [], "s": [], "k": [], "corner": [], "c2": [], "infl": []}
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            rows["run"].append(int(r["run"]))
            rows["x"].append(float(r["x_mm"]))
            rows["y"].append(float(r["y_mm"]))
            rows["s"].append(float(r["path_s_mm"]))
            rows["k"].append(abs(float(r["curvature_per_mm"])) if r["curvature_per_mm"] not in ("", "nan") else 0.0)
            rows["corner"].append(r["corner"] == "1")
            rows["c2"].append(r["c2"] == "1")
            rows["infl"].append(r["inflexion_eng"] == "1")
    return rows


def segments(rows):
    segs, vals = [], []
    for i in range(1, len(rows["x"])):
        if rows["run"][i] != rows["run"][i - 1]:
            continue
        segs.append([(rows["x"][i - 1], rows["y"][i - 1]), (rows["x"][i], rows["y"][i])])
        vals.append(max(rows["k"][i], 1e-6))
    return segs, vals


def percentile(values, q):
    v = sorted(values)
    return v[min(len(v) - 1, int(q * (len(v) - 1)))] if v else 1.0


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    before, after = read(sys.argv[1]), read(sys.argv[2])
    top = max(percentile(before["k"], 0.98), percentile(after["k"], 0.98), 1e-3)
    norm = LogNorm(vmin=top * 1e-3, vmax=top)
    fig = plt.figure(figsize=(14, 9))
    grid = fig.add_gridspec(2, 2, height_ratios=[3, 1.3])
    for col, (rows, title) in enumerate(((before, "input G01 (finite differences)"),
                                          (after, "fitted B-splines (analytic)"))):
        ax = fig.add_subplot(grid[0, col])
        segs, vals = segments(rows)
        lc = LineCollection(segs, cmap="turbo", norm=norm, linewidths=0.8)
        lc.set_array(vals)
        ax.add_collection(lc)
        ax.autoscale()
        ax.set_aspect("equal")
        for key, marker, color, label in (("corner", "s", "k", "corner / HBP"),
                                          ("c2", "x", "m", "C2 discontinuity"),
                                          ("infl", "o", "g", "engineering inflexion")):
            xs = [x for x, f in zip(rows["x"], rows[key]) if f]
            ys = [y for y, f in zip(rows["y"], rows[key]) if f]
            if xs:
                ax.scatter(xs, ys, s=8, marker=marker, c=color, label=f"{label} ({len(xs)})",
                           zorder=3)
        ax.set_title(title)
        ax.set_xlabel("x (mm)")
        ax.set_ylabel("y (mm)")
        if ax.get_legend_handles_labels()[0]:
            ax.legend(loc="upper right", fontsize=7)
        fig.colorbar(lc, ax=ax, label="curvature (1/mm)")
    ax = fig.add_subplot(grid[1, :])
    ax.semilogy(before["s"], [max(k, 1e-6) for k in before["k"]], lw=0.5, label="input G01")
    ax.semilogy(after["s"], [max(k, 1e-6) for k in after["k"]], lw=0.7, label="fitted")
    ax.set_xlabel("path length s (mm)")
    ax.set_ylabel("curvature (1/mm)")
    ax.legend()
    fig.tight_layout()
    for ext in ("png", "svg"):
        fig.savefig(f"{sys.argv[3]}.{ext}", dpi=130)


if __name__ == "__main__":
    main()
