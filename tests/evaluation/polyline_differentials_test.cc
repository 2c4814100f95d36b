#include "evaluation/polyline_differentials.h"

#include <gtest/gtest.h>

#include <cmath>

#include "geometry/test_curves.h"

namespace tpfit {
namespace {

constexpr double kRoundOff = 1e-9;           // exact-geometry cases (1/mm)
constexpr double kMinCurvature = 1e-6;       // 1/mm
constexpr double kConvergenceFactor = 3.0;   // O(h^2) gives 4 when h halves

// Largest |value - expected| over stations where the value is defined.
double MaxError(const std::vector<double>& value, const std::vector<double>& expected) {
  double e = 0.0;
  for (std::size_t i = 0; i < value.size(); ++i) {
    if (std::isfinite(value[i])) e = std::max(e, std::abs(value[i] - expected[i]));
  }
  return e;
}

TEST(PolylineDifferentials, CircleHasCurvatureOneOverRadiusAndZeroTorsion) {
  constexpr double kRadius = 7.0;
  const AnalyticSamples c = CircleArc(kRadius, 2.0, 200);
  const DifferentialSamples d = ComputePolylineDifferentials(c.points, kMinCurvature);
  ASSERT_EQ(d.size(), c.points.size());
  EXPECT_TRUE(std::isnan(d.curvature_per_mm.front()));
  EXPECT_TRUE(std::isnan(d.jerk_per_mm2[1]));
  for (std::size_t i = 2; i + 2 < d.size(); ++i) {
    EXPECT_NEAR(d.curvature_per_mm[i], 1.0 / kRadius, kRoundOff);
    EXPECT_NEAR(d.torsion_per_mm[i], 0.0, kRoundOff);
    EXPECT_NEAR(d.dkds_per_mm2[i], 0.0, 1e-6);
    // |C'''| = k^2 on a circle.
    EXPECT_NEAR(d.jerk_per_mm2[i], 1.0 / (kRadius * kRadius), 1e-5);
    EXPECT_NEAR(d.binormal[i].z(), 1.0, kRoundOff);  // counter-clockwise
  }
}

TEST(PolylineDifferentials, StraightLineHasZeroCurvatureAndNoBinormal) {
  const AnalyticSamples l = StraightLine({1, 2, 3}, {4, -2, 9}, 50);
  const DifferentialSamples d = ComputePolylineDifferentials(l.points, kMinCurvature);
  for (std::size_t i = 1; i + 1 < d.size(); ++i) {
    EXPECT_NEAR(d.curvature_per_mm[i], 0.0, kRoundOff);
    EXPECT_TRUE(d.binormal[i].isZero());
    EXPECT_TRUE(std::isnan(d.torsion_per_mm[i]));
  }
}

struct HelixErrors {
  double curvature, torsion, jerk;
};

HelixErrors HelixErrorsAtSpacing(double spacing_mm) {
  constexpr double kR = 5.0, kC = 1.5, kAngle = 4.0;
  const double length = kAngle * std::hypot(kR, kC);
  const AnalyticSamples h = Helix(kR, kC, kAngle, PointCountForSpacing(length, spacing_mm));
  const DifferentialSamples d = ComputePolylineDifferentials(h.points, kMinCurvature);
  const double k = kR / (kR * kR + kC * kC), tau = kC / (kR * kR + kC * kC);
  const std::vector<double> jerk(d.size(), k * std::hypot(k, tau));
  return {MaxError(d.curvature_per_mm, h.curvature_per_mm), MaxError(d.torsion_per_mm, h.torsion_per_mm),
          MaxError(d.jerk_per_mm2, jerk)};
}

TEST(PolylineDifferentials, HelixConvergesToAnalyticCurvatureTorsionAndJerk) {
  const HelixErrors coarse = HelixErrorsAtSpacing(0.4);
  const HelixErrors fine = HelixErrorsAtSpacing(0.2);
  EXPECT_LT(fine.curvature, 1e-3);
  EXPECT_LT(fine.torsion, 1e-3);
  EXPECT_LT(fine.jerk, 1e-3);
  EXPECT_GT(coarse.curvature, kConvergenceFactor * fine.curvature);
  EXPECT_GT(coarse.torsion, kConvergenceFactor * fine.torsion);
  EXPECT_GT(coarse.jerk, kConvergenceFactor * fine.jerk);
}

TEST(PolylineDifferentials, PlaneSineConvergesWithUnevenArcSpacing) {
  double previous = 0.0;
  for (int count : {200, 400, 800}) {
    const AnalyticSamples s = PlaneSine(1.0, 4.0 * M_PI, count);
    const DifferentialSamples d = ComputePolylineDifferentials(s.points, kMinCurvature);
    const double e = MaxError(d.curvature_per_mm, s.curvature_per_mm);
    if (previous > 0.0) {
      EXPECT_GT(previous, kConvergenceFactor * e) << count;
    }
    previous = e;
    for (std::size_t i = 2; i + 2 < d.size(); ++i) EXPECT_NEAR(d.torsion_per_mm[i], 0.0, kRoundOff);
  }
}

TEST(PolylineDifferentials, DkdsIsTheDerivativeOfCurvatureAlongArcLength) {
  // Plane sine: away from the inflexions k is smooth, so F must match the
  // central difference of the analytic curvature.
  const AnalyticSamples s = PlaneSine(1.0, M_PI, 2000);
  const DifferentialSamples d = ComputePolylineDifferentials(s.points, kMinCurvature);
  for (std::size_t i = 200; i < 1800; i += 100) {
    const double expected = (s.curvature_per_mm[i + 1] - s.curvature_per_mm[i - 1]) /
                            (d.s_mm[i + 1] - d.s_mm[i - 1]);
    EXPECT_NEAR(d.dkds_per_mm2[i], expected, 1e-3 * (1.0 + std::abs(expected))) << i;
  }
}

}  // namespace
}  // namespace tpfit
