// Preprocessing throughput (points/s) on the largest corpus file's G1 runs
// (data/gcode/gsender_mb31_relief_raster.nc): the whole of PreprocessRun per
// smoothing method, and its stages alone (HBP identification, subsection
// division, smoothing of the subsections).

#include <benchmark/benchmark.h>
#include <glog/logging.h>

#include "io/gcode_reader.h"
#include "pipeline/preprocess.h"
#include "solvers/smoothing_problem.h"

namespace tpfit {
namespace {

const ToolPath& Corpus() {
  static const ToolPath path = [] {
    Program program;
    const Status s = ReadProgramFile(
        std::string(TPFIT_DATA_DIR) + "/gcode/gsender_mb31_relief_raster.nc", &program);
    CHECK(s.ok()) << s.message();
    return program.toolpath;
  }();
  return path;
}

void SetPoints(benchmark::State& state, std::size_t points_per_iteration) {
  state.counters["points/s"] = benchmark::Counter(
      static_cast<double>(points_per_iteration) * state.iterations(), benchmark::Counter::kIsRate);
}

void BM_PreprocessAll(benchmark::State& state) {
  PreprocessOptions o;
  o.smoothing.method = static_cast<SmoothingMethod>(state.range(0));
  o.smoothing.enabled = state.range(1) != 0;
  const ToolPath& path = Corpus();
  for (auto _ : state) {
    for (const G1Run& run : path.runs) benchmark::DoNotOptimize(PreprocessRun(run, o));
  }
  SetPoints(state, path.TotalG1Moves() + path.runs.size());
  state.SetLabel(std::string(o.smoothing.enabled ? SmoothingMethodName(o.smoothing.method)
                                                 : "no smoothing"));
}
BENCHMARK(BM_PreprocessAll)
    ->Args({static_cast<int>(SmoothingMethod::kExact), 1})
    ->Args({static_cast<int>(SmoothingMethod::kAugmentedLagrangian), 1})
    ->Args({static_cast<int>(SmoothingMethod::kExact), 0})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

void BM_HardBreaks(benchmark::State& state) {
  const ToolPath& path = Corpus();
  const HbpOptions o;
  for (auto _ : state) {
    for (const G1Run& run : path.runs) {
      benchmark::DoNotOptimize(IdentifyHardBreaks(run.points_mm, run.feed_mm_per_min, o));
    }
  }
  SetPoints(state, path.TotalG1Moves() + path.runs.size());
}
BENCHMARK(BM_HardBreaks)->Unit(benchmark::kMillisecond);

struct Prepared {
  std::vector<std::vector<std::size_t>> hbps;
  std::vector<std::vector<double>> compound;
  std::vector<std::vector<Eigen::Vector3d>> subsections;  // point sets to smooth
  std::size_t points = 0;
};

const Prepared& Prepare() {
  static const Prepared p = [] {
    Prepared out;
    PreprocessOptions o;
    o.smoothing.enabled = false;
    for (const G1Run& run : Corpus().runs) {
      const PreprocessedRun pre = PreprocessRun(run, o);
      out.hbps.push_back(pre.hbp.hbp_positions);
      out.compound.push_back(pre.hbp.compound);
      out.points += pre.stats.num_original_points;
      for (const auto& s : pre.smoothed) out.subsections.push_back(s);
    }
    return out;
  }();
  return p;
}

void BM_Subsections(benchmark::State& state) {
  const Prepared& p = Prepare();
  const SubsectionOptions o;
  for (auto _ : state) {
    for (std::size_t r = 0; r < p.hbps.size(); ++r) {
      if (p.compound[r].size() >= 2) {
        benchmark::DoNotOptimize(DivideIntoSubsections(p.hbps[r], p.compound[r], o));
      }
    }
  }
  SetPoints(state, p.points);
}
BENCHMARK(BM_Subsections)->Unit(benchmark::kMillisecond);

void BM_Smoothing(benchmark::State& state) {
  const Prepared& p = Prepare();
  SmoothingOptions o;
  o.method = static_cast<SmoothingMethod>(state.range(0));
  // Ceres methods: a prefix of the subsections (they are ~1000x slower).
  const std::size_t count = o.method == SmoothingMethod::kExact
                                ? p.subsections.size()
                                : std::min<std::size_t>(200, p.subsections.size());
  std::size_t points = 0;
  for (std::size_t s = 0; s < count; ++s) points += p.subsections[s].size();
  for (auto _ : state) {
    for (std::size_t s = 0; s < count; ++s) {
      benchmark::DoNotOptimize(SmoothPoints(p.subsections[s], o));
    }
  }
  SetPoints(state, points);
  state.SetLabel(std::string(SmoothingMethodName(o.method)) + ", " + std::to_string(count) +
                 " subsections");
}
BENCHMARK(BM_Smoothing)
    ->Arg(static_cast<int>(SmoothingMethod::kExact))
    ->Arg(static_cast<int>(SmoothingMethod::kAugmentedLagrangian))
    ->Arg(static_cast<int>(SmoothingMethod::kPenalty))
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace tpfit

BENCHMARK_MAIN();
