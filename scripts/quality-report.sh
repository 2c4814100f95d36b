#!/usr/bin/env bash
# The fit-quality table (linked from the README's quick start): every method on the raster and
# surface files of data/gcode and a generated butterfly, at 0.01 mm and at
# twice each file's own CAM chordal tolerance, sinumerik dialect; writes
# results/quality/quality.{md,csv}. Builds the Release binary first.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
BUILD_DIR=${TPFIT_BUILD_DIR:-build/release}
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build "$BUILD_DIR" -j "$(nproc)" --target tpfit_cli
PY=/usr/bin/python3
[ -x "$PY" ] || PY=$(command -v python3)
D=data/gcode
"$PY" scripts/quality_report.py "$BUILD_DIR/apps/tpfit" results/quality \
  $D/linuxcnc_lhchips_ballnose_finish.ngc $D/gsender_insole_surface_finish.gcode \
  $D/camotics_flower_mold_raster_inch.nc $D/camotics_cameo_relief_raster.nc \
  $D/linuxcnc_stellabee_raster_finish_inch.ngc $D/camotics_tiger_relief_raster.nc \
  $D/gsender_mb31_relief_raster.nc butterfly butterfly@10.25
rm -rf results/quality/work
echo "wrote results/quality/quality.md"
