#!/usr/bin/env python3
"""Figures of `tpfit eval` (the paper's Figs 8-10).

usage: plot_eval.py POINTS_CSV SUMMARY_JSON OUT_PREFIX

Reads the per-station table and the summary written by the evaluation and
writes OUT_PREFIX.png and OUT_PREFIX.svg: a top view (XY) of the path
coloured by curvature (log scale) with shape corners, C2 discontinuities
and engineering inflexions marked, and curvature and jerk along arc length.
"""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402
from matplotlib.colors import LogNorm  # noqa: E402

FLOOR = 1e-6  # 1/mm: curvature shown for straight pieces on the log scale


def number(text):
    try:
        v = float(text)
    except ValueError:
        return math.nan
    return v


def read_points(path):
    cols = ["run", "x", "y", "s", "k", "jerk", "corner", "c2", "infl"]
    rows = {c: [] for c in cols}
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            rows["run"].append(int(r["run"]))
            rows["x"].append(float(r["x_mm"]))
            rows["y"].append(float(r["y_mm"]))
            rows["s"].append(float(r["path_s_mm"]))
            rows["k"].append(number(r["curvature_per_mm"]))
            rows["jerk"].append(number(r["jerk_per_mm2"]))
            rows["corner"].append(r["corner"] == "1")
            rows["c2"].append(r["c2"] == "1")
            rows["infl"].append(r["inflexion_eng"] == "1")
    return rows


def main(argv):
    if len(argv) != 4:
        sys.stderr.write(__doc__)
        return 2
    rows = read_points(argv[1])
    with open(argv[2]) as f:
        summary = json.load(f)
    fig, (top, curv, jerk) = plt.subplots(
        3, 1, figsize=(9, 12), gridspec_kw={"height_ratios": [3, 1, 1]})
    segs, vals = [], []
    for i in range(1, len(rows["x"])):
        if rows["run"][i] != rows["run"][i - 1]:
            continue
        segs.append([(rows["x"][i - 1], rows["y"][i - 1]), (rows["x"][i], rows["y"][i])])
        k = rows["k"][i]
        vals.append(max(k if not math.isnan(k) else FLOOR, FLOOR))
    if segs:
        lo = max(min(vals), FLOOR)
        hi = max(max(vals), lo * 10)
        lc = LineCollection(segs, cmap="viridis", norm=LogNorm(vmin=lo, vmax=hi), linewidths=1.2)
        lc.set_array(vals)
        top.add_collection(lc)
        fig.colorbar(lc, ax=top, label="curvature (1/mm)")
    for key, marker, colour, label in [("corner", "s", "red", "corner"),
                                       ("c2", "^", "orange", "C2 discontinuity"),
                                       ("infl", "o", "magenta", "engineering inflexion")]:
        xs = [x for x, flag in zip(rows["x"], rows[key]) if flag]
        ys = [y for y, flag in zip(rows["y"], rows[key]) if flag]
        top.scatter(xs, ys, marker=marker, s=18, facecolors="none", edgecolors=colour,
                    label=f"{label} ({len(xs)})")
    top.set_aspect("equal", adjustable="datalim")
    top.autoscale_view()
    top.set_xlabel("x (mm)")
    top.set_ylabel("y (mm)")
    total = summary.get("total", {})
    top.set_title(f"{os.path.basename(summary.get('source', ''))}: {summary.get('path_kind', '')}, "
                  f"length {total.get('length_mm', 0):.1f} mm, "
                  f"cycle time {total.get('cycle_time_s', 0):.2f} s")
    top.legend(loc="best", fontsize="small")
    for ax, key, label in [(curv, "k", "curvature (1/mm)"), (jerk, "jerk", "jerk |C'''(s)| (1/mm²)")]:
        xs = [s for s, v in zip(rows["s"], rows[key]) if not math.isnan(v) and v > 0]
        ys = [v for v in rows[key] if not math.isnan(v) and v > 0]
        ax.plot(xs, ys, lw=0.6)
        if ys:
            ax.set_yscale("log")
        ax.set_xlabel("arc length (mm)")
        ax.set_ylabel(label)
    fig.tight_layout()
    for ext in ("png", "svg"):
        # Temp file + rename, like every other output of the project.
        tmp = f"{argv[3]}.{ext}.tmp.{os.getpid()}"
        fig.savefig(tmp, dpi=150, format=ext)
        os.replace(tmp, f"{argv[3]}.{ext}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
