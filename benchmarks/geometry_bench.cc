// Throughput of the exact point-curve distance on a 100-span cubic:
// ProjectPointOnCurve (one query per call, including the per-call setup) and
// DistancesToCurve (ordered points near the curve, as after a fit).
// Items/s in the output are points per second.

#include <benchmark/benchmark.h>

#include <random>

#include "geometry/arc_length.h"
#include "geometry/point_curve_distance.h"
#include "geometry/test_bspline_curves.h"
#include "geometry/test_curves.h"

namespace tpfit {
namespace {

constexpr int kSpans = 100;
constexpr double kSpanLengthMm = 2.0;
constexpr std::uint64_t kSeed = 2024;  // std::mt19937_64 via AddGaussianNoise
constexpr double kNoiseMm = 0.01;

// Ordered points: the curve sampled at `count` equal parameter steps plus
// Gaussian noise (seed kSeed).
std::vector<Eigen::Vector3d> OrderedPoints(const BSplineCurve& curve, int count) {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < count; ++i) {
    points.push_back(
        curve.Evaluate(curve.StartParameter() +
                       (curve.EndParameter() - curve.StartParameter()) * i / (count - 1.0)));
  }
  return AddGaussianNoise(points, kNoiseMm, kSeed);
}

void BM_ProjectPointOnCurve(benchmark::State& state) {
  const BSplineCurve curve = SineWaveCurve(kSpans, kSpanLengthMm);
  const std::vector<Eigen::Vector3d> points = OrderedPoints(curve, 1000);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(ProjectPointOnCurve(curve, points[i]));
    i = (i + 1) % points.size();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ProjectPointOnCurve);

void BM_CurveDistanceQueryProject(benchmark::State& state) {
  const BSplineCurve curve = SineWaveCurve(kSpans, kSpanLengthMm);
  const CurveDistanceQuery query(curve);
  const std::vector<Eigen::Vector3d> points = OrderedPoints(curve, 1000);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(query.Project(points[i]));
    i = (i + 1) % points.size();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_CurveDistanceQueryProject);

void BM_DistancesToCurve(benchmark::State& state) {
  const BSplineCurve curve = SineWaveCurve(kSpans, kSpanLengthMm);
  const std::vector<Eigen::Vector3d> points = OrderedPoints(curve, state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(DistancesToCurve(curve, points));
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_DistancesToCurve)->Arg(1000)->Arg(100000);

void BM_ArcLength(benchmark::State& state) {
  const BSplineCurve curve = SineWaveCurve(kSpans, kSpanLengthMm);
  for (auto _ : state) {
    benchmark::DoNotOptimize(ArcLength(curve, curve.StartParameter(), curve.EndParameter()));
  }
  state.SetItemsProcessed(state.iterations() * kSpans);  // spans per second
}
BENCHMARK(BM_ArcLength);

}  // namespace
}  // namespace tpfit

BENCHMARK_MAIN();
