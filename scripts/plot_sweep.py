#!/usr/bin/env python3
"""Figures of `tpfit sweep` / `tpfit merge` (paper Figs 3/8, 4, 5, 9/10 and
the trade-off front of a parameter sweep).

usage: plot_sweep.py OUT_DIR

Reads OUT_DIR/sweep.json (stage, swept keys, figures), OUT_DIR/table.csv
(one row a point) and the point artifacts under OUT_DIR/points/<hash>/
written by the C++ side, and writes OUT_DIR/figures/<figure>.png and .svg:
  hbp          tool path in XY with hard breaks by source and soft breaks
  smoothing    original vs smoothed points, one curve a point, + displacement
  fit_overlay  input points and fitted path, one panel a point
  curvature    scripts/plot_fit.py on each point (curvature_<index>.*)
  tradeoff     control points vs integral |dk/ds| and vs cycle time, Pareto
               points (smaller is better on both) marked
"""
import csv
import json
import math
import os
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HBP_STYLE = {
    "run_end": ("k", "s"),
    "feed_change": ("tab:purple", "D"),
    "absolute": ("tab:red", "o"),
    "long_line": ("tab:orange", "."),
    "long_or_uneven": ("tab:brown", "^"),
    "compound": ("tab:green", "v"),
}
MAX_PANELS = 6
MAX_FIT_PANELS = 16  # fit_overlay: 2 methods x 4 fitters x smoothing on/off


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def save(fig, out_dir, stem):
    os.makedirs(os.path.join(out_dir, "figures"), exist_ok=True)
    fig.tight_layout()
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(out_dir, "figures", f"{stem}.{ext}"), dpi=110)
    plt.close(fig)


def label(row, axes):
    parts = [f"{k}={row[k]}" for k in axes if k in row]
    return ", ".join(parts) if parts else row["dataset"]


def artifact(out_dir, row, *names):
    return os.path.join(out_dir, "points", row["hash"], *names)


def panels(n, max_cols=3):
    cols = min(n, max_cols)
    rows = (n + cols - 1) // cols
    fig, axs = plt.subplots(rows, cols, figsize=(5.2 * cols, 4.4 * rows), squeeze=False)
    for ax in axs.flat[n:]:
        ax.set_visible(False)
    return fig, list(axs.flat)


def plot_hbp(out_dir, rows, axes):
    rows = [r for r in rows if os.path.exists(artifact(out_dir, r, "hbp.csv"))][:MAX_PANELS]
    if not rows:
        return
    fig, axs = panels(len(rows))
    for ax, row in zip(axs, rows):
        pts = read_csv(artifact(out_dir, row, "hbp.csv"))
        by_run = {}
        for p in pts:
            by_run.setdefault(p["run"], []).append(p)
        for run in by_run.values():
            ax.plot([float(p["x_mm"]) for p in run], [float(p["y_mm"]) for p in run], "-",
                    color="0.65", lw=0.5)
        for source, (color, marker) in HBP_STYLE.items():
            sel = [p for p in pts if p["hbp_source"] == source]
            if sel:
                ax.scatter([float(p["x_mm"]) for p in sel], [float(p["y_mm"]) for p in sel],
                           s=14, c=color, marker=marker, label=f"HBP {source} ({len(sel)})",
                           zorder=3)
        corners = [p for p in pts if p.get("span_break") == "1"]
        if corners:
            ax.scatter([float(p["x_mm"]) for p in corners], [float(p["y_mm"]) for p in corners],
                       s=46, facecolors="none", edgecolors="k", linewidths=0.7,
                       label=f"span method hard break ({len(corners)})", zorder=4)
        soft = [p for p in pts if p["soft_break"] == "1"]
        if soft:
            ax.scatter([float(p["x_mm"]) for p in soft], [float(p["y_mm"]) for p in soft], s=10,
                       facecolors="none", edgecolors="tab:blue", label=f"soft break ({len(soft)})",
                       zorder=2)
        ax.set_aspect("equal")
        ax.set_title(f"{row['dataset']}: {label(row, axes)}", fontsize=8)
        ax.set_xlabel("x (mm)")
        ax.set_ylabel("y (mm)")
        ax.legend(fontsize=6, loc="best")
    save(fig, out_dir, "hbp")


def plot_smoothing(out_dir, rows, axes):
    rows = [r for r in rows if os.path.exists(artifact(out_dir, r, "smoothed.csv"))]
    if not rows:
        return
    mu_key = "preprocess.smoothing.mu"
    solver_key = "preprocess.smoothing.method"
    solvers = sorted({r.get(solver_key, "") for r in rows})
    # The points: one solver (the exact one when swept), every mu.
    shown = "exact" if "exact" in solvers else solvers[0]
    first_rows = [r for r in rows if r.get(solver_key, "") == shown]
    fig, (ax, axd, axs) = plt.subplots(1, 3, figsize=(17, 5),
                                       gridspec_kw={"width_ratios": [3, 2, 2]})
    first = read_csv(artifact(out_dir, first_rows[0], "smoothed.csv"))
    # A window in the middle of the path, so that the noise is visible.
    lo, hi = int(0.3 * len(first)), max(int(0.7 * len(first)), int(0.3 * len(first)) + 3)
    win = first[lo:hi]
    ax.plot([float(p["x_mm"]) for p in win], [float(p["y_mm"]) for p in win], "k.-", lw=0.6,
            ms=4, label="original (noisy) points")
    for row in first_rows:
        pts = read_csv(artifact(out_dir, row, "smoothed.csv"))[lo:hi]
        ax.plot([float(p["sx_mm"]) for p in pts], [float(p["sy_mm"]) for p in pts], ".-", lw=0.9,
                ms=3, label=label(row, [k for k in axes if k != solver_key]))
    ax.set_title(f"{rows[0]['dataset']}: smoothed points ({shown} solver, middle of the path)",
                 fontsize=9)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    ax.legend(fontsize=7)
    if mu_key not in axes:
        save(fig, out_dir, "smoothing")
        return
    # Displacement and centroid spread per mu, per solver.
    for solver in solvers:
        sel = sorted([r for r in rows if r.get(solver_key, "") == solver],
                     key=lambda r: float(r[mu_key]))
        mus = [float(r[mu_key]) for r in sel]
        axd.plot(mus, [float(r["max_displacement_mm"]) for r in sel], "o-", ms=4,
                 label=f"max displacement, {solver or 'solver'}")
        axs.semilogy(mus, [max(float(r["max_constraint_violation"]), 1e-17) for r in sel], "s--",
                     ms=4, label=f"|spread / C - 1|, {solver or 'solver'}")
    axd.set_xlabel("mu")
    axd.set_ylabel("max displacement from the input (mm)")
    axd.legend(fontsize=7)
    # The solvers against the exact one: largest distance between their
    # smoothed points, per mu.
    if "exact" in solvers and len(solvers) > 1:
        exact = {float(r[mu_key]): read_csv(artifact(out_dir, r, "smoothed.csv"))
                 for r in rows if r.get(solver_key) == "exact"}
        for solver in solvers:
            if solver == "exact":
                continue
            pairs = []
            for r in rows:
                if r.get(solver_key) != solver or float(r[mu_key]) not in exact:
                    continue
                other = read_csv(artifact(out_dir, r, "smoothed.csv"))
                ref = exact[float(r[mu_key])]
                d = max(math.dist([float(a[k]) for k in ("sx_mm", "sy_mm", "sz_mm")],
                                  [float(b[k]) for k in ("sx_mm", "sy_mm", "sz_mm")])
                        for a, b in zip(other, ref))
                pairs.append((float(r[mu_key]), max(d, 1e-9)))  # the csv keeps 9 decimals
            pairs.sort()
            axs.semilogy([p[0] for p in pairs], [p[1] for p in pairs], "^-", ms=5,
                         label=f"max |x_{solver} - x_exact| (mm)")
    axs.set_xlabel("mu")
    axs.set_title("centroid spread constraint, and the solvers' agreement", fontsize=9)
    axs.legend(fontsize=7)
    save(fig, out_dir, "smoothing")


def xy(path):
    pts = read_csv(path)
    return [float(p["x_mm"]) for p in pts], [float(p["y_mm"]) for p in pts]


def plot_fit_overlay(out_dir, rows, axes):
    skipped = [r for r in rows if float(r.get("fitted_runs", "1")) == 0]
    rows = [r for r in rows if os.path.exists(artifact(out_dir, r, "output", "points.csv"))
            and r not in skipped][:MAX_FIT_PANELS]
    if not rows:
        return
    fig, axs = panels(len(rows), 4)
    for ax, row in zip(axs, rows):
        xi, yi = xy(artifact(out_dir, row, "input", "points.csv"))
        xo, yo = xy(artifact(out_dir, row, "output", "points.csv"))
        ax.plot(xi, yi, "k.", ms=3, label="input G01 points")
        ax.plot(xo, yo, "-", color="tab:red", lw=1.0, label="fitted B-spline")
        # Zoom on the middle fifth of the input so that noise and fit show.
        lo, hi = int(0.4 * len(xi)), max(int(0.6 * len(xi)), int(0.4 * len(xi)) + 2)
        pad = 0.05 * max(max(xi[lo:hi]) - min(xi[lo:hi]), max(yi[lo:hi]) - min(yi[lo:hi]), 1e-3)
        ax.set_xlim(min(xi[lo:hi]) - pad, max(xi[lo:hi]) + pad)
        ax.set_ylim(min(yi[lo:hi]) - pad, max(yi[lo:hi]) + pad)
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_title(f"{label(row, axes)}\n{row['control_points']} control points, "
                     f"max dev {float(row['max_deviation_mm']):.4g} mm, "
                     f"int|dk/ds| {float(row['integral_abs_dkds']):.3g}", fontsize=8)
        ax.set_xlabel("x (mm)")
        ax.set_ylabel("y (mm)")
        ax.legend(fontsize=7)
    if skipped:
        fig.suptitle("no cubic output (every subsection left as G01) for: " +
                     "; ".join(label(r, axes) for r in skipped), fontsize=8)
    save(fig, out_dir, "fit_overlay")


def plot_fit_curvature(out_dir, rows, axes):
    """Curvature along arc length of every fitted point, one panel per value
    of the axes other than smoothing (with and without it in one panel)."""
    rows = [r for r in rows if os.path.exists(artifact(out_dir, r, "output", "points.csv"))]
    if not rows:
        return
    split = "preprocess.smoothing.enabled"
    others = [k for k in axes if k != split]
    groups = {}
    for r in rows:
        groups.setdefault(tuple(r.get(k, "") for k in others), []).append(r)
    fig, axs = panels(min(len(groups), MAX_FIT_PANELS), 4)
    for ax, (key, sel) in zip(axs, list(groups.items())[:MAX_FIT_PANELS]):
        first = read_csv(artifact(out_dir, sel[0], "input", "points.csv"))
        ax.plot([float(p["s_mm"]) for p in first], [float(p["curvature_per_mm"]) for p in first],
                ".", c="0.6", ms=2, label="input G01")
        for r in sel:
            pts = read_csv(artifact(out_dir, r, "output", "points.csv"))
            tag = "smoothed" if r.get(split) == "true" else "not smoothed"
            ax.plot([float(p["s_mm"]) for p in pts], [float(p["curvature_per_mm"]) for p in pts],
                    "-", lw=1.0, label=f"{tag}: {r['control_points']} CP, "
                    f"int|dk/ds| {float(r['integral_abs_dkds']):.3g}")
        ax.set_title(", ".join(f"{k.split('.')[-1]}={v}" for k, v in zip(others, key)), fontsize=8)
        ax.set_xlabel("arc length s (mm)")
        ax.set_ylabel("curvature (1/mm)")
        ax.legend(fontsize=6)
    save(fig, out_dir, "fit_curvature")


def plot_curvature(out_dir, rows, axes, three_d=False):
    script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "plot_fit.py")
    os.makedirs(os.path.join(out_dir, "figures"), exist_ok=True)
    for row in rows[:MAX_PANELS]:
        before = artifact(out_dir, row, "input", "points.csv")
        after = artifact(out_dir, row, "output", "points.csv")
        if os.path.exists(before) and os.path.exists(after):
            stem = os.path.join(out_dir, "figures", f"curvature_{row['index']}")
            flags = (["--3d"] if three_d else []) + [f"--title={row['dataset']}: {label(row, axes)}"]
            subprocess.run([sys.executable, script] + flags + [before, after, stem], check=True)


def pareto(points):
    """Indices of points not dominated (both coordinates minimised)."""
    keep = []
    for i, (a, b) in enumerate(points):
        if not any((c <= a and d <= b) and (c < a or d < b) for c, d in points):
            keep.append(i)
    return keep


def plot_tradeoff(out_dir, rows, axes):
    rows = [r for r in rows if r.get("control_points") not in (None, "", "nan")]
    if not rows:
        return
    datasets = sorted({r["dataset"] for r in rows})
    metrics = [("integral_abs_dkds", "integral |dk/ds| ds (1/mm)"),
               ("cycle_time_out_s", "cycle time estimate (s)")]
    fig, axs = plt.subplots(len(datasets), 2, figsize=(12, 4.3 * len(datasets)), squeeze=False)
    for di, name in enumerate(datasets):
        sel = [r for r in rows if r["dataset"] == name]
        for mi, (metric, title) in enumerate(metrics):
            ax = axs[di][mi]
            pts = [(float(r["control_points"]), float(r[metric])) for r in sel]
            ax.scatter([p[0] for p in pts], [p[1] for p in pts], c="0.6", s=18, label="sweep point")
            front = sorted(pareto(pts), key=lambda i: pts[i][0])
            ax.plot([pts[i][0] for i in front], [pts[i][1] for i in front], "o-", c="tab:red",
                    ms=6, label=f"Pareto front ({len(front)})")
            for i in front:
                ax.annotate(label(sel[i], axes), pts[i], fontsize=6, xytext=(4, 4),
                            textcoords="offset points")
            ax.set_xlabel("control points")
            ax.set_ylabel(title)
            ax.set_title(name, fontsize=9)
            ax.legend(fontsize=7)
    save(fig, out_dir, "tradeoff")


def plot_pareto(out_dir, rows, axes, blocks="spline_dialect_blocks", figure="pareto",
                dialect="sinumerik BSPLINE"):
    """Output size against smoothness per data set: `blocks` (the program's
    motion blocks in one spline dialect) vs integral |dk/ds|, the front over
    the points whose two-sided band holds; the input's moves and integral
    |dk/ds| as dashed lines."""
    rows = [r for r in rows if r.get(blocks) not in (None, "", "nan")]
    if not rows:
        return
    datasets = sorted({r["dataset"] for r in rows})
    tol_key = "tolerance_mm" if "tolerance_mm" in axes else None
    tols = sorted({float(r[tol_key]) for r in rows}) if tol_key else [None]
    colors = {t: plt.cm.viridis(i / max(1, len(tols) - 1)) for i, t in enumerate(tols)}
    fig, axs = panels(len(datasets), 4)
    for ax, name in zip(axs, datasets):
        sel = [r for r in rows if r["dataset"] == name]
        ok = [r for r in sel if float(r["violations"]) == 0 and float(r["path_violations"]) == 0]
        for t in tols:
            group = [r for r in sel if tol_key is None or float(r[tol_key]) == t]
            inside = [r for r in group if r in ok]
            leaks = [r for r in group if r not in ok]
            tag = f"tol {t:g} mm" if t is not None else "sweep point"
            ax.scatter([float(r[blocks]) for r in inside],
                       [float(r["integral_abs_dkds"]) for r in inside], s=20, color=colors[t],
                       label=tag)
            if leaks:
                ax.scatter([float(r[blocks]) for r in leaks],
                           [float(r["integral_abs_dkds"]) for r in leaks], s=30, marker="x",
                           color=colors[t], label=f"{tag}: band violated ({len(leaks)})")
        pts = [(float(r[blocks]), float(r["integral_abs_dkds"])) for r in ok]
        front = sorted(pareto(pts), key=lambda i: pts[i][0])
        ax.plot([pts[i][0] for i in front], [pts[i][1] for i in front], "-", c="tab:red", lw=1,
                label=f"Pareto front ({len(front)})")
        for i in front:
            ax.annotate(label(ok[i], [k for k in axes if k != tol_key]), pts[i], fontsize=5,
                        xytext=(3, 3), textcoords="offset points")
        ax.axvline(float(sel[0]["input_moves"]), ls="--", c="0.5", lw=0.8, label="input G1 moves")
        ax.axhline(float(sel[0]["integral_abs_dkds_in"]), ls=":", c="0.5", lw=0.8,
                   label="input integral |dk/ds|")
        ax.set_xlabel(f"output blocks ({dialect})")
        ax.set_ylabel("integral |dk/ds| ds (1/mm)")
        ax.set_title(name, fontsize=8)
        ax.legend(fontsize=5)
    save(fig, out_dir, figure)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out_dir = sys.argv[1]
    with open(os.path.join(out_dir, "sweep.json")) as f:
        manifest = json.load(f)
    axes = manifest.get("axes", [])
    rows = [r for r in read_csv(os.path.join(out_dir, "table.csv")) if r["status"] == "ok"]
    for figure in manifest.get("figures", []):
        if figure == "hbp":
            plot_hbp(out_dir, rows, axes)
        elif figure == "smoothing":
            plot_smoothing(out_dir, rows, axes)
        elif figure == "fit_overlay":
            plot_fit_overlay(out_dir, rows, axes)
        elif figure == "fit_curvature":
            plot_fit_curvature(out_dir, rows, axes)
        elif figure == "curvature":
            plot_curvature(out_dir, rows, axes)
        elif figure == "curvature_3d":
            plot_curvature(out_dir, rows, axes, three_d=True)
        elif figure == "pareto":
            plot_pareto(out_dir, rows, axes)
            # The same points as sinumerik_poly prints them (one block a knot
            # span), in tables that have the column.
            plot_pareto(out_dir, rows, axes, "poly_dialect_blocks", "pareto_poly",
                        "sinumerik POLY")
        elif figure == "tradeoff":
            plot_tradeoff(out_dir, rows, axes)
        else:
            sys.exit(f"plot_sweep.py: unknown figure '{figure}'")


if __name__ == "__main__":
    main()
