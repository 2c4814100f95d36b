// Throughput of the exact point-curve distance on a 100-span cubic:
// ProjectPointOnCurve (one query per call, including the per-call setup) and
// DistancesToCurve (ordered points near the curve, as after a fit).
// Items/s in the output are points per second.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <random>

#include "geometry/arc_length.h"
#include "geometry/bspline_kernel.h"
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

// Position, first and second derivative of the cubic at one parameter (the
// call re-projection and Newton make): the four basis functions' derivatives
// from the Cox-de Boor table, summed over the control points (arg 0), against
// de Boor per derivative order (arg 1, what BSplineCurve::EvaluateDerivatives
// does: it measured 2.5x faster here, so it stays).
void BM_EvaluateDerivatives(benchmark::State& state) {
  const BSplineCurve curve = SineWaveCurve(kSpans, kSpanLengthMm);
  constexpr int kStations = 4096;
  std::vector<double> u(kStations);
  for (int i = 0; i < kStations; ++i) u[i] = (i + 0.5) / kStations * curve.EndParameter();
  Eigen::Vector3d d[3];
  std::size_t i = 0;
  for (auto _ : state) {
    const double t = u[i++ % kStations];
    const int span = FindSpan(curve.knots, 3, t);
    if (state.range(0) == 0) {
      double ders[3 * 4];
      BasisFunctionDerivatives(curve.knots, 3, span, t, 2, ders);
      for (int k = 0; k <= 2; ++k) {
        d[k].setZero();
        for (int j = 0; j < 4; ++j) d[k] += ders[4 * k + j] * curve.control_points[span - 3 + j];
      }
    } else {
      EvaluateSpanDerivatives<double, Eigen::Vector3d>(curve.knots.data(), 3, span, t,
                                                       &curve.control_points[span - 3], 2, d);
    }
    benchmark::DoNotOptimize(d[2]);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_EvaluateDerivatives)->ArgName("de_boor")->Arg(0)->Arg(1);

// The cubic basis functions and their derivatives up to `order` (what the
// data and energy residuals precompute): BasisFunctionDerivatives (table)
// against de Boor on the four unit control vectors. Args: order, de_boor.
void BM_BasisFunctionDerivatives(benchmark::State& state) {
  const std::vector<double> knots = SineWaveCurve(kSpans, kSpanLengthMm).knots;
  const int order = std::min(3, static_cast<int>(state.range(0)));  // the cubic's orders
  constexpr int kStations = 4096;
  std::vector<double> u(kStations);
  for (int i = 0; i < kStations; ++i) u[i] = (i + 0.5) / kStations * knots.back();
  double ders[4 * 4];
  std::size_t i = 0;
  for (auto _ : state) {
    const double t = u[i++ % kStations];
    const int span = FindSpan(knots, 3, t);
    if (state.range(1) == 0) {
      BasisFunctionDerivatives(knots, 3, span, t, order, ders);
    } else {
      for (int j = 0; j < 4; ++j) {
        double unit[4] = {0.0, 0.0, 0.0, 0.0};
        unit[j] = 1.0;
        double values[kMaxBSplineDegree + 2];  // room for any order the kernel may write
        EvaluateSpanDerivatives<double, double>(knots.data(), 3, span, t, unit, order, values);
        for (int k = 0; k <= order; ++k) ders[4 * k + j] = values[k];
      }
    }
    benchmark::DoNotOptimize(ders[0]);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_BasisFunctionDerivatives)->ArgNames({"order", "de_boor"})->ArgsProduct({{0, 3}, {0, 1}});

}  // namespace
}  // namespace tpfit

BENCHMARK_MAIN();
