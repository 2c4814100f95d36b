#include "geometry/point_curve_distance.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>

#include "geometry/bspline_curve.h"

namespace tpfit {
namespace {

constexpr int kDenseSamples = 1000000;
// Agreement of ordered and global search, and of repeated evaluations.
constexpr double kDistanceAgreementMm = 1e-9;
// A reported distance may exceed |C(u) - p| recomputed only by round-off.
constexpr double kRoundOffMm = 1e-12;

BSplineCurve FromControlPoints(const std::vector<Eigen::Vector3d>& points) {
  BSplineCurve c;
  c.degree = 3;
  c.control_points = points;
  c.knots = ClampedUniformKnots(static_cast<int>(points.size()), 3);
  return c;
}

// A planar curve that crosses itself (a loop) and makes a very tight turn
// (nearly reversed control polygon: a cusp-like point of high curvature).
BSplineCurve LoopAndCuspCurve() {
  return FromControlPoints({{0, 0, 0},
                            {4, 0, 0},
                            {6, 2, 0},
                            {4, 4, 0},
                            {2, 2, 0},
                            {4, -1, 0.5},
                            {8, -1, 0.5},
                            {12, -1, 0.5},
                            {8.001, -0.999, 0.5},
                            {9, 2, 0},
                            {10, 3, 1}});
}

struct DenseSamples {
  std::vector<Eigen::Vector3d> points;
  double max_gap_mm = 0;
};

DenseSamples Sample(const BSplineCurve& curve) {
  DenseSamples s;
  s.points.reserve(kDenseSamples);
  const double a = curve.StartParameter(), b = curve.EndParameter();
  for (int i = 0; i < kDenseSamples; ++i) {
    s.points.push_back(curve.Evaluate(a + (b - a) * i / (kDenseSamples - 1.0)));
    if (i > 0) s.max_gap_mm = std::max(s.max_gap_mm, (s.points[i] - s.points[i - 1]).norm());
  }
  return s;
}

double SampledDistance(const DenseSamples& s, const Eigen::Vector3d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& q : s.points) best = std::min(best, (q - p).squaredNorm());
  return std::sqrt(best);
}

// Checks one projection: it is a real curve point, and it is no farther than
// the densely sampled minimum (an upper bound of the true distance) and no
// nearer than that minimum less the sampling resolution.
void ExpectExactAgainstSamples(const BSplineCurve& curve, const DenseSamples& s,
                               const Eigen::Vector3d& p) {
  const CurveProjection proj = ProjectPointOnCurve(curve, p);
  EXPECT_LT((curve.Evaluate(proj.parameter) - proj.foot_point).norm(), kRoundOffMm);
  EXPECT_NEAR((proj.foot_point - p).norm(), proj.distance_mm, kRoundOffMm);
  const double sampled = SampledDistance(s, p);
  EXPECT_LE(proj.distance_mm, sampled + kRoundOffMm) << "p=" << p.transpose();
  EXPECT_GE(proj.distance_mm, sampled - 0.5 * s.max_gap_mm) << "p=" << p.transpose();
}

TEST(PointCurveDistance, MatchesDenseSamplingOnLoopAndTightTurn) {
  const BSplineCurve curve = LoopAndCuspCurve();
  const DenseSamples s = Sample(curve);
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> x(-2, 14), y(-3, 6), z(-1, 2);
  for (int i = 0; i < 60; ++i) ExpectExactAgainstSamples(curve, s, {x(rng), y(rng), z(rng)});
}

TEST(PointCurveDistance, MatchesDenseSamplingForFarPoints) {
  const BSplineCurve curve = LoopAndCuspCurve();
  const DenseSamples s = Sample(curve);
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(1e4, 0, 0), Eigen::Vector3d(-3e3, 5e3, 1e2),
                                   Eigen::Vector3d(5, 2, 1e5), Eigen::Vector3d(6, 1.5, -40)}) {
    ExpectExactAgainstSamples(curve, s, p);
  }
}

TEST(PointCurveDistance, FindsNormalOffsetsNearTheCurveAndAtSpanBoundaries) {
  const BSplineCurve curve = LoopAndCuspCurve();
  std::vector<double> parameters = curve.Breakpoints();  // span boundaries
  for (double u = 0.013; u < 1.0; u += 0.071) parameters.push_back(u);
  for (double u : parameters) {
    Eigen::Vector3d d[3];
    curve.EvaluateDerivatives(u, 2, d);
    // A unit normal in the osculating plane (or any perpendicular).
    Eigen::Vector3d n = d[1].cross(Eigen::Vector3d::UnitZ()).normalized();
    for (double offset : {0.0, 1e-10, 1e-6, 1e-3}) {
      const CurveProjection proj = ProjectPointOnCurve(curve, d[0] + offset * n);
      // The offset point's distance is at most the offset (C(u) is a
      // candidate), and at these small offsets exactly it: the curvature
      // radius here is far larger than the offsets.
      EXPECT_LE(proj.distance_mm, offset + kRoundOffMm) << "u=" << u;
      EXPECT_NEAR(proj.distance_mm, offset, 1e-9 + 1e-6 * offset) << "u=" << u;
    }
  }
}

TEST(PointCurveDistance, InteriorFootSatisfiesFirstOrderCondition) {
  const BSplineCurve curve = LoopAndCuspCurve();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> x(-2, 14), y(-3, 6);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d p(x(rng), y(rng), 0.3);
    const CurveProjection proj = ProjectPointOnCurve(curve, p);
    if (proj.parameter <= curve.StartParameter() || proj.parameter >= curve.EndParameter()) {
      continue;
    }
    Eigen::Vector3d d[2];
    curve.EvaluateDerivatives(proj.parameter, 1, d);
    EXPECT_LT(std::abs(d[1].normalized().dot(d[0] - p)), 1e-9 * (1 + proj.distance_mm));
  }
}

TEST(PointCurveDistance, OrderedSearchEqualsGlobalSearch) {
  const BSplineCurve curve = LoopAndCuspCurve();
  std::mt19937_64 rng(99);
  std::normal_distribution<double> noise(0.0, 0.05);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i <= 2000; ++i) {
    points.push_back(curve.Evaluate(i / 2000.0) + Eigen::Vector3d(noise(rng), noise(rng), 0));
  }
  // Out-of-order jumps too: the window must not trap the search.
  points.push_back({0, 0, 3});
  points.push_back({10, 3, 1});
  points.push_back({4, 1, 0});
  const std::vector<double> ordered = DistancesToCurve(curve, points);
  ASSERT_EQ(ordered.size(), points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double global = ProjectPointOnCurve(curve, points[i]).distance_mm;
    EXPECT_NEAR(ordered[i], global, kDistanceAgreementMm) << "i=" << i;
  }
}

TEST(PointCurveDistance, MatchesDenseSamplingForOtherDegrees) {
  const std::vector<Eigen::Vector3d> polygon = {{0, 0, 0}, {3, 1, 0},  {1, 4, 1}, {5, 5, 0},
                                                {2, 0, 2}, {6, -1, 0}, {7, 3, 1}};
  for (int degree : {1, 2, 5}) {
    BSplineCurve curve;
    curve.degree = degree;
    curve.control_points = polygon;
    curve.knots = ClampedUniformKnots(static_cast<int>(polygon.size()), degree);
    const DenseSamples s = Sample(curve);
    std::mt19937_64 rng(degree);
    std::uniform_real_distribution<double> x(-1, 8), y(-2, 6), z(-1, 3);
    for (int i = 0; i < 15; ++i) ExpectExactAgainstSamples(curve, s, {x(rng), y(rng), z(rng)});
  }
}

TEST(PointCurveDistance, HandlesEmptyInputAndSingleSpanLine) {
  BSplineCurve line = FromControlPoints({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}});
  EXPECT_TRUE(DistancesToCurve(line, {}).empty());
  // Beyond the end: the end point is the foot.
  const CurveProjection beyond = ProjectPointOnCurve(line, {5, 1, 0});
  EXPECT_NEAR(beyond.distance_mm, std::sqrt(5.0), kRoundOffMm);
  EXPECT_DOUBLE_EQ(beyond.parameter, 1.0);
  const CurveProjection above = ProjectPointOnCurve(line, {1.5, 2, 0});
  EXPECT_NEAR(above.distance_mm, 2.0, kRoundOffMm);
  EXPECT_NEAR(above.foot_point.x(), 1.5, 1e-12);
}

}  // namespace
}  // namespace tpfit
