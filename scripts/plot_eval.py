#!/usr/bin/env python3
"""Figures of `tpfit eval` (the paper's Figs 8-10).

usage: plot_eval.py POINTS_CSV SUMMARY_JSON OUT_PREFIX

Reads the per-station table and the summary written by the evaluation and
writes OUT_PREFIX.png and OUT_PREFIX.svg: a top view (XY) of the path
coloured by curvature (log scale) with shape corners, C2 discontinuities
and engineering inflexions marked, and curvature and jerk along arc length.
Large paths are drawn decimated (plot_points.py); points.csv keeps them whole.
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402
from matplotlib.colors import LogNorm  # noqa: E402

import plot_points  # noqa: E402

FLOOR = 1e-6  # 1/mm: curvature shown for straight pieces on the log scale
COLUMNS = ["run", "x_mm", "y_mm", "path_s_mm", "curvature_per_mm", "jerk_per_mm2", "corner", "c2",
           "inflexion_eng"]


def main(argv):
    if len(argv) != 4:
        sys.stderr.write(__doc__)
        return 2
    rows = plot_points.read_points(argv[1], COLUMNS)
    rows["x"], rows["y"] = rows["x_mm"], rows["y_mm"]
    with open(argv[2]) as f:
        summary = json.load(f)
    large = plot_points.is_large(rows)
    fig, (top, curv, jerk) = plt.subplots(
        3, 1, figsize=(9, 12), gridspec_kw={"height_ratios": [3, 1, 1]})
    segs, vals, idx = plot_points.segments(rows, "curvature_per_mm", FLOOR)
    if len(segs):
        lo = max(vals.min(), FLOOR)
        hi = max(vals.max(), lo * 10)
        lc = LineCollection(segs, cmap="viridis", norm=LogNorm(vmin=lo, vmax=hi), linewidths=1.2,
                            rasterized=large)
        lc.set_array(vals)
        top.add_collection(lc)
        plot_points.plain_log(fig.colorbar(lc, ax=top, label="curvature (1/mm)").ax.yaxis)
    for key, marker, colour, label in [("corner", "s", "red", "corner"),
                                       ("c2", "^", "orange", "C2 discontinuity"),
                                       ("inflexion_eng", "o", "magenta", "engineering inflexion")]:
        xs, ys, count = plot_points.markers(rows, key)
        top.scatter(xs, ys, marker=marker, s=18, facecolors="none", edgecolors=colour,
                    label=f"{label} ({count})", rasterized=large)
    top.set_aspect("equal", adjustable="datalim")
    top.autoscale_view()
    top.set_xlabel("x (mm)")
    top.set_ylabel("y (mm)")
    total = summary.get("total", {})
    view = f"\ndrawn decimated ({len(idx)} of {len(rows['x'])} stations)" if len(idx) < len(rows["x"]) else ""
    top.set_title(f"{os.path.basename(summary.get('source', ''))}: {summary.get('path_kind', '')}, "
                  f"length {total.get('length_mm', 0):.1f} mm, "
                  f"cycle time {total.get('cycle_time_s', 0):.2f} s{view}", fontsize="small")
    top.legend(loc="best", fontsize="small")
    for ax, key, label in [(curv, "curvature_per_mm", "curvature (1/mm)"),
                           (jerk, "jerk_per_mm2", "jerk |C'''(s)| (1/mm²)")]:
        s, v = plot_points.profile(rows, key)
        ax.plot(s, v, lw=0.6)
        if len(v):
            ax.set_yscale("log")
            plot_points.plain_log(ax.yaxis)
        ax.set_xlabel("arc length (mm)")
        ax.set_ylabel(label)
    plot_points.layout(fig, large)
    plot_points.save(fig, argv[3], large=large)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
