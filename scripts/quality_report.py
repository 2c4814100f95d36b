#!/usr/bin/env python3
"""Quality table of `tpfit fit` per file, tolerance and method (issue: a fitted
path better than its input). For each FILE it reads the CAM chordal tolerance
eps back with `tpfit fit --estimate_tolerance`, fits at 0.01 mm and at
max(0.01, 2 eps) with every method, in the sinumerik dialect (one block per
control point: the blocks a controller must process), and reads fit.json:
spline share of subsections, input G1 moves per output motion block, C2
breaks, max curvature and cycle-time estimate of input and output (the same
evaluation on both sides), control points and fit time.

usage: quality_report.py TPFIT_BINARY OUT_DIR FILE...
Writes OUT_DIR/quality.md and OUT_DIR/quality.csv. Standard library only."""
import csv, json, os, re, subprocess, sys, time

METHODS = ["paper", "span"]


def estimate_eps(binary, path):
    out = subprocess.run([binary, "fit", path, "--estimate_tolerance"], capture_output=True,
                         text=True, check=True).stdout
    m = re.search(r"estimated CAM tolerance ([0-9.eE+-]+) mm", out)
    return float(m.group(1)) if m else 0.0


def motion_blocks(path):
    """Lines of the written program that command motion (not comments)."""
    n = 0
    with open(path, errors="replace") as f:
        for line in f:
            code = re.sub(r"\(.*?\)|;.*", "", line).strip().upper()
            if re.search(r"[XYZ]\s*[-+.0-9]", code) or code.startswith("BSPLINE"):
                n += 1
    return n


def fit(binary, path, tol, method, work):
    os.makedirs(work, exist_ok=True)
    out_nc = os.path.join(work, "fitted.nc")
    t0 = time.time()
    r = subprocess.run([binary, "fit", path, "--tolerance", "%.6g" % tol, "-o", out_nc,
                        "--dialect", "sinumerik", "--out", work, "--figures=false",
                        "--set", "method=" + method], capture_output=True, text=True)
    wall = time.time() - t0
    if r.returncode != 0:
        return {"error": r.stderr.strip().splitlines()[-1] if r.stderr else "rc %d" % r.returncode}
    d = json.load(open(os.path.join(work, "fit.json")))
    t = d["totals"]
    ein = d["input_evaluation"]["total"]
    eout = d["output_evaluation"]["total"]
    blocks = motion_blocks(out_nc)
    subs = max(1, t["subsections"])
    c2 = lambda e: e.get("num_c2_discontinuities", 0) + e.get("num_knot_c2_breaks", 0)
    return {
        "spline_share": (subs - t["polyline_subsections"]) / subs,
        "moves_per_block": d["input_g1_moves"] / max(1, blocks),
        "output_blocks": blocks,
        "control_points": t["control_points"],
        "c2_in": c2(ein), "c2_out": c2(eout),
        "kmax_in": ein["max_curvature_per_mm"], "kmax_out": eout["max_curvature_per_mm"],
        "cycle_in": ein["cycle_time_s"], "cycle_out": eout["cycle_time_s"],
        "path_max_mm": d["certificate"]["path_max_deviation_mm"],
        "points_max_mm": d["certificate"]["max_deviation_mm"],
        "violations": d["certificate"]["violations"] + d["certificate"]["path_violations"],
        "wall_s": wall,
    }


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    binary, out_dir, files = sys.argv[1], sys.argv[2], sys.argv[3:]
    os.makedirs(out_dir, exist_ok=True)
    rows = []
    for path in files:
        name = os.path.splitext(os.path.basename(path))[0]
        eps = estimate_eps(binary, path)
        for label, tol in (("0.01", 0.01), ("2eps", max(0.01, 2 * eps))):
            for method in METHODS:
                work = os.path.join(out_dir, "work", "%s_%s_%s" % (name, label, method))
                r = fit(binary, path, tol, method, work)
                r.update({"file": name, "eps_mm": eps, "tol_label": label, "tol_mm": tol,
                          "method": method})
                rows.append(r)
                print(name, label, method, r.get("error", ""), file=sys.stderr)
    keys = ["file", "eps_mm", "tol_label", "tol_mm", "method", "spline_share", "moves_per_block",
            "output_blocks", "control_points", "c2_in", "c2_out", "kmax_in", "kmax_out",
            "cycle_in", "cycle_out", "points_max_mm", "path_max_mm", "violations", "wall_s",
            "error"]
    with open(os.path.join(out_dir, "quality.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        for r in rows:
            w.writerow({k: r.get(k, "") for k in keys})
    g = lambda v, p=3: ("%.*g" % (p, v)) if isinstance(v, float) else str(v)
    with open(os.path.join(out_dir, "quality.md"), "w") as f:
        f.write("# tpfit fit quality, sinumerik dialect\n\n")
        f.write("Made by `scripts/quality-report.sh`. eps: the CAM chordal tolerance read back "
                "by `tpfit fit --estimate_tolerance`; 2eps rows use max(0.01, 2 eps). C2 breaks "
                "count the C2 rule's flags plus knot jumps, the same detector on both sides.\n\n")
        f.write("| file | tol (mm) | method | spline share | moves/block | C2 breaks in -> out "
                "| max k in -> out (1/mm) | cycle in -> out (s) | CP | band max a / b (mm) | "
                "fit wall (s) |\n|---|---|---|---|---|---|---|---|---|---|---|\n")
        for r in rows:
            if "error" in r:
                f.write("| %s | %s | %s | error: %s |\n" % (r["file"], g(r["tol_mm"]), r["method"],
                                                          r["error"]))
                continue
            f.write("| %s | %s | %s | %.0f %% | %.2f | %d -> %d | %s -> %s | %s -> %s | %d | "
                    "%s / %s | %.1f |\n" % (
                        r["file"], g(r["tol_mm"]), r["method"], 100 * r["spline_share"],
                        r["moves_per_block"], r["c2_in"], r["c2_out"], g(r["kmax_in"]),
                        g(r["kmax_out"]), g(r["cycle_in"], 5), g(r["cycle_out"], 5),
                        r["control_points"], g(r["points_max_mm"]), g(r["path_max_mm"]),
                        r["wall_s"]))


if __name__ == "__main__":
    main()
