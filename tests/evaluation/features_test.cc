#include "evaluation/features.h"

#include <gtest/gtest.h>

#include <cmath>

#include "evaluation/polyline_differentials.h"
#include "geometry/test_curves.h"

namespace tpfit {
namespace {

constexpr double kMinCurvature = 1e-6;

DifferentialSamples Differentials(const Polyline& points) {
  return ComputePolylineDifferentials(points, kMinCurvature);
}

TEST(C2Discontinuity, LineThenArcJumpIsFoundAtTheJunctionOnly) {
  const AnalyticSamples s = LineThenArc(10.0, 5.0, 2.0, 0.05);
  const DifferentialSamples d = Differentials(s.points);
  std::size_t junction = 0;
  while (s.points[junction].x() < -1e-12) ++junction;
  const std::vector<std::size_t> found = FindC2Discontinuities(d.dkds_per_mm2, EvaluationOptions());
  ASSERT_EQ(found.size(), 1u);
  EXPECT_LE(std::abs(static_cast<long>(found[0]) - static_cast<long>(junction)), 1);
}

TEST(C2Discontinuity, SmoothCurvesHaveNone) {
  EXPECT_TRUE(FindC2Discontinuities(Differentials(CircleArc(5, 3, 300).points).dkds_per_mm2,
                                    EvaluationOptions()).empty());
  EXPECT_TRUE(FindC2Discontinuities(
      Differentials(StraightLine({0, 0, 0}, {10, 1, 0}, 100).points).dkds_per_mm2,
      EvaluationOptions()).empty());
  EXPECT_TRUE(FindC2Discontinuities(
      Differentials(Helix(4, 1, 6, 400).points).dkds_per_mm2, EvaluationOptions()).empty());
}

TEST(C2Discontinuity, RuleComparesWithNeighbourMeanNotSumIncludingSelf) {
  // A lone spike among small values is found with K = 5 (it is > 5x the mean
  // of its neighbours, though not > 5x a sum that includes itself); a
  // plateau spanning the window is not.
  std::vector<double> f(30, 0.01);
  f[15] = 1.0;
  EvaluationOptions o;
  o.c2_factor = 5.0;
  EXPECT_EQ(FindC2Discontinuities(f, o), std::vector<std::size_t>{15});
  for (int i = 10; i < 21; ++i) f[i] = 1.0;
  EXPECT_TRUE(FindC2Discontinuities(f, o).empty());
  // A drop of curvature counts like a rise.
  std::vector<double> g(30, 0.01);
  g[7] = -2.0;
  EXPECT_EQ(FindC2Discontinuities(g, o), std::vector<std::size_t>{7});
}

TEST(Inflexion, PlaneSineInflexionsAreAtMultiplesOfPi) {
  constexpr int kPeriods = 3;
  const AnalyticSamples s = PlaneSine(1.0, 2.0 * M_PI * kPeriods + 1.0, 3001);
  const DifferentialSamples d = Differentials(s.points);
  InflexionThresholds t;
  t.window_mm = 0.5;
  t.curvature_per_mm = 0.01;
  const std::vector<Inflexion> found = FindInflexions(d, EvaluationOptions(), t);
  ASSERT_EQ(found.size(), 2u * kPeriods);  // x = pi, 2 pi, ..., 6 pi
  const double spacing = (2.0 * M_PI * kPeriods + 1.0) / 3000;
  for (std::size_t n = 0; n < found.size(); ++n) {
    EXPECT_NEAR(d.points_mm[found[n].index].x(), (n + 1) * M_PI, 1.01 * spacing);
    EXPECT_TRUE(found[n].engineering);
    EXPECT_LT(found[n].mean_curvature_before_per_mm * found[n].mean_curvature_after_per_mm, 0.0);
  }
  // A curvature threshold above the sides' mean curvature keeps them
  // mathematical only.
  t.curvature_per_mm = 1.0;
  for (const Inflexion& inf : FindInflexions(d, EvaluationOptions(), t)) EXPECT_FALSE(inf.engineering);
}

TEST(Inflexion, CircleHelixAndLineHaveNone) {
  InflexionThresholds t{1.0, 1e-4};
  EXPECT_TRUE(FindInflexions(Differentials(CircleArc(5, 6, 400).points), EvaluationOptions(), t).empty());
  EXPECT_TRUE(FindInflexions(Differentials(Helix(5, 2, 12, 800).points), EvaluationOptions(), t).empty());
  EXPECT_TRUE(FindInflexions(Differentials(StraightLine({0, 0, 0}, {5, 5, 5}, 50).points),
                             EvaluationOptions(), t).empty());
}

TEST(Corner, SquareCornersAreFoundAndRoundedCornersAreNot) {
  const AnalyticSamples square = Polygon({{0, 0, 0}, {10, 0, 0}, {10, 10, 0}, {0, 10, 0}}, 0.5);
  const std::vector<std::size_t> corners =
      FindCornersByTurningAngle(square.points, EvaluationOptions().corner_angle_rad);
  ASSERT_EQ(corners.size(), 3u);  // the start/end vertex has one chord only
  for (std::size_t i : corners) {
    const Eigen::Vector3d p = square.points[i];
    EXPECT_TRUE((std::abs(p.x()) < 1e-12 || std::abs(p.x() - 10) < 1e-12) &&
                (std::abs(p.y()) < 1e-12 || std::abs(p.y() - 10) < 1e-12));
  }
  const AnalyticSamples rounded = RoundedRectangle(20, 10, 2, 0.1);
  EXPECT_TRUE(FindCornersByTurningAngle(rounded.points, EvaluationOptions().corner_angle_rad).empty());
}

TEST(InflexionThresholds, DerivedFromDiagonalAndToleranceUnlessSet) {
  EvaluationOptions o;
  o.tolerance_mm = 0.01;
  InflexionThresholds t = DeriveInflexionThresholds(o, 100.0);
  EXPECT_DOUBLE_EQ(t.window_mm, 1.0);  // 0.01 * diagonal > 20 * tolerance
  EXPECT_DOUBLE_EQ(t.curvature_per_mm, 8.0 * 0.01 / 1e4);
  t = DeriveInflexionThresholds(o, 5.0);
  EXPECT_DOUBLE_EQ(t.window_mm, 0.2);  // 20 * tolerance
  o.inflexion_window_mm = 3.0;
  o.inflexion_curvature_per_mm = 0.5;
  t = DeriveInflexionThresholds(o, 5.0);
  EXPECT_DOUBLE_EQ(t.window_mm, 3.0);
  EXPECT_DOUBLE_EQ(t.curvature_per_mm, 0.5);
}

TEST(EvaluationOptions, DefaultsAreValidAndBadValuesNamed) {
  std::string why;
  EXPECT_TRUE(EvaluationOptions().IsValid(&why)) << why;
  EvaluationOptions o;
  o.merge_distance_mm = 0.0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("merge_distance_mm"), std::string::npos);
  o = EvaluationOptions();
  o.corner_angle_rad = 4.0;
  EXPECT_FALSE(o.IsValid(&why));
}

}  // namespace
}  // namespace tpfit
