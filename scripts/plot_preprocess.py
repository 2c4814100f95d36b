#!/usr/bin/env python3
"""Figures of `tpfit preprocess` (paper Figs 1, 3, 8 and 4).

usage: plot_preprocess.py OUT_DIR
Reads OUT_DIR/points.csv and OUT_DIR/mu_sweep.csv written by the C++ side and
writes OUT_DIR/preprocess_path.{png,svg} (the path in XY with hard breaks by
source and soft breaks marked, and P_c along the run with the most hard
breaks) and OUT_DIR/preprocess_mu.{png,svg} (one subsection smoothed at
several mu).
"""
import csv
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

MARKERS = {
    "run_end": ("k", "s", "run end"),
    "feed_change": ("tab:purple", "D", "feed change"),
    "absolute": ("tab:red", "o", "isAbsHBP"),
    "long_line": ("tab:orange", ".", "long line"),
    "long_or_uneven": ("tab:brown", "^", "candidate: long/uneven"),
    "compound": ("tab:green", "v", "candidate: P_c > P_th"),
}


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def save(fig, stem):
    fig.tight_layout()
    fig.savefig(stem + ".png", dpi=130)
    fig.savefig(stem + ".svg")
    plt.close(fig)


def plot_path(rows, stem):
    runs = defaultdict(list)
    for r in rows:
        runs[int(r["run"])].append(r)
    fig, (ax, axp) = plt.subplots(1, 2, figsize=(13, 6), gridspec_kw={"width_ratios": [3, 2]})
    for pts in runs.values():
        ax.plot([float(p["x_mm"]) for p in pts], [float(p["y_mm"]) for p in pts],
                "-", color="0.6", lw=0.5)
    for source, (color, marker, label) in MARKERS.items():
        sel = [r for r in rows if r["hbp_source"] == source]
        if sel:
            ax.scatter([float(r["x_mm"]) for r in sel], [float(r["y_mm"]) for r in sel],
                       s=6 if source == "long_line" else 18, c=color, marker=marker,
                       label=f"{label} ({len(sel)})", zorder=3)
    soft = [r for r in rows if r["soft_break"] == "1"]
    if soft:
        ax.scatter([float(r["x_mm"]) for r in soft], [float(r["y_mm"]) for r in soft], s=14,
                   c="tab:blue", marker="x", label=f"soft break ({len(soft)})", zorder=3)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    ax.set_title("Hard and soft breaks")
    ax.legend(fontsize=7, loc="best")
    # P_c along the run with the most feature breaks.
    def features(pts):
        return sum(p["hbp_source"] in ("absolute", "compound", "long_or_uneven") for p in pts)
    best = max(runs, key=lambda k: (features(runs[k]), len(runs[k])))
    pts = runs[best]
    axp.semilogy([int(p["pos"]) for p in pts], [max(float(p["pc"]), 1e-12) for p in pts],
                 lw=0.7, color="0.3")
    for source, (color, marker, label) in MARKERS.items():
        sel = [p for p in pts if p["hbp_source"] == source]
        if sel and source != "long_line":
            axp.scatter([int(p["pos"]) for p in sel], [max(float(p["pc"]), 1e-12) for p in sel],
                        c=color, marker=marker, s=14, label=label)
    axp.set_xlabel(f"reduced point (run {best})")
    axp.set_ylabel("compound parameter P_c (rad^2)")
    axp.set_title("P_c = 2^B theta^2")
    axp.legend(fontsize=7)
    save(fig, stem)


def plot_mu(rows, stem):
    by_mu = defaultdict(list)
    for r in rows:
        by_mu[float(r["mu"])].append(r)
    if not by_mu:
        return
    first = next(iter(by_mu.values()))
    # Project on the two principal in-plane axes of the original points.
    import numpy as np
    p = np.array([[float(r["px_mm"]), float(r["py_mm"]), float(r["pz_mm"])] for r in first])
    c = p.mean(axis=0)
    _, _, vt = np.linalg.svd(p - c)
    fig, ax = plt.subplots(figsize=(8, 5))
    proj = (p - c) @ vt[:2].T
    ax.plot(proj[:, 0], proj[:, 1], "k.-", lw=1.5, label="original", zorder=4)
    for mu, pts in sorted(by_mu.items()):
        x = np.array([[float(r["x_mm"]), float(r["y_mm"]), float(r["z_mm"])] for r in pts])
        q = (x - c) @ vt[:2].T
        ax.plot(q[:, 0], q[:, 1], ".-", lw=1, label=f"mu = {mu:g}")
    ax.set_xlabel("principal axis 1 (mm)")
    ax.set_ylabel("principal axis 2 (mm)")
    ax.set_title("Point smoothing of one subsection (eq. 3, fixed ends)")
    ax.legend(fontsize=8)
    save(fig, stem)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    plot_path(read_rows(out + "/points.csv"), out + "/preprocess_path")
    plot_mu(read_rows(out + "/mu_sweep.csv"), out + "/preprocess_mu")


if __name__ == "__main__":
    main()
