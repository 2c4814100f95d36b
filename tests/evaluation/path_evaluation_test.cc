#include "evaluation/path_evaluation.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "evaluation/evaluation_writer.h"
#include "geometry/test_bspline_curves.h"
#include "geometry/test_curves.h"

namespace tpfit {
namespace {

constexpr double kInvarianceTol = 1e-7;  // relative

ToolPath PathOf(const std::vector<Polyline>& runs, double feed_mm_per_min = 1200.0) {
  ToolPath path;
  path.source_name = "synthetic";
  for (const Polyline& points : runs) {
    G1Run run;
    run.points_mm = points;
    run.feed_mm_per_min.assign(points.size() - 1, feed_mm_per_min);
    path.runs.push_back(run);
  }
  return path;
}

// A 3-D test path with everything in it: a noisy helix then a wavy plane
// curve with a corner.
Polyline TestPolyline() {
  Polyline p = AddGaussianNoise(Helix(6, 1, 5, 300).points, 0.002, /*seed=*/7);
  const AnalyticSamples s = PlaneSine(2.0, 12.0, 200);
  const Eigen::Vector3d offset = p.back() + Eigen::Vector3d(0, 0, 1);
  for (const Eigen::Vector3d& q : s.points) p.push_back(offset + Eigen::Vector3d(q.y(), q.x(), 0));
  return p;
}

void ExpectSameMetrics(const PathMetrics& a, const PathMetrics& b) {
  auto near = [](double x, double y) { return std::abs(x - y) <= kInvarianceTol * (1 + std::abs(x)); };
  EXPECT_EQ(a.num_points, b.num_points);
  EXPECT_TRUE(near(a.length_mm, b.length_mm)) << a.length_mm << " " << b.length_mm;
  EXPECT_TRUE(near(a.max_curvature_per_mm, b.max_curvature_per_mm));
  EXPECT_TRUE(near(a.mean_curvature_per_mm, b.mean_curvature_per_mm));
  EXPECT_TRUE(near(a.integral_abs_dkds_per_mm, b.integral_abs_dkds_per_mm));
  EXPECT_TRUE(near(a.max_jerk_per_mm2, b.max_jerk_per_mm2));
  EXPECT_TRUE(near(a.max_abs_torsion_per_mm, b.max_abs_torsion_per_mm));
  EXPECT_EQ(a.dkds_sign_changes, b.dkds_sign_changes);
  EXPECT_EQ(a.num_corners, b.num_corners);
  EXPECT_EQ(a.num_c2_discontinuities, b.num_c2_discontinuities);
  EXPECT_EQ(a.num_inflexions_math, b.num_inflexions_math);
  // A station exactly on the edge of a T_d window may fall either side by
  // round-off, so the engineering classification may differ by one.
  EXPECT_LE(std::abs(static_cast<long>(a.num_inflexions_engineering) -
                     static_cast<long>(b.num_inflexions_engineering)), 1);
  EXPECT_TRUE(near(a.cycle_time_s, b.cycle_time_s)) << a.cycle_time_s << " " << b.cycle_time_s;
}

TEST(PathEvaluation, RigidMotionLeavesMetricsUnchanged) {
  const Polyline p = TestPolyline();
  const Eigen::Isometry3d motion =
      Eigen::Translation3d(30, -12, 5) * Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized());
  Polyline q;
  for (const Eigen::Vector3d& x : p) q.push_back(motion * x);
  const PathEvaluation a = EvaluateToolPath(PathOf({p}), EvaluationOptions(), MachineLimits());
  const PathEvaluation b = EvaluateToolPath(PathOf({q}), EvaluationOptions(), MachineLimits());
  EXPECT_GT(a.total.num_inflexions_math, 0u);
  ExpectSameMetrics(a.total, b.total);
}

TEST(PathEvaluation, ReversalLeavesMetricsUnchanged) {
  const Polyline p = TestPolyline();
  const Polyline r(p.rbegin(), p.rend());
  EvaluationOptions o;
  o.merge_distance_mm = 1e-9;  // reduction walks from the start: keep every point
  const PathEvaluation a = EvaluateToolPath(PathOf({p}), o, MachineLimits());
  const PathEvaluation b = EvaluateToolPath(PathOf({r}), o, MachineLimits());
  ExpectSameMetrics(a.total, b.total);
  // Torsion keeps its sign under reversal, dk/ds flips it.
  const std::size_t n = a.runs[0].samples.size();
  for (std::size_t i = 5; i + 5 < n; i += 50) {
    // Stations inserted on the straight join of the two parts have no torsion.
    if (std::isnan(a.runs[0].samples.torsion_per_mm[i])) {
      EXPECT_TRUE(std::isnan(b.runs[0].samples.torsion_per_mm[n - 1 - i]));
      continue;
    }
    EXPECT_NEAR(a.runs[0].samples.torsion_per_mm[i], b.runs[0].samples.torsion_per_mm[n - 1 - i], 1e-8);
    EXPECT_NEAR(a.runs[0].samples.dkds_per_mm2[i], -b.runs[0].samples.dkds_per_mm2[n - 1 - i], 1e-8);
  }
}

TEST(PathEvaluation, SplineReversalAndRigidMotionLeaveMetricsUnchanged) {
  const BSplineCurve c = WavyTestCurve();
  BSplineCurve r = c, m = c;
  std::reverse(r.control_points.begin(), r.control_points.end());
  const double a = c.knots.front(), b = c.knots.back();
  for (double& u : r.knots) u = a + b - u;
  std::reverse(r.knots.begin(), r.knots.end());
  const Eigen::Isometry3d motion = Eigen::Translation3d(1, 2, 3) * Eigen::AngleAxisd(2.0, Eigen::Vector3d::UnitY());
  for (Eigen::Vector3d& p : m.control_points) p = motion * p;
  const PathEvaluation ec = EvaluateSplinePath({{c, 1000.0, 0}}, EvaluationOptions(), MachineLimits());
  const PathEvaluation er = EvaluateSplinePath({{r, 1000.0, 0}}, EvaluationOptions(), MachineLimits());
  const PathEvaluation em = EvaluateSplinePath({{m, 1000.0, 0}}, EvaluationOptions(), MachineLimits());
  ExpectSameMetrics(ec.total, er.total);
  ExpectSameMetrics(ec.total, em.total);
}

TEST(PathEvaluation, RunsAreEvaluatedSeparatelyAndCombined) {
  const Polyline circle = CircleArc(5, 3, 200).points;
  const Polyline line = StraightLine({0, 0, 0}, {10, 0, 0}, 20).points;
  const PathEvaluation e = EvaluateToolPath(PathOf({circle, line}), EvaluationOptions(), MachineLimits());
  ASSERT_EQ(e.runs.size(), 2u);
  EXPECT_NEAR(e.runs[0].metrics.mean_curvature_per_mm, 0.2, 1e-9);
  EXPECT_NEAR(e.runs[1].metrics.max_curvature_per_mm, 0.0, 1e-12);
  EXPECT_NEAR(e.total.length_mm, e.runs[0].metrics.length_mm + 10.0, 1e-9);
  EXPECT_NEAR(e.total.max_curvature_per_mm, 0.2, 1e-9);
  EXPECT_NEAR(e.total.cycle_time_s, e.runs[0].metrics.cycle_time_s + e.runs[1].metrics.cycle_time_s, 1e-12);
  EXPECT_LT(e.total.mean_curvature_per_mm, 0.2);
}

// A run of zero-length moves only (every point at one place) is one point:
// no length, no differences; the other runs are evaluated as usual.
TEST(PathEvaluation, RunOfZeroLengthMovesIsOnePoint) {
  const Polyline line = StraightLine({0, 0, 0}, {10, 0, 0}, 20).points;
  const Polyline still(5, Eigen::Vector3d(1, 2, 3));
  const PathEvaluation e =
      EvaluateToolPath(PathOf({still, line}), EvaluationOptions(), MachineLimits());
  ASSERT_EQ(e.runs.size(), 2u);
  EXPECT_EQ(e.runs[0].samples.size(), 1u);
  EXPECT_EQ(e.runs[0].metrics.length_mm, 0.0);
  EXPECT_EQ(e.runs[0].metrics.cycle_time_s, 0.0);
  EXPECT_NEAR(e.total.length_mm, 10.0, 1e-9);
}

TEST(PathEvaluation, ExtraCornersMapOntoReducedPoints) {
  Polyline p = StraightLine({0, 0, 0}, {10, 0, 0}, 11).points;
  p.insert(p.begin() + 5, p[5] + Eigen::Vector3d(1e-5, 0, 0));  // dropped by reduction
  const std::vector<std::vector<std::size_t>> corners = {{6}};
  const PathEvaluation e = EvaluateToolPath(PathOf({p}), EvaluationOptions(), MachineLimits(), &corners);
  EXPECT_EQ(e.total.num_corners, 1u);
  for (std::size_t i = 0; i < e.runs[0].flags.size(); ++i) {
    if (e.runs[0].flags[i] & kFeatureCorner) {
      EXPECT_NEAR(e.runs[0].samples.points_mm[i].x(), 5.0, 1e-4);
    }
  }
}

TEST(EvaluationWriter, SummaryCarriesSchemaAndCsvOneRowPerStation) {
  const PathEvaluation e = EvaluateToolPath(PathOf({TestPolyline()}), EvaluationOptions(), MachineLimits());
  const std::string json = EvaluationSummaryJson(e);
  EXPECT_NE(json.find("\"schema\":\"tpfit.eval.summary\""), std::string::npos) << json.substr(0, 200);
  EXPECT_NE(json.find("\"schema_version\":4"), std::string::npos);
  EXPECT_NE(json.find("\"cycle_time_s\""), std::string::npos);
  EXPECT_NE(json.find("\"path_kind\":\"g01\""), std::string::npos);
  const std::string csv = EvaluationPointsCsv(e);
  std::size_t lines = 0, commas_first = 0;
  for (char ch : csv) lines += ch == '\n';
  for (char ch : csv.substr(0, csv.find('\n'))) commas_first += ch == ',';
  EXPECT_EQ(lines, e.runs[0].samples.size() + 1);
  EXPECT_EQ(commas_first, 21u);
}

}  // namespace
}  // namespace tpfit
