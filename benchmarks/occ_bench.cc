// Wall time per fit of each OpenCASCADE baseline (through the CurveFitter
// interface, so the guard's deviation estimate is included) on a noisy
// circle arc at 0.01 mm, for 30, 100 and 300 points. Items/s are data points
// per second; "poles" is the control-point count of the last fit, "usable"
// whether it produced a curve. The 300-point occ-bsc run is capped at a few
// iterations: AppDef_BSplineCompute's cost grows steeply with point count.
// BM_OccFitWavy repeats this on a noise-free wavy space curve where the fit
// is tolerance-limited (many knots), which is where that growth shows.

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "solvers/occ/occ_fitter_factory.h"

namespace tpfit {
namespace {

constexpr double kRadiusMm = 10.0;
constexpr double kSweepRad = M_PI;  // a half circle
constexpr double kNoiseMm = 0.003;  // uniform per coordinate
constexpr double kToleranceMm = 0.01;
constexpr unsigned kSeed = 20261214;  // std::mt19937

std::vector<Eigen::Vector3d> NoisyArc(int count) {
  std::mt19937 rng(kSeed);
  std::uniform_real_distribution<double> noise(-kNoiseMm, kNoiseMm);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < count; ++i) {
    const double a = kSweepRad * i / (count - 1);
    points.emplace_back(kRadiusMm * std::cos(a) + noise(rng), kRadiusMm * std::sin(a) + noise(rng),
                        noise(rng));
  }
  return points;
}

// (x, 2 sin x, 0.5 cos 0.7x) for x evenly spaced over [0, 30] mm.
std::vector<Eigen::Vector3d> WavyCurve(int count) {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < count; ++i) {
    const double x = 30.0 * i / (count - 1);
    points.emplace_back(x, 2.0 * std::sin(x), 0.5 * std::cos(0.7 * x));
  }
  return points;
}

void RunFits(benchmark::State& state, const std::string& name,
             const std::vector<Eigen::Vector3d>& points) {
  const std::unique_ptr<CurveFitter> fitter = MakeOccFitter(name);
  FitRequest request;
  request.points = points;
  request.tolerance_mm = kToleranceMm;
  FitResult result;
  for (auto _ : state) {
    result = fitter->Fit(request);
    benchmark::DoNotOptimize(result.curve.control_points.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.counters["poles"] = result.usable ? result.curve.NumControlPoints() : 0;
  state.counters["usable"] = result.usable ? 1 : 0;
  if (!result.message.empty()) state.SetLabel(result.message);
}

void BM_OccFit(benchmark::State& state, const std::string& name) {
  RunFits(state, name, NoisyArc(static_cast<int>(state.range(0))));
}

void BM_OccFitWavy(benchmark::State& state, const std::string& name) {
  RunFits(state, name, WavyCurve(static_cast<int>(state.range(0))));
}

BENCHMARK_CAPTURE(BM_OccFit, bsc, std::string("occ-bsc"))
    ->Arg(30)->Arg(100)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_OccFit, bsc_300, std::string("occ-bsc"))
    ->Arg(300)->Iterations(3)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_OccFit, p2b, std::string("occ-p2b"))
    ->Arg(30)->Arg(100)->Arg(300)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_OccFit, var, std::string("occ-var"))
    ->Arg(30)->Arg(100)->Arg(300)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_OccFitWavy, bsc, std::string("occ-bsc"))
    ->Arg(30)->Arg(100)->Iterations(5)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_OccFitWavy, bsc_300, std::string("occ-bsc"))
    ->Arg(300)->Iterations(2)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_OccFitWavy, p2b, std::string("occ-p2b"))
    ->Arg(30)->Arg(100)->Arg(300)->Iterations(3)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_OccFitWavy, var, std::string("occ-var"))
    ->Arg(30)->Arg(100)->Arg(300)->Iterations(3)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace tpfit

BENCHMARK_MAIN();
