#include "solvers/occ/occ_deviation_estimate.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/occ/occ_fit_support.h"

namespace tpfit {
namespace {

constexpr double kFootPointMm = 1e-9;  // Newton-refined distance vs exact

TEST(OccDeviationEstimate, FindsTheExactDistanceFromAStraightCurve) {
  // A cubic whose control points lie on the x axis: the distance of a point
  // is its distance from the axis, known in closed form.
  BSplineCurve line;
  line.degree = 3;
  line.knots = ClampedUniformKnots(6, 3);
  for (int i = 0; i < 6; ++i) line.control_points.emplace_back(2.0 * i, 0, 0);
  const std::vector<Eigen::Vector3d> points = {{1.3, 0.02, 0}, {4.1, 0, -0.05}, {9.7, 0.03, 0.04}};
  EXPECT_NEAR(EstimateMaxDeviationMm(line, points), 0.05, kFootPointMm);
}

TEST(OccDeviationEstimate, ZeroForPointsOnTheCurveAndAtLeastTheEndDistanceBeyondIt) {
  const BSplineCurve c = occ_test::ReferenceCubic();
  const std::vector<Eigen::Vector3d> on = occ_test::SampleCurve(c, 37);
  EXPECT_LT(EstimateMaxDeviationMm(c, on), kFootPointMm);
  // Beyond the start, along the reversed start tangent: the nearest curve
  // point is the start point itself.
  Eigen::Vector3d d[2];
  c.EvaluateDerivatives(c.StartParameter(), 1, d);
  const Eigen::Vector3d beyond = d[0] - 0.3 * d[1].normalized();
  EXPECT_NEAR(EstimateMaxDeviationMm(c, {beyond}), 0.3, kFootPointMm);
}

TEST(OccDeviationEstimate, ParameterHintsOnlyEverLowerTheEstimate) {
  const BSplineCurve c = occ_test::ReferenceCubic();
  const std::vector<Eigen::Vector3d> pts = occ_test::SampleNoisyArc(8.0, 2.0, 25, 0.1, 3);
  std::vector<double> hints;
  for (int i = 0; i < 25; ++i) hints.push_back(i / 24.0);
  EXPECT_LE(EstimateMaxDeviationMm(c, pts, hints), EstimateMaxDeviationMm(c, pts));
}

TEST(OccDeviationEstimate, OptionsRejectNonPositiveSpacing) {
  DeviationEstimateOptions o;
  std::string why;
  EXPECT_TRUE(o.IsValid(&why));
  o.max_sample_spacing_mm = 0.0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_FALSE(why.empty());
}

}  // namespace
}  // namespace tpfit
