// The backtracking check: a curve that loops inside a polyline's band is
// found, a smooth curve along a polyline that zigzags inside the band is
// not, and a curve traversed against the polyline is found at its start.

#include "geometry/curve_progress.h"

#include <gtest/gtest.h>

#include <vector>

namespace tpfit {
namespace {

BSplineCurve ClampedCubic(const std::vector<Eigen::Vector3d>& control_points) {
  BSplineCurve c;
  c.degree = 3;
  c.control_points = control_points;
  const int n = static_cast<int>(control_points.size());
  c.knots.assign(4, 0.0);
  for (int i = 1; i < n - 3; ++i) c.knots.push_back(static_cast<double>(i) / (n - 3));
  c.knots.insert(c.knots.end(), 4, 1.0);
  return c;
}

std::vector<Eigen::Vector3d> StraightPolyline(double length, int segments) {
  std::vector<Eigen::Vector3d> p;
  for (int i = 0; i <= segments; ++i) p.emplace_back(length * i / segments, 0.0, 0.0);
  return p;
}

TEST(CurveProgress, ALoopOnThePolylineItselfRunsBackwards) {
  // Control x goes 0, 4, 6, 2, 8, 10 on the line y = z = 0: the curve lies on
  // the polyline (distance 0 both ways) but goes forward, back and forward.
  const std::vector<Eigen::Vector3d> line = StraightPolyline(10.0, 20);
  const BSplineCurve c = ClampedCubic({{0, 0, 0}, {4, 0, 0}, {6, 0, 0}, {2, 0, 0},
                                       {8, 0, 0}, {10, 0, 0}});
  const PolylineDistanceField field(line);
  const std::optional<double> u = FirstBackwardParameter(c, field, 0.01, 16);
  ASSERT_TRUE(u.has_value());
  // Independently: the curve's x decreases there.
  Eigen::Vector3d d[2];
  c.EvaluateDerivatives(*u, 1, d);
  EXPECT_LT(d[1].x(), 0.0) << "u " << *u;
  // And it is the first such sample: x' >= 0 at every earlier sample of a
  // finer grid, up to the sampling step of the check.
  const std::vector<double> b = c.Breakpoints();
  for (double v = 0.0; v < *u - (b[1] - b[0]) / 16; v += 1e-4) {
    c.EvaluateDerivatives(v, 1, d);
    ASSERT_GE(d[1].x(), 0.0) << "v " << v;
  }
}

TEST(CurveProgress, ASmoothCurveAlongAZigzagInsideTheBandRunsForward) {
  // Quantised heights: flat steps 0.05 mm long alternating between z = 0
  // and z = 0.1, joined by vertical risers that even lean back by 1 um (a
  // rounding artefact): a straight curve at z = 0.05 is within 0.05 mm of
  // the steps and runs forward, though the risers it crosses point across
  // or against it.
  std::vector<Eigen::Vector3d> zigzag;
  double x = 0.0;
  for (int k = 0; k < 100; ++k) {
    const double z = k % 2 == 0 ? 0.0 : 0.1;
    zigzag.emplace_back(x, 0.0, z);
    x += 0.05;
    zigzag.emplace_back(x, 0.0, z);
    x -= 0.001;
  }
  for (Eigen::Vector3d& p : zigzag) p.z() -= 0.05;
  const double end = zigzag.back().x();
  const BSplineCurve c =
      ClampedCubic({{0, 0, 0}, {end / 4, 0, 0}, {end / 2, 0, 0}, {3 * end / 4, 0, 0}, {end, 0, 0}});
  const PolylineDistanceField field(zigzag);
  for (double u = 0.0; u <= 1.0; u += 1e-3) ASSERT_LE(field.Distance(c.Evaluate(u)), 0.0501);
  EXPECT_FALSE(FirstBackwardParameter(c, field, 0.0501, 16).has_value());
}

TEST(CurveProgress, ACurveTraversedAgainstThePolylineRunsBackwardsFromItsStart) {
  const std::vector<Eigen::Vector3d> line = StraightPolyline(10.0, 10);
  const BSplineCurve c = ClampedCubic({{10, 0, 0}, {7, 0, 0}, {3, 0, 0}, {0, 0, 0}});
  const PolylineDistanceField field(line);
  const std::optional<double> u = FirstBackwardParameter(c, field, 0.01, 16);
  ASSERT_TRUE(u.has_value());
  EXPECT_EQ(*u, 0.0);
  // The same curve the right way round runs forward.
  const BSplineCurve forward = ClampedCubic({{0, 0, 0}, {3, 0, 0}, {7, 0, 0}, {10, 0, 0}});
  EXPECT_FALSE(FirstBackwardParameter(forward, field, 0.01, 16).has_value());
}

}  // namespace
}  // namespace tpfit
