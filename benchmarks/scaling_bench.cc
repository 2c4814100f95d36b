// Cost per point against input size: the end-to-end job (read from text in
// memory + fit + output + certificate + atomic write to /tmp) on generated
// raster programs of 10^3 .. 10^6 G1 moves (benchmarks/raster_gcode.h,
// generator "raster-sines v1"), at 0.01 mm with all cores. A linear
// pipeline shows flat "us/pt" and "cpu_us/pt". The generated text is built
// before the timed loop and never written to the repository.

#include <benchmark/benchmark.h>
#include <glog/logging.h>

#include "benchmarks/end_to_end.h"
#include "benchmarks/raster_gcode.h"

namespace tpfit {
namespace {

constexpr double kToleranceMm = 0.01;

void BM_ScalingEndToEnd(benchmark::State& state) {
  bench::RasterSpec spec;
  spec.moves = static_cast<std::size_t>(state.range(0));
  const std::string text = bench::RasterGcode(spec);
  const double cpu0 = bench::ProcessCpuSeconds();
  bench::EndToEndStats stats;
  for (auto _ : state) {
    Program program;
    const Status s = ReadProgramText(text, "raster-sines", &program);
    CHECK(s.ok()) << s.message();
    stats = bench::FitAndWrite(program, kToleranceMm, 0, 0, "/tmp/tpfit_bench_scaling.nc");
  }
  const double cpu = (bench::ProcessCpuSeconds() - cpu0) / state.iterations();
  const double points = static_cast<double>(stats.g1_points);
  state.counters["points"] = points;
  state.counters["pts/s"] =
      benchmark::Counter(points * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["us/pt"] = benchmark::Counter(
      points * state.iterations() * 1e-6, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["cpu_s"] = cpu;
  state.counters["cpu_us/pt"] = 1e6 * cpu / points;
  state.counters["violations"] = static_cast<double>(stats.violations);
  state.counters["max_dev_mm"] = stats.max_deviation_mm;
}
BENCHMARK(BM_ScalingEndToEnd)
    ->RangeMultiplier(10)
    ->Range(1000, 1000000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1)
    // The first run of a process also pays one-time costs (first-touch page
    // faults, lazy library set-up: 44 against 25 CPU us/pt at 10^3 moves);
    // the median of three keeps them out of the per-point cost.
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);

}  // namespace
}  // namespace tpfit

BENCHMARK_MAIN();
