#include "solvers/blend_joint.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "geometry/arc_length.h"
#include "geometry/point_curve_distance.h"
#include "solvers/blend_options.h"
#include "tests/solvers/blend_test_curves.h"

namespace tpfit {
namespace {

using blend_test::kDegToRad;
using blend_test::kTestToleranceMm;

// G2 continuity thresholds of the task.
constexpr double kPositionGapMm = 1e-9;
constexpr double kTangentAngleRad = 1e-6;
constexpr double kCurvatureRelative = 1e-4;

// Max over all original points of the distance to the piecewise result
// (trimmed left, blend, trimmed right), by the independent exact distance.
double MaxDistanceToResult(const BlendJointInput& in, const BlendResult& r) {
  std::vector<Eigen::Vector3d> all = in.left_points;
  all.insert(all.end(), in.right_points.begin(), in.right_points.end());
  double worst = 0.0;
  for (const Eigen::Vector3d& p : all) {
    const double d = std::min({ProjectPointOnCurve(r.left_trimmed, p).distance_mm,
                               ProjectPointOnCurve(r.blend, p).distance_mm,
                               ProjectPointOnCurve(r.right_trimmed, p).distance_mm});
    worst = std::max(worst, d);
  }
  return worst;
}

void ExpectG2(const BlendResult& r) {
  EXPECT_LT(r.start_defect.position_gap_mm, kPositionGapMm);
  EXPECT_LT(r.end_defect.position_gap_mm, kPositionGapMm);
  EXPECT_LT(r.start_defect.tangent_angle_rad, kTangentAngleRad);
  EXPECT_LT(r.end_defect.tangent_angle_rad, kTangentAngleRad);
  EXPECT_LT(r.start_defect.curvature_relative, kCurvatureRelative);
  EXPECT_LT(r.end_defect.curvature_relative, kCurvatureRelative);
}

struct Configuration {
  std::string name;
  BlendJointInput input;
};

std::vector<Configuration> Configurations() {
  return {{"two arcs", blend_test::TwoArcsWithKink()},
          {"line and arc", blend_test::LineMeetingArc()},
          {"S-shaped", blend_test::SShapedJoint()},
          {"helix and line", blend_test::HelixMeetingLine()}};
}

TEST(BlendJoint, IsG2WithinToleranceOnEveryConfigurationForBothMethods) {
  for (BlendConstraintMethod method :
       {BlendConstraintMethod::kPenalty, BlendConstraintMethod::kAugmentedLagrangian}) {
    BlendOptions options;
    options.constraint_method = method;
    for (const Configuration& c : Configurations()) {
      SCOPED_TRACE(c.name + " / " + BlendConstraintMethodName(method));
      const BlendResult r = BlendJoint(options, c.input);
      ASSERT_TRUE(r.usable) << r.message;
      ExpectG2(r);
      // Trimmed neighbours join the blend where the blend starts and ends.
      EXPECT_NEAR((r.left_trimmed.Evaluate(r.left_trimmed.EndParameter()) -
                   c.input.left.Evaluate(r.t1)).norm(), 0.0, kPositionGapMm);
      EXPECT_NEAR((r.right_trimmed.Evaluate(r.right_trimmed.StartParameter()) -
                   c.input.right.Evaluate(r.t2)).norm(), 0.0, kPositionGapMm);
      EXPECT_LE(MaxDistanceToResult(c.input, r), kTestToleranceMm);
      EXPECT_LE(ProjectPointOnCurve(r.blend, c.input.left_points.back()).distance_mm,
                kTestToleranceMm);
      // Evenly distributed: equal arc lengths from P_i on both sides.
      const double left_piece =
          ArcLength(c.input.left, r.t1, c.input.left.EndParameter());
      const double right_piece = ArcLength(c.input.right, c.input.right.StartParameter(), r.t2);
      EXPECT_NEAR(left_piece, right_piece, 1e-9);
      EXPECT_NEAR(left_piece, r.half_length_mm, 1e-9);
    }
  }
}

TEST(BlendJoint, InflexionIsTheReferencePointOfTheSShapedJoint) {
  const BlendJointInput in = blend_test::SShapedJoint();
  const BlendResult r = BlendJoint(BlendOptions(), in);
  ASSERT_TRUE(r.usable) << r.message;
  ASSERT_EQ(r.attempts, 1);
  // Left parameter u maps linearly to x in [-6, 0]; P_{i-1} is at x = -1.
  const double u_previous = 5.0 / 6.0;
  // Independent inflexion: the sign change of the planar signed curvature
  // numerator (C' x C'')_z of the left spline, by dense sampling.
  constexpr int kDenseSamples = 100000;
  double u_inflexion = -1.0;
  double previous_sign = 0.0;
  for (int k = 0; k <= kDenseSamples; ++k) {
    const double u = u_previous + (1.0 - u_previous) * k / kDenseSamples;
    Eigen::Vector3d d[3];
    in.left.EvaluateDerivatives(u, 2, d);
    const double sign = d[1].cross(d[2]).z() > 0.0 ? 1.0 : -1.0;
    if (k > 0 && sign != previous_sign) u_inflexion = u;
    previous_sign = sign;
  }
  ASSERT_GT(u_inflexion, u_previous);
  // The spline's inflexion is near the analytic one (x = -0.6).
  EXPECT_NEAR(u_inflexion, (blend_test::kSInflexionX + 6.0) / 6.0, 1e-3);
  const double to_inflexion = ArcLength(in.left, u_inflexion, 1.0);
  // The right side (1 mm to P_{i+1}, no inflexion) is longer, so the left decides.
  EXPECT_NEAR(r.half_length_mm, 0.5 * to_inflexion, 1e-5);
  EXPECT_LT(r.half_length_mm, 0.5 * ArcLength(in.left, u_previous, 1.0) - 0.1);
}

// Two lines meeting at a 20 degree corner with points 2 mm apart: the first
// blend (1 mm each side) cuts the corner by more than the tolerance.
BlendJointInput SharpCorner() {
  return blend_test::MakeJoint(blend_test::PlanarArc(0.0, 0.0), -10.0,
                               blend_test::PlanarArc(20.0 * kDegToRad, 0.0), 10.0, 2.0,
                               kTestToleranceMm);
}

TEST(BlendJoint, ShortensUntilTheToleranceIsMet) {
  const BlendJointInput in = SharpCorner();
  const BlendOptions options;
  const BlendResult r = BlendJoint(options, in);
  ASSERT_TRUE(r.usable) << r.message;
  EXPECT_GT(r.attempts, 1);
  EXPECT_LT(r.half_length_mm, 1.0 * options.shrink_factor + 1e-12);
  ExpectG2(r);
  EXPECT_LE(MaxDistanceToResult(in, r), kTestToleranceMm);
  EXPECT_LE(r.max_band_distance_mm, kTestToleranceMm);

  // The first attempt alone does not meet the tolerance.
  BlendOptions one = options;
  one.max_attempts = 1;
  const BlendResult first = BlendJoint(one, in);
  EXPECT_FALSE(first.usable);
  EXPECT_GT(std::max(first.max_point_distance_mm, first.max_band_distance_mm), kTestToleranceMm);
}

TEST(BlendJoint, ReportsFailureWhenTheAttemptCapIsHit) {
  BlendOptions options;
  options.max_attempts = 2;
  options.shrink_factor = 0.9;  // two mild shortenings cannot reach the band
  const BlendResult r = BlendJoint(options, SharpCorner());
  EXPECT_FALSE(r.usable);
  EXPECT_EQ(r.attempts, 2);
  EXPECT_NE(r.message.find("HBP"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("attempt 2"), std::string::npos) << r.message;
}

TEST(BlendOptions, DefaultsAreValidAndBadValuesAreNamed) {
  std::string why;
  EXPECT_TRUE(BlendOptions().IsValid(&why)) << why;
  BlendOptions bad;
  bad.num_spans = 1;
  bad.shrink_factor = 1.0;
  EXPECT_FALSE(bad.IsValid(&why));
  EXPECT_NE(why.find("num_spans"), std::string::npos);
  EXPECT_NE(why.find("shrink_factor"), std::string::npos);
}

}  // namespace
}  // namespace tpfit
