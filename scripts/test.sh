#!/usr/bin/env bash
# README quick-start command 2: install what is missing, build (Release) and
# run the whole GoogleTest suite through CTest; then build the input-facing
# layers' tests again under ASan+UBSan (the "asan" preset) and run them, less
# the slow corpus-wide tests (TPFIT_SANITIZE=0 skips this second stage).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
BUILD_DIR=${TPFIT_BUILD_DIR:-build/release}
JOBS=${TPFIT_JOBS:-$(nproc)}
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release
cmake --build "$BUILD_DIR" -j "$JOBS"
ctest --test-dir "$BUILD_DIR" -j "$JOBS" --output-on-failure

if [[ "${TPFIT_SANITIZE:-1}" != 0 ]]; then
  ASAN_DIR=${TPFIT_ASAN_BUILD_DIR:-build/asan}
  # The sanitized stage, sized for CI's budget on 2 cores: the layers that
  # take untrusted input and do the exact geometry (base, io incl. dialects,
  # geometry, evaluation with the tolerance check), which build without the
  # Ceres/OCC code. The Ceres pipeline runs under ASan+UBSan in the fuzz_fit
  # target instead (see README, Reliability); OCC and benchmarks are left to
  # the Release stage.
  cmake --preset asan -B "$ASAN_DIR" -DTPFIT_WITH_OCC=OFF > /dev/null
  cmake --build "$ASAN_DIR" -j "$JOBS" --target tpfit_base_tests tpfit_io_tests \
    tpfit_geometry_tests tpfit_evaluation_tests
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  # Corpus-wide tests (every data/gcode file, the rs274 oracle) take minutes
  # under the sanitizers; the Release stage runs them.
  # Only the targets above are built: skip the others' placeholders.
  ctest --test-dir "$ASAN_DIR" -j "$JOBS" --output-on-failure -E 'NOT_BUILT|Rs274|Oracle|NothingLost'
fi
