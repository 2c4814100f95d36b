#include "solvers/blend_spline_solver.h"

#include <gtest/gtest.h>

#include "geometry/curve_operations.h"
#include "solvers/blend_g2_defects.h"
#include "tests/solvers/blend_test_curves.h"

namespace tpfit {
namespace {

constexpr double kExactPositionMm = 1e-12;
constexpr double kExactAngleRad = 1e-10;

// The blend input of a joint trimmed 0.4 mm of parameter on each side.
BlendSplineInput InputOf(const BlendJointInput& joint) {
  const double t1 = 0.96, t2 = 0.04;  // 0.4 mm of a 10 mm neighbour
  BlendSplineInput in;
  in.start = CurveStateAt(joint.left, t1);
  in.end = CurveStateAt(joint.right, t2);
  in.points = {joint.left_points.back()};
  in.joint_index = 0;
  in.tolerance_mm = joint.tolerance_mm;
  return in;
}

TEST(BlendSplineSolver, LinearEndConditionsHoldExactlyAfterOneOuterIteration) {
  BlendOptions options;
  options.schedule.max_outer_iterations = 1;
  const BlendSplineInput in = InputOf(blend_test::TwoArcsWithKink());
  const BlendSplineSolution s = SolveBlendSpline(options, in);
  const G2Defect start = MeasureG2Defect(in.start, CurveStateAt(s.curve, 0.0), 1e-3);
  const G2Defect end = MeasureG2Defect(CurveStateAt(s.curve, 1.0), in.end, 1e-3);
  EXPECT_LT(start.position_gap_mm, kExactPositionMm);
  EXPECT_LT(end.position_gap_mm, kExactPositionMm);
  EXPECT_LT(start.tangent_angle_rad, kExactAngleRad);
  EXPECT_LT(end.tangent_angle_rad, kExactAngleRad);
  // One penalty solve at the initial weight leaves a visible curvature error.
  EXPECT_GT(s.violation, options.curvature_relative_tolerance);
  EXPECT_EQ(s.outer_iterations, 1);
}

TEST(BlendSplineSolver, AugmentedLagrangianReachesASmallerViolationThanPenalty) {
  for (const BlendJointInput& joint :
       {blend_test::TwoArcsWithKink(), blend_test::LineMeetingArc(),
        blend_test::HelixMeetingLine()}) {
    const BlendSplineInput in = InputOf(joint);
    BlendOptions options;
    options.schedule.max_outer_iterations = 4;
    options.curvature_relative_tolerance = 1e-300;  // run all outer iterations
    options.constraint_method = BlendConstraintMethod::kPenalty;
    const BlendSplineSolution penalty = SolveBlendSpline(options, in);
    options.constraint_method = BlendConstraintMethod::kAugmentedLagrangian;
    const BlendSplineSolution al = SolveBlendSpline(options, in);
    ASSERT_EQ(penalty.outer_iterations, 4);
    ASSERT_EQ(al.outer_iterations, 4);
    EXPECT_LT(al.violation, penalty.violation);
    // Penalty: each outer iteration multiplies the weight by 10, so the
    // violation shrinks roughly tenfold; AL shrinks it much faster.
    EXPECT_LT(penalty.violation_history.back(), penalty.violation_history.front());
  }
}

}  // namespace
}  // namespace tpfit
