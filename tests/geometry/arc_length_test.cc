#include "geometry/arc_length.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "geometry/bspline_curve.h"
#include "geometry/test_bspline_curves.h"

namespace tpfit {
namespace {

constexpr double kLengthRelative = 1e-10;
// 64 cubic Bezier arcs approximate the circle to a radial error of about
// 2e-11 R (measured in CircleApproximationIsAsStated); the length error
// is of the same relative order.
constexpr int kCircleSegments = 64;
constexpr double kCircleRadialRelative = 1e-10;
constexpr double kCircleLengthRelative = 1e-9;

TEST(ArcLength, StraightLineWithUnevenControlPointsHasChordLength) {
  BSplineCurve line;
  line.degree = 3;
  // Collinear but unevenly spaced: the speed varies, the length does not.
  line.control_points = {{0, 0, 0}, {0.5, 1, 2}, {2, 4, 8}, {2.5, 5, 10}, {3, 6, 12}};
  line.knots = {0, 0, 0, 0, 0.3, 1, 1, 1, 1};
  EXPECT_NEAR(ArcLength(line, 0, 1), std::sqrt(9.0 + 36 + 144), 1e-12);
  EXPECT_NEAR(ArcLength(line, 1, 0), -std::sqrt(9.0 + 36 + 144), 1e-12);
  EXPECT_EQ(ArcLength(line, 0.4, 0.4), 0.0);
}

TEST(ArcLength, CircleApproximationIsAsStated) {
  const double radius_mm = 7.5;
  const BSplineCurve circle = BezierCircle(radius_mm, kCircleSegments);
  double max_radial = 0;
  for (int i = 0; i <= 100000; ++i) {
    const double u =
        circle.StartParameter() + (circle.EndParameter() - circle.StartParameter()) * i / 100000.0;
    max_radial = std::max(max_radial, std::abs(circle.Evaluate(u).norm() - radius_mm));
  }
  EXPECT_LT(max_radial, kCircleRadialRelative * radius_mm);
  const double length = ArcLength(circle, circle.StartParameter(), circle.EndParameter());
  EXPECT_NEAR(length, 2 * M_PI * radius_mm, kCircleLengthRelative * 2 * M_PI * radius_mm);
}

TEST(ArcLength, IsInvariantUnderRigidMotion) {
  const BSplineCurve curve = WavyTestCurve();
  BSplineCurve moved = curve;
  const Eigen::Matrix3d rotation =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  for (Eigen::Vector3d& p : moved.control_points) p = rotation * p + Eigen::Vector3d(10, -4, 2);
  for (double u1 : {0.1, 0.37, 0.5, 1.0}) {
    const double a = ArcLength(curve, 0, u1);
    EXPECT_NEAR(ArcLength(moved, 0, u1), a, kLengthRelative * a);
  }
}

TEST(ArcLength, IsAdditiveAcrossSplitPoints) {
  const BSplineCurve curve = WavyTestCurve();
  const double whole = ArcLength(curve, 0, 1);
  EXPECT_NEAR(ArcLength(curve, 0, 0.123) + ArcLength(curve, 0.123, 1), whole,
              kLengthRelative * whole);
}

TEST(ArcLength, ParameterAtArcLengthInvertsArcLength) {
  const BSplineCurve curve = WavyTestCurve();
  const double total = ArcLength(curve, 0, 1);
  for (double fraction : {0.0, 0.01, 0.25, 0.5, 0.77, 0.999, 1.0}) {
    const double s = fraction * total;
    const double u = ParameterAtArcLength(curve, s);
    EXPECT_NEAR(ArcLength(curve, 0, u), s, 1e-9 * total) << "fraction " << fraction;
  }
  for (double u : {0.05, 0.3, 0.61, 0.9}) {
    EXPECT_NEAR(ParameterAtArcLength(curve, ArcLength(curve, 0, u)), u, 1e-10);
  }
  EXPECT_EQ(ParameterAtArcLength(curve, -1.0), 0.0);
  EXPECT_EQ(ParameterAtArcLength(curve, 2 * total), 1.0);
}

TEST(ArcLength, TableAgreesWithTheFreeFunctionsOnManySpans) {
  const BSplineCurve curve = SineWaveCurve(40, 1.5);
  const ArcLengthTable table(curve);
  const double total = ArcLength(curve, 0, 1);
  EXPECT_NEAR(table.TotalLength(), total, kLengthRelative * total);
  for (double fraction = 0.0; fraction <= 1.0; fraction += 0.0371) {
    const double u = table.ParameterAt(fraction * total);
    EXPECT_EQ(u, ParameterAtArcLength(curve, fraction * total));
    EXPECT_NEAR(ArcLength(curve, 0, u), fraction * total, 1e-9 * total);
  }
}

TEST(ArcLength, SemicubicalCuspHasItsClosedFormLength) {
  // C(t) = (s^2, s^3), s = 2t - 1: C'(1/2) = 0, a true cusp. Its length is
  // 2 (13^{3/2} - 8) / 27.
  BSplineCurve cusp;
  cusp.degree = 3;
  cusp.control_points = {{1, -1, 0}, {-1.0 / 3, 1, 0}, {-1.0 / 3, -1, 0}, {1, 1, 0}};
  cusp.knots = {0, 0, 0, 0, 1, 1, 1, 1};
  const double exact = 2 * (std::pow(13.0, 1.5) - 8) / 27;
  EXPECT_NEAR(ArcLength(cusp, 0, 1), exact, kLengthRelative * exact);
  for (double fraction : {0.2, 0.5, 0.8}) {
    const double u = ParameterAtArcLength(cusp, fraction * exact);
    EXPECT_NEAR(ArcLength(cusp, 0, u), fraction * exact, 1e-9 * exact);
  }
}

}  // namespace
}  // namespace tpfit
