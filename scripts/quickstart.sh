#!/usr/bin/env bash
# README quick-start command 1: install what is missing, build (Release) and
# run the main job, `tpfit fit`, on a bundled real G-code sample. Outputs go
# under results/quickstart/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
BUILD_DIR=${TPFIT_BUILD_DIR:-build/release}
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release
cmake --build "$BUILD_DIR" -j "$(nproc)" --target tpfit_cli
SAMPLE=data/gcode/gsender_sheeptile_fusion360_pocket_parallel.nc
OUT=results/quickstart
mkdir -p "$OUT"
# 0.06 mm: about twice this file's own CAM chordal tolerance (0.0297 mm,
# `tpfit fit "$SAMPLE" --estimate_tolerance`). The band is two-sided, so the
# chords already use up to that much of it; below it the fit has no room to
# smooth and most pieces stay G1 (README, Quick start).
TOLERANCE_MM=0.06
"$BUILD_DIR/apps/tpfit" fit "$SAMPLE" --tolerance "$TOLERANCE_MM" -o "$OUT/fitted.nc" --out "$OUT"
echo "quickstart: outputs in $OUT/"
