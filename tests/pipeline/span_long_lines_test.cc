// span.long_line_moves: a long move inside a span stays its straight line,
// and the fits either side meet it tangent. A cubic laid along it instead is
// not straight: it rings off the arcs beside it, and each ring is an
// inflexion the input's line does not have.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "pipeline/fitter_factory.h"
#include "pipeline/run_fit.h"
#include "tests/pipeline/span_test_checks.h"

namespace tpfit {
namespace {

using span_test::ExpectPiecesInsideBothWays;
using span_test::NumericEndDirection;

constexpr double kRadius = 10.0;
constexpr double kLineMm = 30.0;
constexpr double kTolerance = 0.01;
// span.long_line_moves when on (off by default).
constexpr double kLongLineMoves = 8.0;

// An S: a quarter arc of radius 10 mm, a 30 mm line tangent to its end
// (one move) and a quarter arc turning the other way, tangent to the line.
// The arcs are chords of sagitta 0.005 mm, a CAM system's chordal error
// (half the tolerance, the 2 eps the targets are judged at).
G1Run ArcLineArc(Eigen::Vector3d* line_start, Eigen::Vector3d* line_end) {
  const double step = 2.0 * std::acos(1.0 - 0.005 / kRadius);
  const int n = static_cast<int>(std::ceil(0.5 * M_PI / step));
  G1Run run;
  // First arc: centre (0, 0), from angle -pi/2 to 0, ending at (10, 0)
  // heading +y.
  for (int i = 0; i <= n; ++i) {
    const double a = -0.5 * M_PI + 0.5 * M_PI * i / n;
    run.points_mm.emplace_back(kRadius * std::cos(a), kRadius * std::sin(a), 0.0);
  }
  *line_start = run.points_mm.back();
  // Second arc: centre (20, 30), from angle pi down to pi/2, starting at
  // (10, 30) heading +y and turning right.
  for (int i = 0; i <= n; ++i) {
    const double a = M_PI - 0.5 * M_PI * i / n;
    run.points_mm.emplace_back(2.0 * kRadius + kRadius * std::cos(a),
                               kLineMm + kRadius * std::sin(a), 0.0);
  }
  *line_end = run.points_mm[n + 1];
  run.feed_mm_per_min.assign(run.points_mm.size() - 1, 1000.0);
  return run;
}

RunFitResult FitArcLineArc(const G1Run& run, double long_line_moves) {
  FitPipelineOptions o;
  o.method = FitMethod::kSpan;
  o.tolerance_mm = kTolerance;
  o.span.long_line_moves = long_line_moves;
  const auto fitter = MakeFitter(o.fitter, o.C2FitOptions());
  return FitRun(run, o, *fitter);
}

// Largest curvature of the output over the line's middle (samples of every
// piece that lie within the band of the line, more than 1 mm from its ends).
double MaxCurvatureAlongLine(const RunFitResult& fit, const Eigen::Vector3d& a,
                             const Eigen::Vector3d& b) {
  const Eigen::Vector3d along = (b - a).normalized();
  double k_max = 0.0;
  for (const FittedPiece& p : fit.pieces) {
    const BSplineCurve& c = p.curve;
    for (int i = 0; i <= 4000; ++i) {
      const double u = c.StartParameter() + (c.EndParameter() - c.StartParameter()) * i / 4000.0;
      Eigen::Vector3d d[3];
      c.EvaluateDerivatives(u, 2, d);
      const double t = (d[0] - a).dot(along);
      const double off = (d[0] - a - t * along).norm();
      if (t < 1.0 || t > kLineMm - 1.0 || off > 2.0 * kTolerance) continue;
      const double speed = d[1].norm();
      if (speed > 0.0) k_max = std::max(k_max, d[1].cross(d[2]).norm() / std::pow(speed, 3));
    }
  }
  return k_max;
}

TEST(SpanLongLines, ALongMoveStaysItsLineAndTheArcsMeetItTangent) {
  Eigen::Vector3d a, b;
  const G1Run run = ArcLineArc(&a, &b);
  const RunFitResult fit = FitArcLineArc(run, kLongLineMoves);
  EXPECT_EQ(fit.stats.span_long_lines, 1u);

  // The line is one piece, its two points exactly, met tangent on both sides
  // by cubics (numerical end directions, within 1e-6 rad).
  std::size_t line = fit.pieces.size();
  for (std::size_t i = 0; i < fit.pieces.size(); ++i) {
    const BSplineCurve& c = fit.pieces[i].curve;
    if (c.degree == 1 && c.NumControlPoints() == 2 && c.control_points[0] == a &&
        c.control_points[1] == b) {
      line = i;
    }
  }
  ASSERT_LT(line, fit.pieces.size());
  ASSERT_GT(line, 0u);
  ASSERT_LT(line + 1, fit.pieces.size());
  const Eigen::Vector3d along = (b - a).normalized();
  const BSplineCurve& before = fit.pieces[line - 1].curve;
  const BSplineCurve& after = fit.pieces[line + 1].curve;
  EXPECT_EQ(before.degree, 3);
  EXPECT_EQ(after.degree, 3);
  EXPECT_LT(std::acos(std::min(1.0, NumericEndDirection(before, true).dot(along))), 1e-6);
  EXPECT_LT(std::acos(std::min(1.0, NumericEndDirection(after, false).dot(along))), 1e-6);
  EXPECT_EQ(MaxCurvatureAlongLine(fit, a, b), 0.0);

  // Both band directions, by independent code: every input point to the
  // output, and dense output samples to the input polyline.
  ExpectPiecesInsideBothWays(run, fit, kTolerance, 2000);
}

// Without the rule (the default) the same S is fitted with a cubic along the
// line, which curves there: what the test above would catch.
TEST(SpanLongLines, WithoutTheRuleACubicAlongTheLineCurves) {
  Eigen::Vector3d a, b;
  const G1Run run = ArcLineArc(&a, &b);
  const RunFitResult fit = FitArcLineArc(run, 0.0);
  EXPECT_EQ(fit.stats.span_long_lines, 0u);
  // Measured 0.017 1/mm (a radius of 57 mm where the input is straight).
  EXPECT_GT(MaxCurvatureAlongLine(fit, a, b), 1e-3);
}

// A long chord of a curve is no line: its ends turn more than the short
// chords beside them (by its own length times the curvature), where a line
// that an arc runs into turns less. An arc of radius 50 mm in 0.6 mm chords
// with one 6 mm chord of the same circle among them: the 6 mm move is long
// enough by length alone, and is fitted inside the cubic.
TEST(SpanLongLines, ALongChordOfACurveIsNoLine) {
  constexpr double r = 50.0;
  G1Run run;
  double a = 0.0;
  for (int i = 0; i < 60; ++i, a += 0.6 / r)
    run.points_mm.emplace_back(r * std::cos(a), r * std::sin(a), 0.0);
  a += 6.0 / r - 0.6 / r;
  for (int i = 0; i < 60; ++i, a += 0.6 / r)
    run.points_mm.emplace_back(r * std::cos(a), r * std::sin(a), 0.0);
  run.feed_mm_per_min.assign(run.points_mm.size() - 1, 1000.0);
  ASSERT_NEAR((run.points_mm[60] - run.points_mm[59]).norm(), 6.0, 0.01);
  const RunFitResult fit = FitArcLineArc(run, kLongLineMoves);
  EXPECT_EQ(fit.stats.span_long_lines, 0u);
  for (const FittedPiece& p : fit.pieces) EXPECT_EQ(p.curve.degree, 3);
}

}  // namespace
}  // namespace tpfit
