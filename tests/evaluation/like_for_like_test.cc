// The two sides of a before/after comparison are judged by one estimator:
// the same curve given as G01 points, as a spline, as a degree-1 fallback or
// as printed chords must give the same numbers.

#include <gtest/gtest.h>

#include <cmath>

#include "evaluation/path_evaluation.h"
#include "evaluation/station_sampling.h"
#include "geometry/test_bspline_curves.h"
#include "geometry/test_curves.h"

namespace tpfit {
namespace {

constexpr double kRadius = 5.0;
constexpr double kG01SpacingMm = 0.2;
// The printed g1 dialect: chords within 20 % of a 0.01 mm tolerance, printed
// with 4 decimals.
constexpr double kChordSagittaMm = 0.002;
constexpr double kPrintedStepMm = 1e-4;
// Bounds on the station curvature of each form of the circle, relative to
// 1/R: G01 points and spline stations lie on the circle (round-off only);
// printed chords carry the 5e-5 mm rounding, which moves a three-point
// curvature by about 4 * 5e-5 / chord^2 = 2.5 % at most, 1 % on the mean.
constexpr double kExactRelTol = 1e-6;
constexpr double kSplineRelTol = 1e-4;
constexpr double kPrintedMaxRelTol = 0.05;
constexpr double kPrintedMeanRelTol = 0.01;

ToolPath PathOf(const Polyline& points) {
  ToolPath path;
  G1Run run;
  run.points_mm = points;
  run.feed_mm_per_min.assign(points.size() - 1, 1200.0);
  path.runs.push_back(run);
  return path;
}

EvaluationOptions WithSpacing(double h) {
  EvaluationOptions o;
  o.station_spacing_mm = h;
  return o;
}

double Round(double v) { return std::round(v / kPrintedStepMm) * kPrintedStepMm; }

// Chords of the circle within kChordSagittaMm, printed, about a generic centre.
Polyline PrintedChords(const Eigen::Vector3d& centre) {
  const double step = 2.0 * std::acos(1.0 - kChordSagittaMm / kRadius);
  const int n = static_cast<int>(std::ceil(2 * M_PI / step));
  Polyline p;
  for (int i = 0; i <= n; ++i) {
    const double t = 2 * M_PI * i / n;
    p.emplace_back(Round(centre.x() + kRadius * std::cos(t)), Round(centre.y() + kRadius * std::sin(t)),
                   Round(centre.z()));
  }
  return p;
}

// Largest |k R - 1| over the defined stations, and |mean k R - 1|.
void CurvatureErrors(const PathEvaluation& e, double* max_rel, double* mean_rel) {
  *max_rel = 0.0;
  for (double k : e.runs[0].samples.curvature_per_mm) {
    if (std::isfinite(k)) *max_rel = std::max(*max_rel, std::abs(k * kRadius - 1.0));
  }
  *mean_rel = std::abs(e.total.mean_curvature_per_mm * kRadius - 1.0);
}

TEST(LikeForLike, CircleAsG01SplineAndPrintedChordsHasOneCurvature) {
  const int points = PointCountForSpacing(kRadius * 2 * M_PI, kG01SpacingMm);
  const Polyline circle = CircleArc(kRadius, 2 * M_PI, points).points;
  const PathEvaluation g01 = EvaluateToolPath(PathOf(circle), EvaluationOptions(), MachineLimits());
  // The output side is seen at the input's spacing (its chord), as tpfit fit does.
  const double h = g01.station_spacing_mm;
  EXPECT_NEAR(h, (circle[1] - circle[0]).norm(), 1e-12);
  const PathEvaluation spline =
      EvaluateSplinePath({{BezierCircle(kRadius, 64), 1200.0, 0}}, WithSpacing(h), MachineLimits());
  const Eigen::Vector3d centre(37.12345, -12.5, 3.0);
  const PathEvaluation chords =
      EvaluateToolPath(PathOf(PrintedChords(centre)), WithSpacing(h), MachineLimits());
  double max_rel = 0.0, mean_rel = 0.0;
  CurvatureErrors(g01, &max_rel, &mean_rel);
  EXPECT_LT(max_rel, kExactRelTol);
  // Stations are equally spaced in arc length only up to the arc-length
  // table (1/8 of h), which the three-point estimate sees in second order.
  CurvatureErrors(spline, &max_rel, &mean_rel);
  EXPECT_LT(max_rel, kSplineRelTol);
  EXPECT_LT(mean_rel, kSplineRelTol);
  CurvatureErrors(chords, &max_rel, &mean_rel);
  EXPECT_LT(max_rel, kPrintedMaxRelTol);
  EXPECT_LT(mean_rel, kPrintedMeanRelTol);
  // The analytic column of the spline is the labelled second opinion.
  EXPECT_NEAR(spline.analytic_total.max_curvature_per_mm * kRadius, 1.0, kExactRelTol);
  // None of the three is a corner or an inflexion. The exact two have no C2
  // break either; the printed chords' rounding noise is a curvature ripple
  // of about 2 %, whose local peaks the purely relative C2 rule may flag.
  for (const PathEvaluation* e : {&g01, &spline, &chords}) {
    EXPECT_EQ(e->total.num_corners, 0u);
    EXPECT_EQ(e->total.num_inflexions_math, 0u);
  }
  EXPECT_EQ(g01.total.num_c2_discontinuities, 0u);
  EXPECT_EQ(spline.total.num_c2_discontinuities, 0u);
}

// Two legs meeting at (10, 0, 0) with a 60 degree turn, points every 0.5 mm.
Polyline Bend() {
  Polyline p = StraightLine({0, 0, 0}, {10, 0, 0}, 21).points;
  const Eigen::Vector3d dir(std::cos(M_PI / 3), std::sin(M_PI / 3), 0);
  for (int i = 1; i <= 20; ++i) p.push_back(p[20] + 0.5 * i * dir);
  return p;
}

BSplineCurve Degree1(const Polyline& points) { return BSplineFromControlPoints(points, 1); }

TEST(LikeForLike, PolylineCornerIsACornerFromTheInputAndFromAFallback) {
  const Polyline bend = Bend();
  const PathEvaluation input = EvaluateToolPath(PathOf(bend), EvaluationOptions(), MachineLimits());
  const PathEvaluation fallback =
      EvaluateSplinePath({{Degree1(bend), 1200.0, 0}}, WithSpacing(input.station_spacing_mm), MachineLimits());
  EXPECT_EQ(input.total.num_corners, 1u);
  EXPECT_EQ(fallback.total.num_corners, 1u);
  // Same stations, same estimator: the kink scores the same curvature on
  // both sides (the analytic value of a degree-1 piece is 0 there).
  EXPECT_GT(input.total.max_curvature_per_mm, 1.0);
  EXPECT_NEAR(fallback.total.max_curvature_per_mm, input.total.max_curvature_per_mm, 1e-9);
  EXPECT_NEAR(fallback.total.integral_abs_dkds_per_mm, input.total.integral_abs_dkds_per_mm, 1e-9);
  EXPECT_EQ(fallback.analytic_total.max_curvature_per_mm, 0.0);
  EXPECT_EQ(fallback.total.num_points, input.total.num_points);

  // A cubic leg joined to a degree-1 leg: the joint is a station like any
  // other and the corner is found there.
  const BSplineCurve cubic_leg = BSplineFromControlPoints({{0, 0, 0}, {3, 0, 0}, {7, 0, 0}, {10, 0, 0}});
  const Polyline second(bend.begin() + 20, bend.end());
  const PathEvaluation joint = EvaluateSplinePath(
      {{cubic_leg, 1200.0, 0}, {Degree1(second), 1200.0, 0}}, WithSpacing(0.5), MachineLimits());
  ASSERT_EQ(joint.total.num_corners, 1u);
  for (std::size_t i = 0; i < joint.runs[0].flags.size(); ++i) {
    if (joint.runs[0].flags[i] & kFeatureCorner) {
      EXPECT_NEAR((joint.runs[0].samples.points_mm[i] - bend[20]).norm(), 0.0, 1e-12);
    }
  }
}

TEST(LikeForLike, HardBreaksArePassedThroughAsCornersOnBothSides) {
  // A smooth arc with one hard break in the middle (say a feed change): no
  // turning-angle corner, so only the passed-in break is a corner.
  const Polyline arc = CircleArc(kRadius, 2.0, 51).points;
  const std::vector<std::vector<std::size_t>> by_index = {{25}};
  const PathEvaluation input = EvaluateToolPath(PathOf(arc), EvaluationOptions(), MachineLimits(), &by_index);
  const std::vector<std::vector<Eigen::Vector3d>> by_position = {{arc[25]}};
  // The output keeps the break exactly, as the end of one piece.
  const Polyline first(arc.begin(), arc.begin() + 26), second(arc.begin() + 25, arc.end());
  const PathEvaluation output = EvaluateSplinePath({{Degree1(first), 1200.0, 0}, {Degree1(second), 1200.0, 0}},
                                                   WithSpacing(input.station_spacing_mm), MachineLimits(),
                                                   "", nullptr, &by_position);
  for (const PathEvaluation* e : {&input, &output}) {
    EXPECT_EQ(e->total.num_hard_breaks, 1u);
    EXPECT_EQ(e->total.num_corners, 1u);
  }
  for (std::size_t i = 0; i < output.runs[0].flags.size(); ++i) {
    if (output.runs[0].flags[i] & kFeatureHardBreak) {
      EXPECT_LT((output.runs[0].samples.points_mm[i] - arc[25]).norm(), EvaluationOptions().merge_distance_mm);
    }
  }
}

TEST(StationSampling, LongSegmentsGetNewPointsAndVerticesStay) {
  StationRule rule;
  rule.spacing_mm = 0.2;
  const Polyline p = {{0, 0, 0}, {20, 0, 0}, {20.2, 0.05, 0}, {20.4, 0.2, 0}};
  const Stations st = PolylineStations(p, rule);
  // 20 mm > 4 h: split into 100 steps of h; the short segments stay whole.
  ASSERT_EQ(st.points_mm.size(), 100u + 3u);
  for (std::size_t j = 0; j < p.size(); ++j) {
    EXPECT_EQ(st.points_mm[st.vertex_station[j]], p[j]) << j;
  }
  EXPECT_EQ(st.vertex_station[1], 100u);
  for (std::size_t i = 1; i <= 100; ++i) {
    EXPECT_NEAR((st.points_mm[i] - st.points_mm[i - 1]).norm(), rule.spacing_mm, 1e-12);
  }
  EXPECT_EQ(st.source_index[50], 0u);  // an inserted point names the vertex before it
}

TEST(StationSampling, CurveStationsAreEquallySpacedAndJoinsAppearOnce) {
  StationRule rule;
  rule.spacing_mm = 0.3;
  const BSplineCurve a = WavyTestCurve();
  const BSplineCurve b = BSplineFromControlPoints(
      {a.control_points.back(), a.control_points.back() + Eigen::Vector3d(1, 2, 0),
       a.control_points.back() + Eigen::Vector3d(3, 2, 1)},
      /*degree=*/2);
  const Stations st = CurveStations({a, b}, rule);
  std::size_t joins = 0;
  for (std::size_t i = 1; i < st.points_mm.size(); ++i) {
    const double gap = (st.points_mm[i] - st.points_mm[i - 1]).norm();
    // Equal steps of L / round(L / h): within h/2 of h for any curve longer
    // than h/2 (both are longer than 1.5 h, so within h/4 here), chords a
    // little shorter than the arcs.
    EXPECT_LE(gap, 1.25 * rule.spacing_mm * (1 + 1e-3)) << i;
    EXPECT_GT(gap, 0.7 * rule.spacing_mm) << i;
    if (st.source_index[i] != st.source_index[i - 1]) ++joins;
  }
  EXPECT_EQ(joins, 1u);
  EXPECT_EQ(st.points_mm.front(), a.Evaluate(a.StartParameter()));
  EXPECT_NEAR((st.points_mm.back() - b.Evaluate(b.EndParameter())).norm(), 0.0, 1e-12);
}

// A curve gets the station count nearest to L / h, not the next one up: a
// spline replacing G01 moves of length h is then seen at the input's own
// resolution. A straight cubic 2.3 h long gets 2 steps (ceil: 3, of 0.77 h):
// of 1.15 h each where its join is not a corner; next to a corner the
// station sits at h from it (the finite-difference curvature there, 2 sin(phi)
// over the neighbours' chord, is then the corner's at moves of h).
TEST(StationSampling, ACurveGetsTheStepCountNearestToItsLengthOverH) {
  StationRule rule;
  rule.spacing_mm = 0.15;
  StationRule no_corners = rule;
  no_corners.corner_angle_rad = M_PI;
  const Eigen::Vector3d corner(0.345, 0, 0);
  const BSplineCurve in = BSplineFromControlPoints(
      {Eigen::Vector3d::Zero(), corner / 3, 2 * corner / 3, corner}, /*degree=*/3);
  const Eigen::Vector3d out_end = corner + Eigen::Vector3d(0, 0.345, 0);
  const BSplineCurve out = BSplineFromControlPoints(
      {corner, corner + (out_end - corner) / 3, corner + 2 * (out_end - corner) / 3, out_end},
      /*degree=*/3);
  const Stations st = CurveStations({in, out}, no_corners);
  ASSERT_EQ(st.points_mm.size(), 5u);  // 2 steps a piece, the join once
  EXPECT_NEAR((st.points_mm[1] - Eigen::Vector3d(0.1725, 0, 0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((st.points_mm[2] - corner).norm(), 0.0, 1e-12);
  const Stations at_corner = CurveStations({in, out}, rule);
  ASSERT_EQ(at_corner.points_mm.size(), 5u);
  EXPECT_NEAR((at_corner.points_mm[1] - Eigen::Vector3d(0.195, 0, 0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((at_corner.points_mm[3] - Eigen::Vector3d(0.345, 0.15, 0)).norm(), 0.0, 1e-9);
  const Stations one = CurveStations({in}, [] {
    StationRule r;
    r.spacing_mm = 0.5;  // L / h = 0.69: one step
    return r;
  }());
  EXPECT_EQ(one.points_mm.size(), 2u);
}

// With a chordal tolerance eps the steps on a circle of radius R are the
// chord a CAM system would use, sqrt(8 eps R), where that is shorter than h,
// and h where it is not.
TEST(StationSampling, ACurvesStepsShortenToTheChordOfTheChordalTolerance) {
  const BSplineCurve circle = BezierCircle(kRadius, 64);
  StationRule rule;
  rule.spacing_mm = 1.0;
  rule.chordal_tolerance_mm = 0.001;
  const double chord = std::sqrt(8.0 * rule.chordal_tolerance_mm * kRadius);  // 0.2 mm
  const auto gaps_within = [](const Stations& st, double lo, double hi) {
    for (std::size_t i = 1; i < st.points_mm.size(); ++i) {
      const double gap = (st.points_mm[i] - st.points_mm[i - 1]).norm();
      if (gap < lo || gap > hi) return false;
    }
    return st.points_mm.size() > 2;
  };
  EXPECT_TRUE(gaps_within(CurveStations({circle}, rule), 0.97 * chord, 1.01 * chord));
  rule.chordal_tolerance_mm = 0.1;  // sqrt(8 eps R) = 2 mm > h
  EXPECT_TRUE(gaps_within(CurveStations({circle}, rule), 0.95, 1.05));
  rule.chordal_tolerance_mm = 0.0;
  EXPECT_TRUE(gaps_within(CurveStations({circle}, rule), 0.95, 1.05));
}

// Next to a corner between pieces the steps are not shortened: the corner
// station's curvature is 2 sin(phi) over its neighbours' chord, and a bend
// into the corner would pull them in and read the corner sharper than the
// input does. A cubic that bends tightly into its end meets a straight leg
// at a 90 degree corner.
TEST(StationSampling, TheStationsNextToACornerJoinAreAChordHFromIt) {
  const Eigen::Vector3d joint(1.0, 0.02, 0.0);
  const BSplineCurve bend = BSplineFromControlPoints(
      {Eigen::Vector3d::Zero(), {0.6, 0, 0}, {0.98, 0, 0}, joint}, /*degree=*/3);
  const Eigen::Vector3d away = Eigen::Vector3d(-1, 1, 0).normalized();  // 90 deg from (1, 1)
  const BSplineCurve leg =
      BSplineFromControlPoints({joint, joint + away / 3, joint + 2 * away / 3, joint + away}, 3);
  StationRule rule;
  rule.spacing_mm = 0.25;
  rule.chordal_tolerance_mm = 0.001;
  // Distance from the joint to the station before it.
  const auto gap_before_joint = [&](const StationRule& r) {
    const Stations st = CurveStations({bend, leg}, r);
    for (std::size_t i = 1; i < st.points_mm.size(); ++i) {
      if ((st.points_mm[i] - joint).norm() < 1e-9) return (st.points_mm[i - 1] - joint).norm();
    }
    return -1.0;
  };
  // The station before the corner sits a chord h from it, as a G01
  // vertex sits a move from its corner; so does the one after it.
  EXPECT_NEAR(gap_before_joint(rule), rule.spacing_mm, 1e-9);
  const Stations st = CurveStations({bend, leg}, rule);
  for (std::size_t i = 1; i + 1 < st.points_mm.size(); ++i) {
    if ((st.points_mm[i] - joint).norm() < 1e-9) {
      EXPECT_NEAR((st.points_mm[i + 1] - joint).norm(), rule.spacing_mm, 1e-9);
    }
  }
  StationRule no_corners = rule;
  no_corners.corner_angle_rad = M_PI;  // no join counts as a corner
  const double pulled_in = gap_before_joint(no_corners);
  EXPECT_GT(pulled_in, 0.0);
  EXPECT_LT(pulled_in, 0.25 * rule.spacing_mm);
}

// A half ellipse, semi-axes 10 and 1 mm, as a cubic on dense control points:
// its curvature runs from about 0.01 /mm at its ends to 10 /mm at the tip
// (10, 0, 0) half way.
BSplineCurve HalfEllipse() {
  std::vector<Eigen::Vector3d> q;
  for (int i = 0; i <= 600; ++i) {
    const double t = M_PI * (i / 600.0 - 0.5);
    q.emplace_back(10.0 * std::cos(t), 1.0 * std::sin(t), 0.0);
  }
  return BSplineFromControlPoints(q, /*degree=*/3);
}

// The G01 chords a CAM system gives `curve` at chordal tolerance `eps`:
// from each point the farthest dense sample whose chord stays within eps of
// every sample in between.
Polyline CamChords(const BSplineCurve& curve, double eps) {
  constexpr int kDense = 200000;
  Polyline dense;
  for (int i = 0; i <= kDense; ++i) {
    dense.push_back(curve.Evaluate(curve.StartParameter() +
                                   (curve.EndParameter() - curve.StartParameter()) * i / kDense));
  }
  Polyline chords{dense.front()};
  std::size_t from = 0;
  while (from < dense.size() - 1) {
    std::size_t to = from + 1;
    for (std::size_t next = to + 1; next < dense.size(); next += 16) {
      const Eigen::Vector3d d = (dense[next] - dense[from]).normalized();
      bool inside = true;
      for (std::size_t k = from + 1; k < next && inside; ++k) {
        const Eigen::Vector3d v = dense[k] - dense[from];
        inside = (v - v.dot(d) * d).norm() <= eps;
      }
      if (!inside) break;
      to = next;
    }
    chords.push_back(dense[to]);
    from = to;
  }
  return chords;
}

// A curve whose curvature varies a thousandfold, seen against the CAM chords
// that resolve it: chords are short on the tight bend and long on the
// flanks, and h, their median, is long. Stations h apart along the curve
// would turn by k h = 5 rad a step at the tip and report corners the path
// does not have, and a curvature far below the tip's; stations following the
// curvature with the chords' own eps see the curve as its chords do.
TEST(LikeForLike, ACurveIsSeenAsFinelyOnItsTightBendAsItsCamChords) {
  const BSplineCurve curve = HalfEllipse();
  const double eps = 0.001;
  const Polyline chords = CamChords(curve, eps);
  const PathEvaluation input =
      EvaluateToolPath(PathOf(chords), EvaluationOptions(), MachineLimits());
  const double h = input.station_spacing_mm;
  ASSERT_GT(h, 0.25);  // 0.30 mm measured, 54 chords
  // The estimate reads the chords' sagitta back (a percentile of vertex
  // estimates: 0.00128 mm measured).
  EXPECT_NEAR(input.station_chordal_tolerance_mm / eps, 1.0, 0.5);
  EvaluationOptions alike = WithSpacing(h);
  alike.station_chordal_tolerance_mm = input.station_chordal_tolerance_mm;
  const PathEvaluation output = EvaluateSplinePath({{curve, 1200.0, 0}}, alike, MachineLimits());
  EvaluationOptions equal_steps = alike;
  equal_steps.curvature_stations = false;
  const PathEvaluation uniform =
      EvaluateSplinePath({{curve, 1200.0, 0}}, equal_steps, MachineLimits());
  const double k_max = output.analytic_total.max_curvature_per_mm;
  ASSERT_GT(k_max, 8.0);  // 8.5 /mm: the dense polygon rounds the tip a little
  // Measured: max station curvature 9.77 (chords), 9.39 (curvature-following
  // stations), 4.99 /mm (equal steps) against the analytic 9.63; corners
  // 0 / 0 / 1; C2 breaks 0 / 0 / 1.
  EXPECT_EQ(input.total.num_corners, 0u);
  EXPECT_EQ(output.total.num_corners, 0u);
  EXPECT_GE(uniform.total.num_corners, 1u);
  EXPECT_NEAR(input.total.max_curvature_per_mm / k_max, 1.0, 0.05);
  EXPECT_NEAR(output.total.max_curvature_per_mm / k_max, 1.0, 0.05);
  EXPECT_LT(uniform.total.max_curvature_per_mm, 0.6 * k_max);
  EXPECT_LE(output.total.num_c2_discontinuities, input.total.num_c2_discontinuities);
  EXPECT_GT(uniform.total.num_c2_discontinuities, input.total.num_c2_discontinuities);
}

// One G1 run: 10 mm of jitter (the CAM noise a fit removes), then a line
// that runs into a 50 mm arc, a mild C2 break whose |dk/ds| spike is far
// below the jitter's mean. The output replaces the jitter with a straight
// cubic and keeps the line and arc unchanged. Judged by its own (now much
// lower) mean, the output gains a C2 break on the part it did not touch;
// judged by the input's bar, as the input is, it does not.
Polyline JitterThenLineIntoArc() {
  Polyline p;
  for (int i = 0; i <= 50; ++i) {
    const double y = (i == 0 || i == 50) ? 0.0 : 0.02 * std::sin(2.3 * i);
    p.emplace_back(0.2 * i, y, 0.0);
  }
  for (int i = 1; i <= 50; ++i) p.emplace_back(10.0 + 0.2 * i, 0.0, 0.0);
  constexpr double kArcRadius = 50.0;
  for (int i = 1; i <= 50; ++i) {
    const double t = 0.2 * i / kArcRadius;
    p.emplace_back(20.0 + kArcRadius * std::sin(t), kArcRadius * (1.0 - std::cos(t)), 0.0);
  }
  return p;
}

// Stations flagged as C2 breaks within `within_mm` of `where`.
int C2BreaksNear(const PathEvaluation& e, const Eigen::Vector3d& where, double within_mm) {
  int n = 0;
  for (const EvaluatedRun& run : e.runs) {
    for (std::size_t i = 0; i < run.flags.size(); ++i) {
      if ((run.flags[i] & kFeatureC2Discontinuity) &&
          (run.samples.points_mm[i] - where).norm() <= within_mm) {
        ++n;
      }
    }
  }
  return n;
}

TEST(LikeForLike, AnUnchangedMoveIsJudgedByTheInputsC2BarOnBothSides) {
  const Polyline input_points = JitterThenLineIntoArc();
  const PathEvaluation input = EvaluateToolPath(PathOf(input_points), WithSpacing(0.2), MachineLimits());
  const Polyline kept(input_points.begin() + 50, input_points.end());
  const std::vector<SplinePiece> pieces = {
      {BSplineFromControlPoints({{0, 0, 0}, {10.0 / 3, 0, 0}, {20.0 / 3, 0, 0}, {10, 0, 0}}), 1200.0, 0},
      {Degree1(kept), 1200.0, 0}};
  const Eigen::Vector3d junction(20, 0, 0);
  EvaluationOptions own_bar = WithSpacing(0.2);
  own_bar.c2_bar_from_input = false;
  const PathEvaluation judged_alone =
      EvaluateSplinePath(pieces, own_bar, MachineLimits(), "", nullptr, nullptr, &input);
  const PathEvaluation judged_alike =
      EvaluateSplinePath(pieces, WithSpacing(0.2), MachineLimits(), "", nullptr, nullptr, &input);
  ASSERT_EQ(input.runs.size(), 1u);
  ASSERT_EQ(judged_alike.runs.size(), 1u);
  // The jitter raises the input's bar far above the junction's spike.
  EXPECT_EQ(C2BreaksNear(input, junction, 0.5), 0);
  EXPECT_GT(input.runs[0].c2_candidate_bar_per_mm2, 10.0 * judged_alone.runs[0].c2_candidate_bar_per_mm2);
  // Alone, the smoothed run's low bar lets the unchanged junction through.
  EXPECT_EQ(C2BreaksNear(judged_alone, junction, 0.5), 1);
  // Alike: the input's bar, the input's verdict there; the count against
  // the run's own bar is kept beside it.
  EXPECT_EQ(judged_alike.runs[0].c2_candidate_bar_per_mm2, input.runs[0].c2_candidate_bar_per_mm2);
  EXPECT_EQ(C2BreaksNear(judged_alike, junction, 0.5), 0);
  EXPECT_EQ(judged_alike.total.num_c2_discontinuities_own_bar,
            judged_alone.total.num_c2_discontinuities);
  EXPECT_EQ(judged_alone.total.num_c2_discontinuities_own_bar,
            judged_alone.total.num_c2_discontinuities);
  EXPECT_LT(judged_alike.total.num_c2_discontinuities, judged_alone.total.num_c2_discontinuities);
}

}  // namespace
}  // namespace tpfit
