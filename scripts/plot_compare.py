#!/usr/bin/env python3
"""Figures of `tpfit compare`.

usage: plot_compare.py OUT_PREFIX METHOD=POINTS_CSV [METHOD=POINTS_CSV ...]

Each POINTS_CSV is the per-station table the evaluation wrote for one
method's fitted path, or for the compared runs of the input (named input). Writes OUT_PREFIX_curvature.png/.svg (curvature along
arc length, every method overlaid) and OUT_PREFIX_topview.png/.svg (a top
view of each method's path coloured by curvature, one shared log scale).
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402
from matplotlib.colors import LogNorm  # noqa: E402

MAX_STATIONS = 200000  # stations drawn per method; more are thinned evenly


def read(path):
    rows = {"run": [], "x": [], "y": [], "s": [], "k": []}
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            k = r["curvature_per_mm"]
            rows["run"].append(int(r["run"]))
            rows["x"].append(float(r["x_mm"]))
            rows["y"].append(float(r["y_mm"]))
            rows["s"].append(float(r["path_s_mm"]))
            rows["k"].append(abs(float(k)) if k not in ("", "nan") else 0.0)
    step = max(1, len(rows["x"]) // MAX_STATIONS)
    if step > 1:
        rows = {key: v[::step] for key, v in rows.items()}
    return rows


def percentile(values, q):
    v = sorted(values)
    return v[min(len(v) - 1, int(q * (len(v) - 1)))] if v else 1.0


def save(fig, prefix):
    fig.savefig(prefix + ".png", dpi=130)
    fig.savefig(prefix + ".svg")
    plt.close(fig)


def main():
    if len(sys.argv) < 3 or any("=" not in a for a in sys.argv[2:]):
        sys.exit(__doc__)
    prefix = sys.argv[1]
    methods = [a.split("=", 1) for a in sys.argv[2:]]
    data = [(name, read(path)) for name, path in methods]

    fig, ax = plt.subplots(figsize=(12, 5))
    for name, rows in data:
        ax.plot(rows["s"], rows["k"], lw=0.7, label=name)
    ax.set_yscale("symlog", linthresh=1e-3)
    ax.set_xlabel("arc length s (mm)")
    ax.set_ylabel("curvature (1/mm)")
    ax.set_title("curvature along the fitted path, per method")
    ax.legend()
    fig.tight_layout()
    save(fig, prefix + "_curvature")

    top = max([percentile(rows["k"], 0.98) for _, rows in data] + [1e-3])
    norm = LogNorm(vmin=top * 1e-3, vmax=top)
    cols = min(2, len(data))
    nrows = (len(data) + cols - 1) // cols
    fig, axes = plt.subplots(nrows, cols, figsize=(7 * cols, 6 * nrows), squeeze=False)
    line = None
    for i, (name, rows) in enumerate(data):
        ax = axes[i // cols][i % cols]
        segs, vals = [], []
        for j in range(1, len(rows["x"])):
            if rows["run"][j] != rows["run"][j - 1]:
                continue
            segs.append([(rows["x"][j - 1], rows["y"][j - 1]), (rows["x"][j], rows["y"][j])])
            vals.append(max(rows["k"][j], top * 1e-3))
        line = LineCollection(segs, cmap="viridis", norm=norm, linewidths=0.8)
        line.set_array(vals)
        ax.add_collection(line)
        ax.autoscale()
        ax.set_aspect("equal")
        ax.set_title(name)
        ax.set_xlabel("x (mm)")
        ax.set_ylabel("y (mm)")
    for i in range(len(data), nrows * cols):
        axes[i // cols][i % cols].axis("off")
    if line is not None:
        fig.colorbar(line, ax=axes.ravel().tolist(), label="curvature (1/mm)")
    save(fig, prefix + "_topview")


if __name__ == "__main__":
    main()
