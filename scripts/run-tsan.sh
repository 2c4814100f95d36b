#!/usr/bin/env bash
# ThreadSanitizer run of the parallel code (issue 8): builds the tsan preset
# (build/tsan, gcc -fsanitize=thread, without OpenCASCADE), runs the base,
# pipeline and evaluation tests, the determinism test and `tpfit fit` with two
# threads on a corpus raster (windowed and with --out), and fails on any
# TSan report. Takes about 15 minutes on 2 cores, most of it the build.
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS=${TPFIT_JOBS:-$(nproc)}
BUILD=build/tsan
cmake --preset tsan >/dev/null
cmake --build "$BUILD" -j "$JOBS" --target tpfit_cli tpfit_base_tests tpfit_pipeline_tests \
  tpfit_evaluation_tests tpfit_reliability_tests
export TSAN_OPTIONS="halt_on_error=0 report_signal_unsafe=0 exitcode=66"
LOG=$(mktemp -d)
status=0
run() {
  local name=$1
  shift
  if "$@" >"$LOG/$name.log" 2>&1 && ! grep -q "WARNING: ThreadSanitizer" "$LOG/$name.log"; then
    echo "tsan: $name: clean"
  else
    echo "tsan: $name: FAILED (log $LOG/$name.log)"
    status=1
  fi
}
run base "$BUILD/tests/tpfit_base_tests"
run pipeline "$BUILD/tests/tpfit_pipeline_tests"
run evaluation "$BUILD/tests/tpfit_evaluation_tests"
run determinism "$BUILD/tests/tpfit_reliability_tests" --gtest_filter='*Determinis*:*Thread*'
SAMPLE=data/gcode/camotics_tiger_relief_raster.nc
run fit_windowed "$BUILD/apps/tpfit" fit "$SAMPLE" --tolerance 0.01 -o "$LOG/w.nc" --threads 2
run fit_report "$BUILD/apps/tpfit" fit "$SAMPLE" --tolerance 0.01 -o "$LOG/r.nc" --out "$LOG/out" \
  --threads 2 --figures=false
if ! cmp -s "$LOG/w.nc" "$LOG/r.nc"; then
  echo "tsan: windowed and --out outputs differ"
  status=1
fi
exit $status
