// Throughput of the evaluation: finite differences + features on G01
// polylines, analytic sampling of B-splines, and the cycle-time scan.

#include <benchmark/benchmark.h>

#include "evaluation/cycle_time.h"
#include "evaluation/path_evaluation.h"
#include "geometry/test_bspline_curves.h"
#include "geometry/test_curves.h"

namespace tpfit {
namespace {

ToolPath NoisyHelixPath(int points) {
  ToolPath path;
  G1Run run;
  run.points_mm = AddGaussianNoise(Helix(20, 2, 40, points).points, 0.001, /*seed=*/1);
  run.feed_mm_per_min.assign(run.points_mm.size() - 1, 2000.0);
  path.runs.push_back(run);
  return path;
}

void BM_EvaluatePolyline(benchmark::State& state) {
  const ToolPath path = NoisyHelixPath(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    benchmark::DoNotOptimize(EvaluateToolPath(path, EvaluationOptions(), MachineLimits()));
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_EvaluatePolyline)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

void BM_EvaluateSpline(benchmark::State& state) {
  const std::vector<SplinePiece> pieces = {{SineWaveCurve(static_cast<int>(state.range(0)), 2.0), 2000.0, 0}};
  for (auto _ : state) {
    benchmark::DoNotOptimize(EvaluateSplinePath(pieces, EvaluationOptions(), MachineLimits()));
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_EvaluateSpline)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);

void BM_PolylineCycleTime(benchmark::State& state) {
  const ToolPath path = NoisyHelixPath(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        EstimatePolylineCycleTime(path.runs[0].points_mm, path.runs[0].feed_mm_per_min, MachineLimits()));
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_PolylineCycleTime)->Arg(100000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace tpfit

BENCHMARK_MAIN();
