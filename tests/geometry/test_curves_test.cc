#include "geometry/test_curves.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "geometry/polyline.h"

namespace tpfit {
namespace {

constexpr double kExact = 1e-12;

// Curvature of the circle through three points: 4 area / (|ab| |bc| |ca|).
double ThreePointCurvature(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                           const Eigen::Vector3d& c) {
  const double twice_area = (b - a).cross(c - a).norm();
  return 2 * twice_area / ((b - a).norm() * (c - b).norm() * (a - c).norm());
}

double MaxStep(const std::vector<Eigen::Vector3d>& p) {
  double worst = 0;
  for (std::size_t i = 1; i < p.size(); ++i) worst = std::max(worst, (p[i] - p[i - 1]).norm());
  return worst;
}

TEST(TestCurves, CircleArcLiesOnTheCircleWithEqualSteps) {
  const AnalyticSamples s = CircleArc(5.0, 1.5 * M_PI, 301);
  ASSERT_EQ(s.points.size(), 301u);
  const double step = (s.points[1] - s.points[0]).norm();
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    EXPECT_NEAR(s.points[i].norm(), 5.0, kExact);
    EXPECT_DOUBLE_EQ(s.curvature_per_mm[i], 0.2);
    if (i > 0) {
      EXPECT_NEAR((s.points[i] - s.points[i - 1]).norm(), step, kExact);
    }
  }
  EXPECT_LT((s.points.back() - Eigen::Vector3d(0, -5, 0)).norm(), kExact);
  EXPECT_NE(s.generator.find("circle_arc"), std::string::npos);
}

TEST(TestCurves, HelixCurvatureAndTorsionMatchDiscreteEstimates) {
  const AnalyticSamples s = Helix(3.0, 0.5, 4 * M_PI, 4001);
  for (std::size_t i = 1; i + 1 < s.points.size(); i += 100) {
    EXPECT_NEAR(ThreePointCurvature(s.points[i - 1], s.points[i], s.points[i + 1]),
                s.curvature_per_mm[i], 1e-5);
    EXPECT_NEAR(s.torsion_per_mm[i], 0.5 / 9.25, kExact);
  }
}

TEST(TestCurves, PlaneSineCurvatureMatchesDiscreteEstimate) {
  const AnalyticSamples s = PlaneSine(2.0, 10.0, 20001);
  for (std::size_t i = 1; i + 1 < s.points.size(); i += 997) {
    EXPECT_NEAR(ThreePointCurvature(s.points[i - 1], s.points[i], s.points[i + 1]),
                s.curvature_per_mm[i], 1e-5);
  }
}

TEST(TestCurves, LineThenArcIsTangentAndJumpsInCurvature) {
  const double spacing = 0.1, radius = 4.0;
  const AnalyticSamples s = LineThenArc(10.0, radius, M_PI / 2, spacing);
  EXPECT_LE(MaxStep(s.points), spacing + kExact);
  std::size_t junction = 0;
  while ((s.points[junction]).norm() > kExact) ++junction;  // the origin
  EXPECT_EQ(s.curvature_per_mm[junction - 1], 0.0);
  EXPECT_EQ(s.curvature_per_mm[junction], 1 / radius);
  // G1: the chords on both sides of the junction turn by about one step's
  // arc angle only.
  const Eigen::Vector3d before = (s.points[junction] - s.points[junction - 1]).normalized();
  const Eigen::Vector3d after = (s.points[junction + 1] - s.points[junction]).normalized();
  EXPECT_LT(std::acos(std::min(1.0, before.dot(after))), spacing / radius);
  EXPECT_LT((s.points.back() - Eigen::Vector3d(radius, radius, 0)).norm(), kExact);
}

TEST(TestCurves, PolygonKeepsVerticesAndSpacing) {
  const std::vector<Eigen::Vector3d> square = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0}};
  const AnalyticSamples s = Polygon(square, 0.3);
  EXPECT_LE(MaxStep(s.points), 0.3 + kExact);
  int corners = 0;
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    if (std::isinf(s.curvature_per_mm[i])) ++corners;
  }
  EXPECT_EQ(corners, 5);  // four vertices, the first repeated at the end
  EXPECT_LT((s.points.back() - s.points.front()).norm(), kExact);
  EXPECT_NEAR(CumulativeChordLength(s.points).back(), 6.0, kExact);
}

TEST(TestCurves, RoundedRectangleHasTheExpectedPerimeter) {
  const double w = 10, h = 6, r = 1.5;
  const AnalyticSamples s = RoundedRectangle(w, h, r, 0.01);
  const double perimeter = 2 * (w + h) - 8 * r + 2 * M_PI * r;
  // Chords are shorter than arcs by about L step^2 / (24 r^2).
  EXPECT_NEAR(CumulativeChordLength(s.points).back(), perimeter, 1e-4);
  EXPECT_LT((s.points.back() - s.points.front()).norm(), kExact);
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    EXPECT_TRUE(s.curvature_per_mm[i] == 0.0 || s.curvature_per_mm[i] == 1 / r);
  }
}

TEST(TestCurves, NoiseIsReproducibleBySeedWithTheRequestedSpread) {
  const AnalyticSamples s = StraightLine({0, 0, 0}, {100, 0, 0}, 20000);
  const auto a = AddGaussianNoise(s.points, 0.01, 42);
  const auto b = AddGaussianNoise(s.points, 0.01, 42);
  const auto c = AddGaussianNoise(s.points, 0.01, 43);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  double sum_sq = 0;
  for (std::size_t i = 0; i < a.size(); ++i) sum_sq += (a[i] - s.points[i]).squaredNorm();
  const double sigma = std::sqrt(sum_sq / (3.0 * a.size()));
  EXPECT_NEAR(sigma, 0.01, 0.0005);  // ~60000 draws: relative sd about 0.3 %
  const auto planar = AddGaussianNoise(s.points, 0.01, 42, /*planar_xy=*/true);
  for (const Eigen::Vector3d& p : planar) EXPECT_EQ(p.z(), 0.0);
  EXPECT_EQ(AddGaussianNoise(s.points, 0.0, 1), s.points);
}

}  // namespace
}  // namespace tpfit
