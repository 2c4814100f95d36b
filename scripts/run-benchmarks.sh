#!/usr/bin/env bash
# README "Performance": builds Release and runs the performance benchmarks,
# writing results/perf/: <bench>.json (Google Benchmark JSON), <bench>.txt
# (console table), memory.jsonl (peak resident memory per configuration),
# machine.txt (nproc, lscpu). Environment:
#   TPFIT_BUILD_DIR  build directory (default build/release)
#   TPFIT_JOBS       build jobs (default nproc)
#   TPFIT_BENCH      benchmarks to run (default "pipeline fit scaling memory figures")
#   TPFIT_BENCH_FILTER  --benchmark_filter regex for pipeline/scaling (default all)
#   TPFIT_MEMORY_MOVES  generated moves for the memory runs (default 1000000)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${TPFIT_BUILD_DIR:-build/release}
JOBS=${TPFIT_JOBS:-$(nproc)}
BENCHES=${TPFIT_BENCH:-pipeline fit scaling memory figures}
FILTER=${TPFIT_BENCH_FILTER:-.}
MEMORY_MOVES=${TPFIT_MEMORY_MOVES:-1000000}
OUT=results/perf
mkdir -p "$OUT"
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release >/dev/null
targets=()
for b in $BENCHES; do targets+=(--target "bench_$b"); done
cmake --build "$BUILD_DIR" -j "$JOBS" "${targets[@]}"
{ date -u; echo "nproc: $(nproc)"; lscpu | head -15; uptime; } >"$OUT/machine.txt"
for b in $BENCHES; do
  if [ "$b" = memory ]; then
    : >"$OUT/memory.jsonl"
    for args in "--file=gsender_mb31_relief_raster.nc" \
                "--file=gsender_mb31_relief_raster.nc --window_points=20000" \
                "--generate=$MEMORY_MOVES" \
                "--generate=$MEMORY_MOVES --window_points=50000"; do
      # shellcheck disable=SC2086
      "$BUILD_DIR/benchmarks/bench_memory" $args | tee -a "$OUT/memory.jsonl"
    done
    continue
  fi
  "$BUILD_DIR/benchmarks/bench_$b" --benchmark_filter="$FILTER" \
    --benchmark_out="$OUT/$b.json" --benchmark_out_format=json \
    --benchmark_counters_tabular=true | tee "$OUT/$b.txt"
done
echo "run-benchmarks: results in $OUT/"
