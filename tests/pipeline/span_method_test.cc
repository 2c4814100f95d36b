// The span method (pipeline.method = span): a smooth span is one C2 piece
// with far fewer control points than points, inside the band both ways; the
// paper method stays selectable and keeps its subsections.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "geometry/curve_polyline_bound.h"
#include "geometry/point_curve_distance.h"
#include "pipeline/fit_toolpath.h"
#include "pipeline/fitter_factory.h"

namespace tpfit {
namespace {

// A helix written as G01 chords with a CAM chordal error of about 0.005 mm,
// plus 0.001 mm of noise.
G1Run HelixRun() {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-0.001, 0.001);
  G1Run run;
  const double r = 10.0, pitch = 2.0;
  // Chord angle for a sagitta of 0.005 mm: r (1 - cos(a/2)) = 0.005.
  const double step = 2.0 * std::acos(1.0 - 0.005 / r);
  for (double a = 0.0; a < 4 * M_PI; a += step) {
    run.points_mm.emplace_back(r * std::cos(a) + u(rng), r * std::sin(a) + u(rng),
                               pitch * a / (2 * M_PI) + u(rng));
  }
  run.feed_mm_per_min.assign(run.points_mm.size() - 1, 1000.0);
  return run;
}

RunFitResult Fit(const G1Run& run, FitMethod method, double tolerance_mm) {
  FitPipelineOptions o;
  o.method = method;
  o.tolerance_mm = tolerance_mm;
  const auto fitter = MakeFitter(o.fitter, o.C2FitOptions());
  return FitRun(run, o, *fitter);
}

TEST(SpanMethod, ASmoothHelixIsOnePieceWithFewControlPointsInsideBothWays) {
  const G1Run run = HelixRun();
  const RunFitResult fit = Fit(run, FitMethod::kSpan, 0.01);
  std::string notes;
  for (const std::string& n : fit.notes) notes += n + "\n";
  ASSERT_EQ(fit.pieces.size(), 1u) << notes;
  const BSplineCurve& c = fit.pieces[0].curve;
  EXPECT_EQ(c.degree, 3);
  EXPECT_LT(c.NumControlPoints() * 4, static_cast<int>(run.points_mm.size()))
      << c.NumControlPoints() << " control points for " << run.points_mm.size() << " points";
  // (a) every point, (b) dense samples of the curve against the polyline.
  for (double d : DistancesToCurve(c, run.points_mm)) EXPECT_LE(d, 0.01);
  const PolylineDistanceField field(run.points_mm);
  for (int i = 0; i <= 20000; ++i) {
    const double u = c.StartParameter() + (c.EndParameter() - c.StartParameter()) * i / 20000.0;
    ASSERT_LE(field.Distance(c.Evaluate(u)), 0.01) << "u " << u;
  }
}

TEST(SpanMethod, ThePaperMethodStaysSelectableAndKeepsItsSubsections) {
  const G1Run run = HelixRun();
  const RunFitResult paper = Fit(run, FitMethod::kPaper, 0.01);
  const RunFitResult span = Fit(run, FitMethod::kSpan, 0.01);
  // The paper divides into subsections of 10-30 points.
  EXPECT_GE(paper.stats.subsections, run.points_mm.size() / 30);
  EXPECT_EQ(span.stats.subsections, 1u);
  EXPECT_LT(span.stats.control_points, paper.stats.control_points);
}

// A zigzag raster: rows 20 mm long, 0.5 mm apart, each row 101 points with
// up to `noise` mm of sideways noise; the turnarounds are corners.
G1Run NoisyRaster(double noise) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-noise, noise);
  G1Run run;
  for (int row = 0; row < 4; ++row) {
    for (int i = 0; i <= 100; ++i) {
      const double x = row % 2 == 0 ? 0.2 * i : 20.0 - 0.2 * i;
      const bool end = i == 0 || i == 100;  // the corners stay exact
      run.points_mm.emplace_back(x, 0.5 * row + (end ? 0.0 : u(rng)), end ? 0.0 : u(rng));
    }
  }
  run.feed_mm_per_min.assign(run.points_mm.size() - 1, 1000.0);
  return run;
}

// A row whose points all lie within the band of its chord is one straight
// move: a cubic would cost four blocks for the same straight path. With the
// noise above the band it is fitted as before.
TEST(SpanMethod, ARowWithinTheBandOfItsChordIsOneStraightMove) {
  const G1Run quiet = NoisyRaster(0.004);
  const RunFitResult fit = Fit(quiet, FitMethod::kSpan, 0.01);
  std::size_t lines = 0;
  for (const FittedPiece& p : fit.pieces) {
    if (p.kind != FittedPiece::Kind::kLine) continue;
    ++lines;
    ASSERT_EQ(p.curve.degree, 1);
    ASSERT_EQ(p.curve.NumControlPoints(), 2);
    EXPECT_EQ(p.last_point - p.first_point, 100u);
    // Both ways, by independent code: the row's points to the line, and the
    // line against the row's polyline.
    const std::vector<Eigen::Vector3d> row(quiet.points_mm.begin() + p.first_point,
                                           quiet.points_mm.begin() + p.last_point + 1);
    for (double d : DistancesToCurve(p.curve, row)) EXPECT_LE(d, 0.01);
    const PolylineDistanceField field(row);
    for (int i = 0; i <= 2000; ++i) {
      EXPECT_LE(field.Distance(p.curve.Evaluate(i / 2000.0)), 0.01);
    }
  }
  EXPECT_EQ(lines, 4u);
  EXPECT_EQ(fit.stats.line_subsections, 4u);
  // Off by twice the band: no row is straight within it.
  const RunFitResult rough = Fit(NoisyRaster(0.02), FitMethod::kSpan, 0.01);
  EXPECT_EQ(rough.stats.line_subsections, 0u);
  FitPipelineOptions off;
  off.span.straight_lines = false;
  const auto fitter = MakeFitter(off.fitter, off.C2FitOptions());
  EXPECT_EQ(FitRun(quiet, off, *fitter).stats.line_subsections, 0u);
}

}  // namespace
}  // namespace tpfit
