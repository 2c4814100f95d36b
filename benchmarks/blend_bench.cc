// Time per G2 blend (solvers/blend_joint.h), penalty vs augmented Lagrangian,
// on the two-arcs joint of the tests (1 degree kink, tolerance 0.01 mm):
// BM_BlendJoint is the whole of steps 1-3, BM_SolveBlendSpline step 2 alone.

#include <benchmark/benchmark.h>

#include "solvers/blend_joint.h"
#include "solvers/blend_spline_solver.h"
#include "tests/solvers/blend_test_curves.h"

namespace tpfit {
namespace {

BlendConstraintMethod MethodOf(const benchmark::State& state) {
  return state.range(0) == 0 ? BlendConstraintMethod::kPenalty
                             : BlendConstraintMethod::kAugmentedLagrangian;
}

void BM_BlendJoint(benchmark::State& state) {
  const BlendJointInput in = blend_test::TwoArcsWithKink();
  BlendOptions options;
  options.constraint_method = MethodOf(state);
  int outer = 0;
  for (auto _ : state) {
    const BlendResult r = BlendJoint(options, in);
    benchmark::DoNotOptimize(r.blend.control_points.data());
    outer = r.outer_iterations;
  }
  state.SetLabel(BlendConstraintMethodName(options.constraint_method));
  state.counters["outer_iterations"] = outer;
}
BENCHMARK(BM_BlendJoint)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_SolveBlendSpline(benchmark::State& state) {
  const BlendJointInput joint = blend_test::TwoArcsWithKink();
  BlendSplineInput in;
  in.start = CurveStateAt(joint.left, 0.96);
  in.end = CurveStateAt(joint.right, 0.04);
  in.points = {joint.left_points.back()};
  in.joint_index = 0;
  in.tolerance_mm = joint.tolerance_mm;
  BlendOptions options;
  options.constraint_method = MethodOf(state);
  int outer = 0;
  for (auto _ : state) {
    const BlendSplineSolution s = SolveBlendSpline(options, in);
    benchmark::DoNotOptimize(s.curve.control_points.data());
    outer = s.outer_iterations;
  }
  state.SetLabel(BlendConstraintMethodName(options.constraint_method));
  state.counters["outer_iterations"] = outer;
}
BENCHMARK(BM_SolveBlendSpline)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace tpfit

BENCHMARK_MAIN();
