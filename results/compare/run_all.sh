#!/bin/sh
# Makes the committed tables: results/compare/<file>_<tol>.{md,csv}.
# usage (from the repository root):
#   results/compare/run_all.sh TPFIT_BINARY [REPEATS] [MAX_RUNS] [FILES...]
# MAX_RUNS > 0 compares only the first MAX_RUNS G1 runs of each file (the
# table header says so). Work folders (evaluations) go to $TMPDIR/tpfit_compare.
set -e
bin=$1; repeats=${2:-3}; max_runs=${3:-0}; shift 3 || true
here=results/compare
files=${*:-$(ls data/gcode/*.nc data/gcode/*.ngc data/gcode/*.gcode)}
work=${TMPDIR:-/tmp}/tpfit_compare
for f in $files; do
  name=$(basename "$f"); name=${name%.*}
  for tol in 0.01 0.001; do
    out=$work/${name}_$tol
    "$bin" compare "$f" --tolerance $tol --methods ceres,occ-bsc,occ-var,occ-p2b \
      --repeats "$repeats" --max_runs "$max_runs" --threads 2 --figures=false --out "$out"
    cp "$out/comparison.md" "$here/${name}_$tol.md"
    cp "$out/comparison.csv" "$here/${name}_$tol.csv"
  done
done
