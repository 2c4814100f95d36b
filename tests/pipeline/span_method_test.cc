// The span method (pipeline.method = span): a smooth span is one C2 piece
// with far fewer control points than points, inside the band both ways; the
// paper method stays selectable and keeps its subsections.

#include <Eigen/Geometry>
#include <glog/logging.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "geometry/curve_polyline_bound.h"
#include "geometry/polyline.h"
#include "geometry/point_curve_distance.h"
#include "io/gcode_reader.h"
#include "pipeline/fit_toolpath.h"
#include "pipeline/fitter_factory.h"
#include "pipeline/span_fit.h"
#include "tests/pipeline/span_test_checks.h"

namespace tpfit {
namespace {

using span_test::ExpectPiecesInsideBothWays;
using span_test::NumericEndDirection;

double PointLineDistanceForTest(const Eigen::Vector3d& m, const Eigen::Vector3d& a,
                                const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  return ab.norm() > 0.0 ? (m - a).cross(ab).norm() / ab.norm() : 0.0;
}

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

// Fay's butterfly at 10.25 mm scale, written as CAM does: the longest chords
// of sagitta 0.005 mm, coordinates rounded to 0.0001 mm.
std::vector<Eigen::Vector3d> ButterflyPoints() {
  const double scale = 10.25, sagitta = 0.005, end = 12 * M_PI;
  const auto at = [&](double t) {
    const double r = std::exp(std::cos(t)) - 2 * std::cos(4 * t) - std::pow(std::sin(t / 12), 5);
    return Eigen::Vector3d(scale * r * std::sin(t), scale * r * std::cos(t), 0.0);
  };
  std::vector<Eigen::Vector3d> p{at(0.0)};
  for (double t = 0.0; t < end;) {
    double lo = 1e-6, hi = 0.2;
    for (int k = 0; k < 40; ++k) {
      const double dt = 0.5 * (lo + hi);
      const Eigen::Vector3d a = at(t), b = at(std::min(end, t + dt)),
                            m = at(std::min(end, t + dt / 2));
      const double s = PointLineDistanceForTest(m, a, b);
      (s > sagitta ? hi : lo) = dt;
    }
    t = std::min(end, t + lo);
    p.push_back(at(t));
  }
  for (Eigen::Vector3d& x : p) x = (x * 1e4).array().round() / 1e4;
  return p;
}

// The butterfly's points from `before` points ahead of its corner at point
// 1720 (a turn of 65 degrees near the centre) to `after` points past it: a
// span that ends at a real corner.
G1Run ButterflyCornerRun(std::size_t before, std::size_t after) {
  const std::vector<Eigen::Vector3d> p = ButterflyPoints();
  const std::size_t corner = 1720;
  CHECK_EQ(p.size(), 2574u);
  CHECK_LT((p[corner] - p[corner - 1]).normalized().dot((p[corner + 1] - p[corner]).normalized()),
           0.5);
  G1Run run;
  run.points_mm.assign(p.begin() + (corner - before), p.begin() + corner + after + 1);
  run.feed_mm_per_min.assign(run.points_mm.size() - 1, 1000.0);
  return run;
}

// Discrete curvature 2 sin(theta) / |P_{i+1} - P_{i-1}| at the vertices.
double MaxVertexCurvature(const std::vector<Eigen::Vector3d>& p) {
  double k = 0.0;
  for (std::size_t i = 1; i + 1 < p.size(); ++i) {
    const Eigen::Vector3d a = p[i] - p[i - 1], b = p[i + 1] - p[i];
    k = std::max(k, 2.0 * a.cross(b).norm() / (a.norm() * b.norm()) / (p[i + 1] - p[i - 1]).norm());
  }
  return k;
}

// The pieces are contiguous (blends trim their neighbours): each input
// point against the nearest piece (exact distances), dense samples of each
// piece against the whole polyline, and no cubic sample sharper than the
// input's sharpest vertex.
void ExpectInsideAndNoSharperThanTheInput(const G1Run& run, const RunFitResult& fit,
                                          double tolerance_mm) {
  std::vector<double> nearest(run.points_mm.size(), 1e9);
  const double input_k = MaxVertexCurvature(run.points_mm);
  const PolylineDistanceField field(run.points_mm);
  for (const FittedPiece& p : fit.pieces) {
    const std::vector<double> d = DistancesToCurve(p.curve, run.points_mm);
    for (std::size_t i = 0; i < d.size(); ++i) nearest[i] = std::min(nearest[i], d[i]);
    Eigen::Vector3d dc[3];
    for (int i = 0; i <= 20000; ++i) {
      const double u =
          p.curve.StartParameter() + (p.curve.EndParameter() - p.curve.StartParameter()) * i / 2e4;
      ASSERT_LE(field.Distance(p.curve.Evaluate(u)), tolerance_mm) << "u " << u;
      if (p.curve.degree < 3) continue;
      p.curve.EvaluateDerivatives(u, 2, dc);
      ASSERT_LE(dc[1].cross(dc[2]).norm() / std::pow(dc[1].norm(), 3), input_k) << "u " << u;
    }
  }
  for (std::size_t i = 0; i < nearest.size(); ++i) {
    EXPECT_LE(nearest[i], tolerance_mm) << "point " << i;
  }
}

// Near a corner the span's free end turns into it, sharper than the span's
// own points but no sharper than the input at the corner. With the corner
// allowance the span is a spline up to the corner; without it the pieces
// next to the corner stay G1. Both ways inside the band, by independent code.
TEST(SpanMethod, AFreeEndMayTurnIntoItsCornerAsSharplyAsTheInput) {
  const G1Run run = ButterflyCornerRun(110, 40);
  const auto fit = [&](double zone) {
    FitPipelineOptions o;
    o.tolerance_mm = 0.01;
    o.span.corner_zone_segments = zone;
    // Span ends along their least-squares tangents, free where that fails:
    // the corner legs' tangents leave no end free here.
    o.span.end_tangents = SpanEndTangent::kLeastSquares;
    // The zone alone: no second ratio below the run's sharpest vertex, and
    // no deeper halving of the too-sharp pieces next to the corner.
    o.span.max_curvature_ratio_below_run_max = o.span.max_curvature_ratio;
    o.span.max_splits_inside_band = o.span.max_splits;
    const auto fitter = MakeFitter(o.fitter, o.C2FitOptions());
    return FitRun(run, o, *fitter);
  };
  const auto g1_moves = [](const RunFitResult& r) {
    std::size_t n = 0;
    for (const FittedPiece& p : r.pieces) {
      if (p.kind == FittedPiece::Kind::kPolyline) n += p.last_point - p.first_point;
    }
    return n;
  };
  const RunFitResult without = fit(0.0);
  const RunFitResult with = fit(1.0);
  std::string notes;
  for (const std::string& n : without.notes) notes += n + "\n";
  EXPECT_GE(g1_moves(without), 20u) << notes;
  EXPECT_LT(with.stats.span_rejected_curvature, without.stats.span_rejected_curvature);
  EXPECT_LE(g1_moves(with) * 4, g1_moves(without));
  ExpectInsideAndNoSharperThanTheInput(run, with, 0.01);
}

// The output's turning angle where piece i of `fit` meets piece i + 1.
double JointTurn(const RunFitResult& fit, std::size_t i) {
  const BSplineCurve& in = fit.pieces[i].curve;
  const BSplineCurve& out = fit.pieces[i + 1].curve;
  Eigen::Vector3d din[2], dout[2];
  in.EvaluateDerivatives(in.EndParameter(), 1, din);
  out.EvaluateDerivatives(out.StartParameter(), 1, dout);
  return std::acos(std::clamp(din[1].normalized().dot(dout[1].normalized()), -1.0, 1.0));
}

// The output's turning angle at the joint of the pieces that meet at input
// point `corner`, with the span ends directed by `rule`.
double OutputTurnAt(const G1Run& run, std::size_t corner, SpanEndTangent rule) {
  FitPipelineOptions o;
  o.tolerance_mm = 0.01;
  o.span.end_tangents = rule;
  const auto fitter = MakeFitter(o.fitter, o.C2FitOptions());
  const RunFitResult fit = FitRun(run, o, *fitter);
  ExpectInsideAndNoSharperThanTheInput(run, fit, 0.01);
  for (std::size_t i = 0; i + 1 < fit.pieces.size(); ++i) {
    if (fit.pieces[i].last_point != corner) continue;
    EXPECT_TRUE(fit.pieces[i].curve.degree == 3 || fit.pieces[i + 1].curve.degree == 3)
        << "both sides kept as G1";
    return JointTurn(fit, i);
  }
  ADD_FAILURE() << "no joint at the corner";
  return 0.0;
}

double InputTurnAt(const G1Run& run, std::size_t corner) {
  const std::vector<Eigen::Vector3d>& p = run.points_mm;
  return std::acos(
      (p[corner] - p[corner - 1]).normalized().dot((p[corner + 1] - p[corner]).normalized()));
}

// Two clockwise arcs (radius 3 mm, chords of 0.15 mm) meeting at a 60
// degree left turn: each chord beside the corner is rotated by half its
// turning angle towards the other side, so the input turns 60 deg less one
// chord's turning (0.05 rad), while the arcs' own tangents turn the full 60.
G1Run ArcsMeetingAtACorner(std::size_t points_per_side) {
  constexpr double kRadius = 3.0, kChord = 0.15, kTurn = M_PI / 3.0;
  const auto arc = [&](double s) {
    return Eigen::Vector3d(kRadius * std::sin(s / kRadius), kRadius * (std::cos(s / kRadius) - 1.0),
                           0.0);
  };
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(kTurn, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  G1Run run;
  const int n = static_cast<int>(points_per_side);
  for (int i = -n; i <= 0; ++i) run.points_mm.push_back(arc(i * kChord));
  for (int i = 1; i <= n; ++i) run.points_mm.push_back(turn * arc(i * kChord));
  run.feed_mm_per_min.assign(run.points_mm.size() - 1, 1000.0);
  return run;
}

// A corner is met as the input meets it or more gently (a sharper turn is a
// slower corner). Along the corner's own legs the output turns by the
// input's angle. Least-squares tangents of the end points estimate the
// curve's own tangents: gentler than the input at the butterfly's corner
// (one side of it kept as G1), sharper between the two arcs (both cubic);
// legs_where_sharper turns neither sharper than the input.
TEST(SpanMethod, ACornerIsTurnedNoSharperThanTheInputTurnsIt) {
  const G1Run butterfly = ButterflyCornerRun(110, 40);
  const double butterfly_turn = InputTurnAt(butterfly, 110);
  ASSERT_GT(butterfly_turn, 1.0);  // 66 degrees
  EXPECT_NEAR(OutputTurnAt(butterfly, 110, SpanEndTangent::kCornerLegs), butterfly_turn, 1e-6);
  EXPECT_LT(OutputTurnAt(butterfly, 110, SpanEndTangent::kLeastSquares), butterfly_turn - 1e-3);
  EXPECT_LE(OutputTurnAt(butterfly, 110, SpanEndTangent::kLegsWhereSharper), butterfly_turn + 1e-6);

  const G1Run arcs = ArcsMeetingAtACorner(40);
  const double arcs_turn = InputTurnAt(arcs, 40);
  EXPECT_NEAR(arcs_turn, M_PI / 3.0 - 0.05, 1e-3);
  EXPECT_NEAR(OutputTurnAt(arcs, 40, SpanEndTangent::kCornerLegs), arcs_turn, 1e-6);
  EXPECT_GT(OutputTurnAt(arcs, 40, SpanEndTangent::kLeastSquares), arcs_turn + 0.02);
  EXPECT_NEAR(OutputTurnAt(arcs, 40, SpanEndTangent::kLegsWhereSharper), arcs_turn, 1e-6);
}

// The arcs of ArcsMeetingAtACorner, 120 degrees apart, joined by one move of
// `move_mm` at half the turn: corners of 60 degrees at both of its ends.
G1Run ArcsAroundASingleMove(std::size_t points_per_side, double move_mm) {
  constexpr double kRadius = 3.0, kChord = 0.15;
  const auto arc = [&](double s) {
    return Eigen::Vector3d(kRadius * std::sin(s / kRadius), kRadius * (std::cos(s / kRadius) - 1.0),
                           0.0);
  };
  const auto turn = [](double rad) {
    return Eigen::AngleAxisd(rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  };
  G1Run run;
  const int n = static_cast<int>(points_per_side);
  for (int i = -n; i <= 0; ++i) run.points_mm.push_back(arc(i * kChord));
  const Eigen::Vector3d move_end = turn(M_PI / 3.0) * Eigen::Vector3d(move_mm, 0.0, 0.0);
  for (int i = 0; i <= n; ++i) run.points_mm.push_back(move_end + turn(2.0 * M_PI / 3.0) * arc(i * kChord));
  run.feed_mm_per_min.assign(run.points_mm.size() - 1, 1000.0);
  return run;
}

// legs_where_sharper takes the leg of the arc after the single move (the
// least-squares tangent turns away from the move more than the leg does),
// unless the move is shorter than leg_min_neighbour_move_ratio times the leg.
TEST(SpanMethod, NoLegIsTakenBesideAMicroMove) {
  const auto start_tangent = [](double move_mm, double ratio, SpanEndTangent rule) {
    const G1Run run = ArcsAroundASingleMove(40, move_mm);
    FitPipelineOptions o;
    o.tolerance_mm = 0.01;
    o.span.end_tangents = rule;
    o.span.leg_min_neighbour_move_ratio = ratio;
    const RunPlan plan = PlanRun(run, o);
    const std::vector<Eigen::Vector3d>& all = plan.pre.reduced_points;
    EXPECT_EQ(all.size(), run.points_mm.size());
    const auto after_move = std::find_if(plan.spans.begin(), plan.spans.end(),
                                         [](const RunPlan::Span& s) { return s.first_point == 41; });
    EXPECT_TRUE(after_move != plan.spans.end() && after_move != plan.spans.begin() &&
                (after_move - 1)->first_point == 40)
        << "the single move is not a span of its own";
    if (after_move == plan.spans.end()) return Eigen::Vector3d(Eigen::Vector3d::Zero());
    std::optional<Eigen::Vector3d> start, end;
    SpanEndTangents(plan, *after_move, o, &start, &end);
    EXPECT_TRUE(start.has_value());
    return start.value_or(Eigen::Vector3d::Zero());
  };
  const G1Run micro = ArcsAroundASingleMove(40, 0.02);
  const Eigen::Vector3d leg = (micro.points_mm[42] - micro.points_mm[41]).normalized();
  const Eigen::Vector3d least_squares = start_tangent(0.02, 0.5, SpanEndTangent::kLeastSquares);
  ASSERT_GT(std::acos(std::min(1.0, least_squares.dot(leg))), 0.01);
  EXPECT_LT((start_tangent(0.02, 0.5, SpanEndTangent::kLegsWhereSharper) - least_squares).norm(), 1e-12);
  EXPECT_LT((start_tangent(0.02, 0.0, SpanEndTangent::kLegsWhereSharper) - leg).norm(), 1e-12);
  // A move as long as the leg: the leg.
  const G1Run full = ArcsAroundASingleMove(40, 0.15);
  const Eigen::Vector3d full_leg = (full.points_mm[42] - full.points_mm[41]).normalized();
  EXPECT_LT((start_tangent(0.15, 0.5, SpanEndTangent::kLegsWhereSharper) - full_leg).norm(), 1e-12);
}

// A span fit sharper than 3 x its own points is accepted up to 5 x while it
// stays below the run's sharpest vertex; the path then turns nowhere
// sharper than the input does (checked on dense samples), and holds the band
// both ways.
TEST(SpanMethod, ASharperFitIsAcceptedWhileBelowTheRunsSharpestVertex) {
  // The first 800 moves of the insole finishing pass (real CAM data), at
  // about 2 eps of its chordal tolerance.
  Program program;
  const Status read = ReadProgramFile(
      std::string(TPFIT_DATA_DIR) + "/gcode/gsender_insole_surface_finish.gcode", &program);
  ASSERT_TRUE(read.ok()) << read.message();
  ASSERT_FALSE(program.toolpath.runs.empty());
  G1Run run = program.toolpath.runs[0];
  ASSERT_GT(run.points_mm.size(), 801u);
  run.points_mm.resize(801);
  run.feed_mm_per_min.resize(800);
  const auto fit = [&](double below_run_max) {
    FitPipelineOptions o;
    o.tolerance_mm = 0.067;
    o.span.max_curvature_ratio_below_run_max = below_run_max;
    const auto fitter = MakeFitter(o.fitter, o.C2FitOptions());
    return FitRun(run, o, *fitter);
  };
  const RunFitResult strict = fit(3.0);
  const RunFitResult relaxed = fit(5.0);
  EXPECT_LT(relaxed.stats.span_rejected_curvature, strict.stats.span_rejected_curvature);
  ExpectInsideAndNoSharperThanTheInput(run, relaxed, 0.067);
}

// True when the curve, sampled densely, somewhere runs against every input
// segment within the tolerance of it (brute force over all segments; the
// pipeline's own check searches a box tree at 16 samples a knot span).
bool RunsBackwardsForTest(const BSplineCurve& c, const std::vector<Eigen::Vector3d>& p,
                          double tolerance_mm) {
  Eigen::Vector3d d[2];
  for (int i = 0; i <= 20000; ++i) {
    const double u = c.StartParameter() + (c.EndParameter() - c.StartParameter()) * i / 2e4;
    c.EvaluateDerivatives(u, 1, d);
    bool forward = false;
    for (std::size_t s = 0; s + 1 < p.size() && !forward; ++s) {
      forward = (p[s + 1] - p[s]).dot(d[1]) > 0.0 &&
                PointSegmentDistance(d[0], p[s], p[s + 1]) <= tolerance_mm * (1.0 + 1e-9);
    }
    if (!forward) return true;
  }
  return false;
}

// The span C2 fit as it was before tangent refits with per-point fairing
// became its default: point-distance (alternating) refits, no bend energy.
// The guards below were found on fits of that kind; they stay tested on
// them, since the default's own fits may not reproduce those cases.
void UsePointDistanceRefitsWithoutFairing(FitPipelineOptions* o) {
  o->span.c2_fit.fit.foot_point_mode = FootPointMode::kAlternating;
  o->span.c2_fit.fit.bend_weight = 0.0;
  o->span.c2_fit.weight_scaling = EnergyWeightScaling::kSimilarity;
}

// The G1 run of a bundled corpus file (data/gcode/`file`) through `mark`, at
// most `window` moves either side of it; empty when no run passes within 1 um.
G1Run CorpusRunThrough(const std::string& file, const Eigen::Vector3d& mark, std::size_t window) {
  Program program;
  const Status read = ReadProgramFile(std::string(TPFIT_DATA_DIR) + "/gcode/" + file, &program);
  CHECK(read.ok()) << read.message();
  G1Run run;
  for (const G1Run& r : program.toolpath.runs) {
    for (std::size_t i = 0; i < r.points_mm.size(); ++i) {
      if ((r.points_mm[i] - mark).norm() > 1e-3) continue;
      const std::size_t a = i > window ? i - window : 0;
      const std::size_t b = std::min(r.points_mm.size() - 1, i + window);
      run.points_mm.assign(r.points_mm.begin() + a, r.points_mm.begin() + b + 1);
      run.feed_mm_per_min.assign(r.feed_mm_per_min.begin() + a, r.feed_mm_per_min.begin() + b);
    }
  }
  return run;
}

// The G1 run of stellabee's raster finish (real CAM data, a quantised
// height field) through `mark`, at most 60 moves either side of it.
G1Run StellabeeRunThrough(const Eigen::Vector3d& mark) {
  return CorpusRunThrough("linuxcnc_stellabee_raster_finish_inch.ngc", mark, 60);
}

// Stellabee's raster over a quantised height field (real CAM data) near
// 2 eps: in the whole file at 0.1019 mm a span fit went forward, back by
// 0.38 mm and forward again inside the band where the input runs straight
// on. Without the check some fit of this run loops so; with it no piece
// runs backwards (by independent brute force) and the band holds both ways.
TEST(SpanMethod, NoFittedPieceRunsBackwardsInsideTheBand) {
  // The G1 run through (38.862, 7.5692, -5.45338) mm (34 points: arcs cut
  // the raster line).
  const G1Run run = StellabeeRunThrough(Eigen::Vector3d(38.862, 7.5692, -5.45338));
  ASSERT_GE(run.points_mm.size(), 20u);
  // Spline output (no chord share), at tolerances around 2 eps = 0.102 mm:
  // which of them makes a fit loop depends on the knots the search finds.
  int loose_backwards = 0;
  std::size_t rejected = 0;
  for (double tolerance : {0.08, 0.09, 0.1, 0.101916, 0.11, 0.12}) {
    const auto fit = [&](bool reject) {
      FitPipelineOptions o;
      o.tolerance_mm = tolerance;
      o.spline_output = true;
      o.span.reject_backtracking = reject;
      // Span ends along their least-squares tangents, as when the loop was
      // found: along the corner legs no fit loops here.
      o.span.end_tangents = SpanEndTangent::kLeastSquares;
      UsePointDistanceRefitsWithoutFairing(&o);
      // The curvature ceiling also rejects most loops (they turn sharply):
      // lifted here, so that the backtracking check alone stands guard.
      o.span.max_curvature_ratio = 1e6;
      o.span.max_curvature_ratio_below_run_max = 1e6;
      const auto fitter = MakeFitter(o.fitter, o.C2FitOptions());
      return FitRun(run, o, *fitter);
    };
    const auto backwards = [&](const RunFitResult& r) {
      int n = 0;
      for (const FittedPiece& p : r.pieces) {
        n += RunsBackwardsForTest(p.curve, run.points_mm, tolerance);
      }
      return n;
    };
    loose_backwards += backwards(fit(false));
    const RunFitResult checked = fit(true);
    rejected += checked.stats.span_rejected_backtracking;
    EXPECT_EQ(backwards(checked), 0) << tolerance;
    ExpectPiecesInsideBothWays(run, checked, tolerance, 20000);
  }
  EXPECT_GE(loose_backwards, 1);
  EXPECT_GE(rejected, 1u);
}

// The insole finishing pass (real CAM data), its fourth G1 run (279 points)
// at 2 eps: some of its halves lie inside the band but turn too sharply at
// the depth where plain misses stop. Halving those deeper fits more of the
// run as cubics, inside the band both ways; at 0.001 mm, where the fits
// miss the band itself, the deeper rule changes nothing.
TEST(SpanMethod, HalvesTooSharpInsideTheBandAreHalvedDeeperAndMissesAreNot) {
  Program program;
  const Status read = ReadProgramFile(
      std::string(TPFIT_DATA_DIR) + "/gcode/gsender_insole_surface_finish.gcode", &program);
  ASSERT_TRUE(read.ok()) << read.message();
  ASSERT_GT(program.toolpath.runs.size(), 3u);
  const G1Run& run = program.toolpath.runs[3];
  ASSERT_EQ(run.points_mm.size(), 279u);
  const auto fit = [&](double tolerance, int inside_band_depth) {
    FitPipelineOptions o;
    o.tolerance_mm = tolerance;
    o.spline_output = true;
    o.span.max_splits_inside_band = inside_band_depth;
    UsePointDistanceRefitsWithoutFairing(&o);
    const auto fitter = MakeFitter(o.fitter, o.C2FitOptions());
    return FitRun(run, o, *fitter);
  };
  const auto g1_moves = [](const RunFitResult& r) {
    std::size_t n = 0;
    for (const FittedPiece& p : r.pieces) {
      if (p.curve.degree == 1) n += p.curve.control_points.size() - 1;
    }
    return n;
  };
  const double tolerance = 0.0672512;  // 2 eps of the file
  const RunFitResult plain = fit(tolerance, 3);  // no deeper than span.max_splits
  const RunFitResult deeper = fit(tolerance, 5);
  EXPECT_LT(g1_moves(deeper), g1_moves(plain));
  EXPECT_GT(deeper.stats.soft_breaks, plain.stats.soft_breaks);
  ExpectPiecesInsideBothWays(run, deeper, tolerance, 4000);
  // Far below the file's CAM tolerance the fits miss the band: the same
  // halvings and the same pieces either way.
  const RunFitResult tight_plain = fit(0.001, 3);
  const RunFitResult tight_deeper = fit(0.001, 5);
  EXPECT_EQ(tight_deeper.stats.soft_breaks, tight_plain.stats.soft_breaks);
  EXPECT_EQ(tight_deeper.pieces.size(), tight_plain.pieces.size());
  EXPECT_EQ(g1_moves(tight_deeper), g1_moves(tight_plain));
}

// Insole's run 3 below the file's CAM tolerance: some halves of a span fit
// and others stay G1. Where a cubic half meets a G1 half inside a span (not
// at a corner), the cubic is re-fitted to leave along the G1 move: a
// tangent joint, not the kink between the cut's estimated tangent and that
// move. A cubic that cannot be re-fitted so is kept kinked and counted, or,
// with span.kinked_joint_to_g1, kept as G1 too, which leaves no kink at all.
// Both band directions hold, by independent code, and nothing is lost.
TEST(SpanMethod, ACubicHalfMeetsAHalfKeptAsG1Tangent) {
  Program program;
  const Status read = ReadProgramFile(
      std::string(TPFIT_DATA_DIR) + "/gcode/gsender_insole_surface_finish.gcode", &program);
  ASSERT_TRUE(read.ok()) << read.message();
  const G1Run& run = program.toolpath.runs.at(3);
  const double tolerance = 0.01;
  const double tangent = FitPipelineOptions().span.polyline_joint_angle_rad;
  const auto fit = [&](bool refit, bool to_g1) {
    FitPipelineOptions o;
    o.tolerance_mm = tolerance;
    o.spline_output = true;
    o.span.tangent_to_polyline = refit;
    o.span.kinked_joint_to_g1 = to_g1;
    // The joints as measured below, before hooked free ends were re-fitted
    // (that rule changes which of these spans are cubics).
    o.span.refit_hooked_free_ends = false;
    const auto fitter = MakeFitter(o.fitter, o.C2FitOptions());
    return FitRun(run, o, *fitter);
  };
  // Cubic / G1 joints that are not span ends: how many, how many of them
  // kinked (by more than `tangent` rad) and the largest kink.
  struct Joints {
    std::size_t count = 0, kinked = 0;
    double worst = 0.0;
  };
  const auto joints = [&](const RunFitResult& r) {
    Joints j;
    const std::vector<std::size_t>& ends = r.hbp_indices;
    for (std::size_t i = 0; i + 1 < r.pieces.size(); ++i) {
      const FittedPiece& a = r.pieces[i];
      const FittedPiece& b = r.pieces[i + 1];
      if ((a.curve.degree == 1) == (b.curve.degree == 1)) continue;
      if (std::find(ends.begin(), ends.end(), a.last_point) != ends.end()) continue;
      const Eigen::Vector3d ta = NumericEndDirection(a.curve, true);
      const Eigen::Vector3d tb = NumericEndDirection(b.curve, false);
      const double kink = std::acos(std::clamp(ta.dot(tb), -1.0, 1.0));
      ++j.count;
      if (kink > tangent) ++j.kinked;
      j.worst = std::max(j.worst, kink);
    }
    return j;
  };
  // Measured: without the re-fits 4 such joints, all kinked, the worst by
  // 0.064 rad (3.7 deg); by default 3 re-fitted tangent (1.4e-7 rad) and 1
  // kept kinked; kept as G1 instead, 3 joints, none kinked.
  const Joints before = joints(fit(false, false));
  EXPECT_GE(before.kinked, 1u);
  EXPECT_GT(before.worst, 0.03);
  const RunFitResult kept = fit(true, false);
  const Joints kept_joints = joints(kept);
  EXPECT_GE(kept.stats.span_joint_refits, 1u);
  EXPECT_LT(kept_joints.kinked, before.kinked);
  EXPECT_EQ(kept_joints.kinked, kept.stats.span_joint_kinks_kept);
  const RunFitResult g1 = fit(true, true);
  const Joints g1_joints = joints(g1);
  EXPECT_GE(g1_joints.count, 1u);
  EXPECT_EQ(g1_joints.kinked, 0u);
  EXPECT_LE(g1_joints.worst, tangent);
  EXPECT_EQ(g1.stats.span_joint_kinks_kept, 0u);
  for (const RunFitResult* r : {&kept, &g1}) {
    ExpectPiecesInsideBothWays(run, *r, tolerance, 4000);
    // Nothing lost: the pieces cover the run's points end to end.
    ASSERT_FALSE(r->pieces.empty());
    EXPECT_EQ(r->pieces.front().first_point, 0u);
    EXPECT_EQ(r->pieces.back().last_point, run.points_mm.size() - 1);
    for (std::size_t i = 0; i + 1 < r->pieces.size(); ++i) {
      EXPECT_EQ(r->pieces[i].last_point, r->pieces[i + 1].first_point);
    }
  }
}

// The butterfly (2,574 CAM chords at 0.01 mm, spline output): the
// tangent-distance refits judge each knot vector nearer its foot-point
// optimum, so the knot search keeps fewer control points than with
// point-distance refits, inside the band both ways (independent code).
// Measured without fairing, tangential weight 0.1: 412 against 502 control
// points. The default (tangential weight 0.5, per-point bend energy) keeps
// fewer than the point-distance fit without fairing: 406 against 502.
TEST(SpanMethod, TangentDistanceRefitsKeepFewerControlPointsOnTheButterfly) {
  G1Run run;
  run.points_mm = ButterflyPoints();
  run.feed_mm_per_min.assign(run.points_mm.size() - 1, 1000.0);
  const auto fit = [&](FootPointMode mode) {
    FitPipelineOptions o;
    o.tolerance_mm = 0.01;
    o.spline_output = true;
    UsePointDistanceRefitsWithoutFairing(&o);
    o.span.c2_fit.fit.foot_point_mode = mode;
    o.span.c2_fit.fit.tangential_weight = 0.1;
    const auto fitter = MakeFitter(o.fitter, o.C2FitOptions());
    return FitRun(run, o, *fitter);
  };
  const auto fit_default = [&] {
    FitPipelineOptions o;
    o.tolerance_mm = 0.01;
    o.spline_output = true;
    const auto fitter = MakeFitter(o.fitter, o.C2FitOptions());
    return FitRun(run, o, *fitter);
  };
  const auto control_points = [](const RunFitResult& r) {
    std::size_t n = 0;
    for (const FittedPiece& p : r.pieces) {
      if (p.curve.degree == 3) n += p.curve.control_points.size();
    }
    return n;
  };
  const RunFitResult tangent = fit(FootPointMode::kTangentDistance);
  const RunFitResult point = fit(FootPointMode::kAlternating);
  EXPECT_LT(control_points(tangent) * 10, control_points(point) * 9)
      << control_points(tangent) << " vs " << control_points(point);
  ExpectPiecesInsideBothWays(run, tangent, 0.01, 20000);
  const RunFitResult by_default = fit_default();
  EXPECT_LT(control_points(by_default) * 20, control_points(point) * 19)
      << control_points(by_default) << " vs " << control_points(point);
  ExpectPiecesInsideBothWays(run, by_default, 0.01, 20000);
}

// The position of `point` in the run (within 1 um); the run's size when absent.
std::size_t IndexOfPoint(const G1Run& run, const Eigen::Vector3d& point) {
  std::size_t i = 0;
  while (i < run.points_mm.size() && (run.points_mm[i] - point).norm() > 1e-3) ++i;
  return i;
}

// The default fit at `tolerance_mm`, hooked free ends re-fitted or not.
RunFitResult FitWithHookRefit(const G1Run& run, double tolerance_mm, bool refit) {
  FitPipelineOptions o;
  o.tolerance_mm = tolerance_mm;
  o.span.refit_hooked_free_ends = refit;
  const auto fitter = MakeFitter(o.fitter, o.C2FitOptions());
  return FitRun(run, o, *fitter);
}

// Cameo's relief raster (real CAM data) at 2 eps: the span ending at a 42
// deg corner failed along its end tangent and was fitted with its end free;
// that end hooked inside the band and arrived turned 96 deg from the move
// after the corner in the whole file, 51 deg in this window of it. Fitted
// again along its leg, it turns the corner no sharper than the input; both
// ways inside the band, by independent code.
TEST(SpanMethod, AFreeEndThatHooksAtACornerIsFittedAgainAlongItsLeg) {
  const Eigen::Vector3d corner(42.75, -1.203, -5.529);
  const G1Run run = CorpusRunThrough("camotics_cameo_relief_raster.nc", corner, 80);
  ASSERT_GT(run.points_mm.size(), 100u);
  const std::size_t k = IndexOfPoint(run, corner);
  ASSERT_LT(k + 1, run.points_mm.size());
  const std::vector<Eigen::Vector3d>& p = run.points_mm;
  const Eigen::Vector3d across = (p[k + 1] - p[k]).normalized();
  const double input_turn = InputTurnAt(run, k);
  // The turn from the arriving cubic's end direction to the move after the
  // corner.
  const auto arrival_turn = [&](const RunFitResult& r) {
    for (const FittedPiece& piece : r.pieces) {
      if (piece.last_point != k) continue;
      EXPECT_EQ(piece.curve.degree, 3) << "the span before the corner is not a cubic";
      Eigen::Vector3d d[2];
      piece.curve.EvaluateDerivatives(piece.curve.EndParameter(), 1, d);
      return std::acos(std::clamp(d[1].normalized().dot(across), -1.0, 1.0));
    }
    ADD_FAILURE() << "no piece ends at the corner";
    return 0.0;
  };
  const RunFitResult hooked = FitWithHookRefit(run, 0.114, false);
  const RunFitResult straightened = FitWithHookRefit(run, 0.114, true);
  ASSERT_NEAR(input_turn, 0.733, 0.01);  // 42 deg
  EXPECT_GT(arrival_turn(hooked), input_turn + 0.1);
  EXPECT_LE(arrival_turn(straightened), input_turn + 1e-3);
  EXPECT_GE(straightened.stats.span_hooks_straightened, 1u);
  EXPECT_EQ(hooked.stats.span_hooks_straightened, 0u);
  ExpectPiecesInsideBothWays(run, straightened, 0.114, 20000);
}

// Tiger's relief raster (real CAM data) at 2 eps: a four-move span between
// corners fitted with a free end hooked at its corner, and re-fitted along
// the leg missed. Its cubic has as many control points as the span has
// moves, so it saves no blocks: the span is kept as its G1 moves, which turn
// as the input does, where the hooked cubic turned sharper.
TEST(SpanMethod, AHookedCubicWithNoFewerControlPointsThanMovesIsKeptAsG1) {
  const Eigen::Vector3d start(28.167, 39.167, -9.277), end(26.833, 39.167, -10.0);
  const G1Run run = CorpusRunThrough("camotics_tiger_relief_raster.nc", start, 80);
  ASSERT_GT(run.points_mm.size(), 100u);
  const std::size_t a = IndexOfPoint(run, start), b = IndexOfPoint(run, end);
  ASSERT_EQ(b, a + 4);
  // The largest excess, over the span's two ends, of the output's turn over
  // the input's turn there.
  const auto end_excess = [&](const RunFitResult& r) {
    double excess = -1.0;
    for (std::size_t i = 0; i + 1 < r.pieces.size(); ++i) {
      const std::size_t k = r.pieces[i].last_point;
      if (k != a && k != b) continue;
      excess = std::max(excess, JointTurn(r, i) - InputTurnAt(run, k));
    }
    return excess;
  };
  const auto piece_from = [](const RunFitResult& r, std::size_t first) -> const FittedPiece* {
    for (const FittedPiece& p : r.pieces) {
      if (p.first_point == first) return &p;
    }
    return nullptr;
  };
  const RunFitResult hooked = FitWithHookRefit(run, 0.0177, false);
  const RunFitResult kept_g1 = FitWithHookRefit(run, 0.0177, true);
  const FittedPiece* before = piece_from(hooked, a);
  const FittedPiece* after = piece_from(kept_g1, a);
  ASSERT_TRUE(before != nullptr && after != nullptr);
  EXPECT_EQ(before->kind, FittedPiece::Kind::kSubsection);
  EXPECT_GE(before->curve.control_points.size(), b - a);
  EXPECT_GT(end_excess(hooked), 0.05);
  EXPECT_EQ(after->kind, FittedPiece::Kind::kPolyline);
  EXPECT_EQ(after->last_point, b);
  EXPECT_LE(end_excess(kept_g1), 1e-9);
  EXPECT_GE(kept_g1.stats.span_hooks_to_g1, 1u);
  ExpectPiecesInsideBothWays(run, kept_g1, 0.0177, 20000);
}

}  // namespace

}  // namespace tpfit
