#include "evaluation/spline_differentials.h"

#include <gtest/gtest.h>

#include <cmath>

#include "evaluation/features.h"
#include "evaluation/path_evaluation.h"
#include "evaluation/polyline_differentials.h"
#include "geometry/arc_length.h"
#include "geometry/test_bspline_curves.h"
#include "geometry/test_curves.h"

namespace tpfit {
namespace {

constexpr double kBezierCircleCurvatureTol = 1e-6;  // relative, 64 Bezier arcs
constexpr double kFiniteDifferenceTol = 1e-5;        // relative, central differences

// A cubic B-spline whose control points lie on a helix: not a helix itself,
// so its quantities are checked against finite differences of its own
// evaluation below.
BSplineCurve HelixControlPolygon() {
  std::vector<Eigen::Vector3d> cps;
  for (int i = 0; i < 14; ++i) cps.emplace_back(4 * std::cos(0.5 * i), 4 * std::sin(0.5 * i), 0.6 * i);
  return BSplineFromControlPoints(cps);
}

// Stations of `curves` at spacing h (station_sampling.h).
Stations StationsAt(const std::vector<BSplineCurve>& curves, double h) {
  StationRule rule;
  rule.spacing_mm = h;
  return CurveStations(curves, rule);
}

TEST(SplineDifferentials, BezierCircleHasCurvatureOneOverRadius) {
  constexpr double kRadius = 12.0;
  constexpr double kSpacing = 0.1;
  const std::vector<BSplineCurve> circle = {BezierCircle(kRadius, 64)};
  const DifferentialSamples d =
      ComputeSplineDifferentials(circle, StationsAt(circle, kSpacing), EvaluationOptions());
  ASSERT_GE(d.size(), static_cast<std::size_t>(2 * M_PI * kRadius / kSpacing));
  // s is the chord length of the stations: short of the arc by h^2/(24 R^2).
  EXPECT_NEAR(d.s_mm.back(), 2 * M_PI * kRadius, 2 * M_PI * kRadius * kSpacing * kSpacing / (12 * kRadius * kRadius));
  for (std::size_t i = 0; i < d.size(); ++i) {
    EXPECT_NEAR(d.curvature_per_mm[i] * kRadius, 1.0, kBezierCircleCurvatureTol);
    EXPECT_NEAR(d.torsion_per_mm[i], 0.0, 1e-12);
    EXPECT_NEAR(d.jerk_per_mm2[i] * kRadius * kRadius, 1.0, 1e-3);
  }
}

TEST(SplineDifferentials, MatchFiniteDifferencesOfTheCurvesOwnEvaluation) {
  const BSplineCurve c = HelixControlPolygon();
  const Stations st = StationsAt({c}, 0.1);
  const DifferentialSamples d = ComputeSplineDifferentials({c}, st, EvaluationOptions());
  ASSERT_EQ(st.u.size(), d.size());
  constexpr double h = 1e-3;  // parameter step of the central differences
  for (std::size_t i = 5; i + 5 < st.u.size(); i += 37) {
    const double u = st.u[i];
    auto P = [&](double du) { return c.Evaluate(u + du); };
    const Eigen::Vector3d d1 = (P(h) - P(-h)) / (2 * h);
    const Eigen::Vector3d d2 = (P(h) - 2 * P(0) + P(-h)) / (h * h);
    const Eigen::Vector3d d3 = (P(2 * h) - 2 * P(h) + 2 * P(-h) - P(-2 * h)) / (2 * h * h * h);
    const double k = d1.cross(d2).norm() / std::pow(d1.norm(), 3);
    const double tau = d1.cross(d2).dot(d3) / d1.cross(d2).squaredNorm();
    EXPECT_NEAR(d.curvature_per_mm[i], k, 1e-4 * k) << i;
    EXPECT_NEAR(d.torsion_per_mm[i], tau, 1e-3 * std::abs(tau) + 1e-6) << i;
    // dk/ds against the difference of the analytic curvature along s.
    const double dkds = (d.curvature_per_mm[i + 1] - d.curvature_per_mm[i - 1]) / (d.s_mm[i + 1] - d.s_mm[i - 1]);
    EXPECT_NEAR(d.dkds_per_mm2[i], dkds, 1e-2 * std::abs(dkds) + 1e-5) << i;
  }
}

TEST(SplineDifferentials, AgreeWithFiniteDifferencesOfADenseSampling) {
  // Input and output paths are compared through the two implementations, so
  // they must agree where both are accurate.
  const BSplineCurve c = WavyTestCurve();
  EvaluationOptions o;
  const DifferentialSamples spline = ComputeSplineDifferentials({c}, StationsAt({c}, 0.01), o);
  const DifferentialSamples poly = ComputePolylineDifferentials(spline.points_mm, o.min_curvature_per_mm);
  for (std::size_t i = 10; i + 10 < spline.size(); i += 25) {
    EXPECT_NEAR(poly.curvature_per_mm[i], spline.curvature_per_mm[i],
                kFiniteDifferenceTol * 100 * (1 + spline.curvature_per_mm[i])) << i;
  }
}

TEST(KnotJumps, C2SplineHasNoneAndALineArcJoinJumpsByOneOverRadius) {
  for (const KnotJump& j : MeasureKnotJumps({HelixControlPolygon()})) {
    EXPECT_LT(j.curvature_vector_jump_per_mm, 1e-9);
    EXPECT_LT(j.second_derivative_jump_mm, 1e-9);
  }
  constexpr double kRadius = 5.0;
  // A straight cubic along +X ending at the origin, then a quarter circle.
  const BSplineCurve line =
      BSplineFromControlPoints({{-6, 0, 0}, {-4, 0, 0}, {-2, 0, 0}, {0, 0, 0}});
  BSplineCurve arc = BezierCircle(kRadius, 64);  // starts at (R, 0) heading +Y
  // Rotate and shift so that it starts at the origin heading +X.
  for (Eigen::Vector3d& p : arc.control_points) p = Eigen::Vector3d(p.y(), kRadius - p.x(), 0);
  const std::vector<KnotJump> jumps = MeasureKnotJumps({line, arc});
  ASSERT_FALSE(jumps.empty());
  EXPECT_TRUE(jumps[0].is_join);
  EXPECT_NEAR(jumps[0].s_mm, 6.0, 1e-9);
  EXPECT_NEAR(jumps[0].curvature_vector_jump_per_mm, 1.0 / kRadius, 1e-4 / kRadius);
  for (std::size_t i = 1; i < jumps.size(); ++i) {
    EXPECT_LT(jumps[i].curvature_vector_jump_per_mm, EvaluationOptions().knot_curvature_jump_per_mm);
  }

  // Evaluating the same path: the analytic column counts one knot C2 break,
  // and the paper's rule on the stations finds the one C2 discontinuity
  // within a station spacing of the join.
  const PathEvaluation e = EvaluateSplinePath({{line, 600.0, 0}, {arc, 600.0, 0}}, EvaluationOptions(),
                                              MachineLimits());
  ASSERT_EQ(e.runs.size(), 1u);
  EXPECT_EQ(e.total.num_c2_discontinuities, 1u);
  EXPECT_EQ(e.total.num_knot_c2_breaks, 1u);
  for (std::size_t i = 0; i < e.runs[0].flags.size(); ++i) {
    if (e.runs[0].flags[i] & kFeatureC2Discontinuity) {
      EXPECT_NEAR(e.runs[0].samples.s_mm[i], 6.0, e.station_spacing_mm + 1e-9);
    }
  }
}

}  // namespace
}  // namespace tpfit
