#include "geometry/curve_polyline_bound.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "geometry/test_bspline_curves.h"

namespace tpfit {
namespace {

constexpr int kDenseSamples = 20000;
constexpr double kResolutionMm = 1e-5;

// Brute force, written apart from the code under test: every sample against
// every segment by its own projection formula.
double BruteDistance(const Eigen::Vector3d& p, const std::vector<Eigen::Vector3d>& poly) {
  if (poly.size() == 1) return (p - poly[0]).norm();
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < poly.size(); ++i) {
    const Eigen::Vector3d ab = poly[i + 1] - poly[i];
    const double len2 = ab.squaredNorm();
    double t = len2 > 0 ? (p - poly[i]).dot(ab) / len2 : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    best = std::min(best, (poly[i] + t * ab - p).norm());
  }
  return best;
}

double SampledMax(const BSplineCurve& curve, const std::vector<Eigen::Vector3d>& poly) {
  double worst = 0.0;
  const double a = curve.StartParameter(), b = curve.EndParameter();
  for (int i = 0; i < kDenseSamples; ++i) {
    const double u = a + (b - a) * i / (kDenseSamples - 1.0);
    worst = std::max(worst, BruteDistance(curve.Evaluate(u), poly));
  }
  return worst;
}

// A random polyline with uneven segments and a cubic loosely following it:
// control points near the polyline, pushed off at random.
struct RandomCase {
  BSplineCurve curve;
  std::vector<Eigen::Vector3d> polyline;
};

RandomCase MakeCase(std::mt19937* rng, int degree) {
  std::uniform_real_distribution<double> step(0.05, 3.0), off(-0.4, 0.4), turn(-1.2, 1.2);
  RandomCase c;
  Eigen::Vector3d p(0, 0, 0);
  double heading = 0.0;
  const int n = 6 + static_cast<int>((*rng)() % 30);
  for (int i = 0; i < n; ++i) {
    c.polyline.push_back(p);
    heading += turn(*rng);
    p += step(*rng) * Eigen::Vector3d(std::cos(heading), std::sin(heading), 0.3 * off(*rng));
  }
  std::vector<Eigen::Vector3d> control;
  const int m = std::max(degree + 1, n / 2 + static_cast<int>((*rng)() % 6));
  for (int j = 0; j < m; ++j) {
    const double s = static_cast<double>(j) / (m - 1) * (n - 1);
    const int i = std::min(n - 2, static_cast<int>(s));
    const double f = s - i;
    control.push_back((1 - f) * c.polyline[i] + f * c.polyline[i + 1] +
                      Eigen::Vector3d(off(*rng), off(*rng), off(*rng)));
  }
  c.curve = BSplineFromControlPoints(control, degree);
  return c;
}

TEST(CurvePolylineBound, NeverBelowDenseSamplingAndTightOnRandomCurves) {
  std::mt19937 rng(20261218);
  CurvePolylineBoundOptions options;
  options.resolution_mm = kResolutionMm;
  for (int trial = 0; trial < 60; ++trial) {
    const int degree = 1 + trial % 5;
    const RandomCase c = MakeCase(&rng, degree);
    const double sampled = SampledMax(c.curve, c.polyline);
    const CurvePolylineBound bound =
        BoundCurveToPolyline(c.curve, c.polyline, options, std::numeric_limits<double>::infinity());
    EXPECT_GE(bound.upper_bound_mm, sampled - 1e-12) << "trial " << trial;
    EXPECT_LE(bound.lower_bound_mm, bound.upper_bound_mm);
    // The lower bound is the distance of a real curve point, re-measured
    // here by brute force.
    EXPECT_NEAR(BruteDistance(c.curve.Evaluate(bound.worst_parameter), c.polyline),
                bound.lower_bound_mm, 1e-12)
        << "trial " << trial;
    // Tight: the proven interval [lower, upper] is within the resolution.
    EXPECT_LE(bound.upper_bound_mm, bound.lower_bound_mm + kResolutionMm + 1e-12)
        << "trial " << trial;
  }
}

TEST(CurvePolylineBound, ALoopBetweenTwoPointsIsSeen) {
  // The curve passes through both ends of one straight segment but loops
  // 2 mm away between them: a point-to-curve check sees nothing.
  const std::vector<Eigen::Vector3d> line = {{0, 0, 0}, {4, 0, 0}};
  const BSplineCurve loop =
      BSplineFromControlPoints({{0, 0, 0}, {2, 3, 0}, {2, 3, 0}, {4, 0, 0}}, 3);
  const CurvePolylineBound bound =
      BoundCurveToPolyline(loop, line, CurvePolylineBoundOptions(), 0.01);
  // The cubic's apex: y = 3 * 3/4 * ... at t = 1/2, B = (0 + 3*3 + 3*3 + 0)/8 = 2.25.
  EXPECT_NEAR(bound.upper_bound_mm, 2.25, 1e-4);
  EXPECT_NEAR(bound.lower_bound_mm, 2.25, 1e-4);
  ASSERT_EQ(bound.outside.size(), 1u);
  EXPECT_LT(bound.outside[0].first, 0.5);
  EXPECT_GT(bound.outside[0].second, 0.5);
}

TEST(CurvePolylineBound, ACurveOnThePolylineBoundsToZero) {
  const std::vector<Eigen::Vector3d> poly = {{0, 0, 0}, {1, 0, 0}, {1, 2, 0}, {3, 2, 1}};
  BSplineCurve same;
  same.degree = 1;
  same.control_points = poly;
  same.knots = {0, 0, 0.3, 0.6, 1, 1};
  const CurvePolylineBound bound =
      BoundCurveToPolyline(same, poly, CurvePolylineBoundOptions(), 1e-9);
  EXPECT_LE(bound.upper_bound_mm, 1e-12);
  EXPECT_TRUE(bound.outside.empty());
}

TEST(CurvePolylineBound, AcceptBelowStopsEarlyButStaysAnUpperBound) {
  std::mt19937 rng(7);
  CurvePolylineBoundOptions loose;
  loose.accept_below_mm = 10.0;  // everything passes: no refinement needed
  for (int trial = 0; trial < 20; ++trial) {
    const RandomCase c = MakeCase(&rng, 3);
    const CurvePolylineBound bound = BoundCurveToPolyline(c.curve, c.polyline, loose, 10.0);
    EXPECT_GE(bound.upper_bound_mm, SampledMax(c.curve, c.polyline) - 1e-12);
  }
}

TEST(PolylineDistanceField, DistanceMatchesBruteForce) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-5, 5);
  std::vector<Eigen::Vector3d> poly;
  for (int i = 0; i < 500; ++i) poly.emplace_back(u(rng), u(rng), u(rng));
  const PolylineDistanceField field(poly);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d p(u(rng), u(rng), u(rng));
    EXPECT_NEAR(field.Distance(p), BruteDistance(p, poly), 1e-12);
  }
}

}  // namespace
}  // namespace tpfit
