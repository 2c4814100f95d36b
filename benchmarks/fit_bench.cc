// Cost of the Ceres control-point fit on 30-point subsections (noisy circle
// arcs, generated: CircleArc + AddGaussianNoise, seeds 1..kSubsections),
// per linear solver and foot-point mode, and of the whole CeresCurveFitter.
// Counters: items_per_second = data points per second (one core).

#include <benchmark/benchmark.h>

#include <vector>

#include "geometry/test_curves.h"
#include "solvers/ceres_curve_fitter.h"
#include "solvers/control_point_fit.h"
#include "solvers/foot_point_parameters.h"
#include "solvers/knot_vector.h"

namespace tpfit {
namespace {

constexpr int kPointsPerSubsection = 30;
constexpr int kSubsections = 32;
constexpr int kControlPoints = 7;
constexpr double kNoiseSigmaMm = 0.002;

const std::vector<ControlPointFitInput>& Subsections() {
  static const std::vector<ControlPointFitInput> inputs = [] {
    std::vector<ControlPointFitInput> out;
    for (int k = 0; k < kSubsections; ++k) {
      ControlPointFitInput in;
      const double radius_mm = 2.0 + 0.25 * k;
      in.points = AddGaussianNoise(CircleArc(radius_mm, 1.2, kPointsPerSubsection).points,
                                   kNoiseSigmaMm, static_cast<std::uint64_t>(k + 1));
      TryChordLengthParameters(in.points, &in.parameters);
      in.knots = AveragingCubicKnots(in.parameters, kControlPoints);
      out.push_back(std::move(in));
    }
    return out;
  }();
  return inputs;
}

// Arguments: linear solver (LinearSolverChoice), mode (0 = one fixed-u solve,
// 1 = alternating with 2 re-projection rounds, 2 = free u_i, 1 round).
void BM_FitControlPoints(benchmark::State& state) {
  ControlPointFitOptions options;
  options.linear_solver = static_cast<LinearSolverChoice>(state.range(0));
  switch (state.range(1)) {
    case 0:
      options.foot_point_rounds = 0;
      break;
    case 1:
      options.foot_point_rounds = 2;
      break;
    default:
      options.foot_point_mode = FootPointMode::kFreeParameters;
      options.foot_point_rounds = 1;
  }
  const auto& inputs = Subsections();
  std::size_t k = 0;
  for (auto _ : state) {
    ControlPointFitOutput out = FitControlPoints(options, inputs[k++ % inputs.size()]);
    if (!out.usable) state.SkipWithError(out.message.c_str());
    benchmark::DoNotOptimize(out.max_residual_mm);
  }
  state.SetItemsProcessed(state.iterations() * kPointsPerSubsection);
}
BENCHMARK(BM_FitControlPoints)
    ->ArgNames({"solver", "mode"})
    ->ArgsProduct({{static_cast<int>(LinearSolverChoice::kDenseQr),
                    static_cast<int>(LinearSolverChoice::kDenseNormalCholesky),
                    static_cast<int>(LinearSolverChoice::kSparseNormalCholesky)},
                   {0, 1, 2}})
    ->Unit(benchmark::kMicrosecond);

// The full fitter (adaptive knots from 4 control points) at 0.01 mm.
void BM_CeresCurveFitter(benchmark::State& state) {
  CeresCurveFitterOptions options;
  options.fit.foot_point_mode =
      state.range(0) == 0 ? FootPointMode::kAlternating : FootPointMode::kFreeParameters;
  options.fit.foot_point_rounds = state.range(0) == 0 ? 2 : 1;
  const CeresCurveFitter fitter(options);
  const auto& inputs = Subsections();
  std::size_t k = 0;
  for (auto _ : state) {
    FitRequest request;
    request.points = inputs[k++ % inputs.size()].points;
    request.tolerance_mm = 0.01;
    FitResult r = fitter.Fit(request);
    if (!r.usable) state.SkipWithError(r.message.c_str());
    benchmark::DoNotOptimize(r.reported_max_error_mm);
  }
  state.SetItemsProcessed(state.iterations() * kPointsPerSubsection);
}
BENCHMARK(BM_CeresCurveFitter)->ArgName("free_u")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace tpfit

BENCHMARK_MAIN();
