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
"$BUILD_DIR/apps/tpfit" fit "$SAMPLE" --tolerance 0.01 -o "$OUT/fitted.nc" --out "$OUT"
echo "quickstart: outputs in $OUT/"
