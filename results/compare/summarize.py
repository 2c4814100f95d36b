#!/usr/bin/env python3
"""Prints the index table of results/compare: per file and tolerance, the
Ceres pipeline against the best OCC method (fewest control points among the
OCC rows that produced cubic pieces), with both band directions and the
subsections each direction rejected per method. usage: summarize.py [DIR]"""
import csv
import glob
import os
import sys

d = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
print("| file | tol mm | slice | ceres CP | best OCC (CP) | ceres / OCC integral abs(dk/ds) | "
      "ceres / OCC max k | ceres / OCC fit s | ceres / OCC G1 subsections | "
      "curve->polyline max mm, ceres / OCC | rejected a/b per method | "
      "violations a/b (all rows) |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|")
for path in sorted(glob.glob(os.path.join(d, "*.csv"))):
    rows = list(csv.DictReader(open(path)))
    by = {r["method"]: r for r in rows}
    if "ceres" not in by:
        continue
    c = by["ceres"]
    occ = [r for r in rows if r["method"] != "ceres" and int(r["cubic_subsections"]) > 0]
    best = min(occ, key=lambda r: int(r["control_points"])) if occ else None
    name, tol = os.path.basename(path)[:-4].rsplit("_", 1)
    md = open(path[:-4] + ".md").read()
    sliced = "first runs" if "SLICE" in md else "whole"
    viol = " ".join(r["violations"] + "/" + r.get("path_violations", "?") for r in rows)
    rejected = " ".join(f"{r['method']} {r.get('rejected_points', '?')}/{r.get('rejected_path', '?')}"
                        for r in rows)
    if best is None:
        print(f"| {name} | {tol} | {sliced} | {c['control_points']} | none | | | | | | "
              f"{rejected} | {viol} |")
        continue
    print(f"| {name} | {tol} | {sliced} | {c['control_points']} | {best['method']} "
          f"({best['control_points']}) | {float(c['integral_abs_dkds_per_mm']):.4g} / "
          f"{float(best['integral_abs_dkds_per_mm']):.4g} | {float(c['max_curvature_per_mm']):.4g} / "
          f"{float(best['max_curvature_per_mm']):.4g} | {float(c['fit_time_s_median']):.3g} / "
          f"{float(best['fit_time_s_median']):.3g} | {c['polyline_subsections']} / "
          f"{best['polyline_subsections']} of {c['subsections']} | "
          f"{float(c['path_max_deviation_mm']):.3g} / {float(best['path_max_deviation_mm']):.3g} | "
          f"{rejected} | {viol} |")
