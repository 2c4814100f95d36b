#include "solvers/ceres_curve_fitter.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "geometry/point_curve_distance.h"
#include "geometry/test_curves.h"

namespace tpfit {
namespace {

constexpr double kTightToleranceMm = 1e-3;
constexpr double kRoundOffMm = 1e-12;
constexpr double kTangentAngleTolerance = 1e-9;  // rad

// The independent check: exact point-to-curve distance (geometry/).
double MaxIndependentDistance(const BSplineCurve& curve, const std::vector<Eigen::Vector3d>& p) {
  const auto d = DistancesToCurve(curve, p);
  return *std::max_element(d.begin(), d.end());
}

FitRequest RequestFor(std::vector<Eigen::Vector3d> points, double tolerance_mm) {
  FitRequest r;
  r.points = std::move(points);
  r.tolerance_mm = tolerance_mm;
  return r;
}

TEST(CeresCurveFitter, IsNamedCeres) {
  EXPECT_EQ(CeresCurveFitter(CeresCurveFitterOptions()).Name(), "ceres");
}

TEST(CeresCurveFitter, FitsCircleArcAndHelixWithinTheToleranceByIndependentDistance) {
  const std::vector<AnalyticSamples> inputs = {CircleArc(5.0, 3.0, 200),
                                               Helix(3.0, 0.5, 9.0, 300)};
  for (KnotStrategy strategy :
       {KnotStrategy::kAdaptive, KnotStrategy::kUniform, KnotStrategy::kAveraging}) {
    CeresCurveFitterOptions options;
    options.knot_strategy = strategy;
    const CeresCurveFitter fitter(options);
    for (const AnalyticSamples& s : inputs) {
      const FitResult r = fitter.Fit(RequestFor(s.points, kTightToleranceMm));
      ASSERT_TRUE(r.usable) << s.generator << ": " << r.message;
      const double independent = MaxIndependentDistance(r.curve, s.points);
      EXPECT_LE(independent, kTightToleranceMm) << s.generator;
      // The fitter's own figure is an upper bound of the true distance.
      EXPECT_GE(r.reported_max_error_mm, independent - kRoundOffMm) << s.generator;
      EXPECT_EQ(r.curve.Evaluate(0.0), s.points.front());
      EXPECT_EQ(r.curve.Evaluate(1.0), s.points.back());
    }
  }
}

TEST(CeresCurveFitter, AdaptiveRefinementReachesToleranceOnNoisyPath) {
  const auto noisy = AddGaussianNoise(Helix(6.0, 1.0, 6.0, 400).points, 0.002, 42);
  for (KnotInsertion insertion : {KnotInsertion::kSpanMidpoint, KnotInsertion::kWorstPoint}) {
    CeresCurveFitterOptions options;
    options.insertion = insertion;
    const FitResult r = CeresCurveFitter(options).Fit(RequestFor(noisy, 0.01));
    ASSERT_TRUE(r.usable) << r.message;
    EXPECT_LE(MaxIndependentDistance(r.curve, noisy), 0.01);
    EXPECT_GT(r.iterations, 1);  // it did have to refine
  }
}

TEST(CeresCurveFitter, ReportsUnreachableToleranceAsUnusable) {
  std::vector<Eigen::Vector3d> zigzag;
  for (int i = 0; i < 40; ++i) zigzag.emplace_back(i, (i % 2) ? 1.0 : -1.0, 0.0);
  CeresCurveFitterOptions options;
  options.max_control_points = 6;
  const FitResult r = CeresCurveFitter(options).Fit(RequestFor(zigzag, 1e-6));
  EXPECT_FALSE(r.usable);
  EXPECT_NE(r.message.find("max_control_points cap hit"), std::string::npos) << r.message;
  EXPECT_GT(r.reported_max_error_mm, 1e-6);

  options.max_control_points = 200;
  options.max_rounds = 2;
  const FitResult rounds = CeresCurveFitter(options).Fit(RequestFor(zigzag, 1e-6));
  EXPECT_FALSE(rounds.usable);
  EXPECT_NE(rounds.message.find("max_rounds cap hit"), std::string::npos) << rounds.message;
}

// A refinement that ends on a cap after fits within the tolerance whose
// imposed end tangent came out reversed says so, not "deviation >
// tolerance" with a deviation below it.
TEST(CeresCurveFitter, ACapHitAfterReversedTangentsNamesTheTangent) {
  FitRequest request = RequestFor(StraightLine({0, 0, 0}, {10, 0, 0}, 11).points, 0.01);
  request.start_tangent = Eigen::Vector3d(-1, 0, 0);  // against the points
  request.max_control_points = 6;
  const FitResult r = CeresCurveFitter(CeresCurveFitterOptions()).Fit(request);
  EXPECT_FALSE(r.usable);
  EXPECT_NE(r.message.find("cap hit"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("tangent reversed"), std::string::npos) << r.message;
  EXPECT_LE(r.reported_max_error_mm, 0.01);
  EXPECT_EQ(r.message.find("> tolerance"), std::string::npos) << r.message;
}

TEST(CeresCurveFitter, HonoursRequestedEndTangents) {
  FitRequest request = RequestFor(CircleArc(5.0, 1.5, 60).points, kTightToleranceMm);
  const Eigen::Vector3d t0 = Eigen::Vector3d(0.0, 1.0, 0.0);  // the arc's own start tangent
  const Eigen::Vector3d t1 = Eigen::Vector3d(-std::sin(1.5), std::cos(1.5), 0.0);
  request.start_tangent = t0;
  request.end_tangent = t1;
  const FitResult r = CeresCurveFitter(CeresCurveFitterOptions()).Fit(request);
  ASSERT_TRUE(r.usable) << r.message;
  Eigen::Vector3d d0[2];
  Eigen::Vector3d d1[2];
  r.curve.EvaluateDerivatives(0.0, 1, d0);
  r.curve.EvaluateDerivatives(1.0, 1, d1);
  EXPECT_LT(std::atan2(d0[1].cross(t0).norm(), d0[1].dot(t0)), kTangentAngleTolerance);
  EXPECT_LT(std::atan2(d1[1].cross(t1).norm(), d1[1].dot(t1)), kTangentAngleTolerance);
  EXPECT_LE(MaxIndependentDistance(r.curve, request.points), kTightToleranceMm);
}

// A hairpin: 0.2 mm along +x, a half turn of radius 0.3 mm, 10 mm back
// along -x, points every 0.05 mm.
std::vector<Eigen::Vector3d> Hairpin() {
  constexpr double kStep = 0.05, kStub = 0.2, kRadius = 0.3, kBack = 10.0;
  std::vector<Eigen::Vector3d> p;
  for (double x = 0.0; x < kStub; x += kStep) p.emplace_back(x, 0.0, 0.0);
  for (double a = 0.0; a < M_PI; a += kStep / kRadius) {
    p.emplace_back(kStub + kRadius * std::sin(a), kRadius - kRadius * std::cos(a), 0.0);
  }
  for (double x = kStub; x > kStub - kBack; x -= kStep) p.emplace_back(x, 2.0 * kRadius, 0.0);
  return p;
}

// A coarse first cubic cannot hold the start tangent (+x) of a path that
// soon turns back: its least-squares handle comes out reversed. That is a
// reason to add knots near that end, not to give up on the whole piece
// (the span method fits long spans from a few knots: the butterfly at
// 0.01 mm lost 35 span fits this way).
TEST(CeresCurveFitter, ReversedEndHandlesOfACoarseRoundAreRefinedNotFatal) {
  FitRequest request = RequestFor(Hairpin(), kTightToleranceMm);
  request.start_tangent = Eigen::Vector3d(1.0, 0.0, 0.0);
  CeresCurveFitterOptions options;
  options.initial_control_points = 4;
  options.max_rounds = 60;
  options.max_control_points = 400;
  // The premise: four control points reverse the handle.
  CeresCurveFitterOptions one_round = options;
  one_round.max_rounds = 1;
  const FitResult coarse = CeresCurveFitter(one_round).Fit(request);
  ASSERT_FALSE(coarse.usable);
  ASSERT_NE(coarse.message.find("reversed"), std::string::npos) << coarse.message;
  const FitResult r = CeresCurveFitter(options).Fit(request);
  ASSERT_TRUE(r.usable) << r.message;
  Eigen::Vector3d d0[2];
  r.curve.EvaluateDerivatives(0.0, 1, d0);
  EXPECT_GT(d0[1].normalized().dot(*request.start_tangent), 1.0 - 1e-12);
  EXPECT_LE(MaxIndependentDistance(r.curve, request.points), kTightToleranceMm);
}

TEST(CeresCurveFitter, FreeEndsAreNotPinnedButStayWithinTolerance) {
  const auto noisy = AddGaussianNoise(CircleArc(5.0, 2.0, 80).points, 0.003, 5);
  FitRequest request = RequestFor(noisy, 0.01);
  request.fix_start_point = false;
  request.fix_end_point = false;
  const FitResult r = CeresCurveFitter(CeresCurveFitterOptions()).Fit(request);
  ASSERT_TRUE(r.usable) << r.message;
  EXPECT_NE(r.curve.Evaluate(0.0), noisy.front());
  EXPECT_LE(MaxIndependentDistance(r.curve, noisy), 0.01);
}

// On given knots too few for the data, a heavy point is fitted closer than
// with equal weights, and the parameters come back one per point.
TEST(CeresCurveFitter, PointWeightsPullTheFitOnGivenKnotsTowardsHeavyPoints) {
  FitRequest request;
  for (int i = 0; i <= 200; ++i) {
    const double x = 0.1 * i;
    request.points.emplace_back(x, std::sin(x), 0.0);
  }
  request.knots = ClampedUniformKnots(6, 3);
  const CeresCurveFitter fitter{CeresCurveFitterOptions()};
  auto residual_at = [&](const FitResult& fit, int i) {
    return DistancesToCurve(fit.curve, {request.points[i]})[0];
  };
  const FitResult plain = fitter.Fit(request);
  ASSERT_TRUE(plain.usable) << plain.message;
  ASSERT_EQ(plain.parameters.size(), request.points.size());
  int worst = 0;
  for (int i = 0; i <= 200; ++i) {
    if (residual_at(plain, i) > residual_at(plain, worst)) worst = i;
  }
  ASSERT_GT(residual_at(plain, worst), 1e-3);
  request.point_weights.assign(request.points.size(), 1.0);
  request.point_weights[worst] = 1e4;
  const FitResult weighted = fitter.Fit(request);
  ASSERT_TRUE(weighted.usable) << weighted.message;
  EXPECT_LT(residual_at(weighted, worst), 0.1 * residual_at(plain, worst));
}

// A fit on the caller's knots is the verdict on that knot vector (knot
// removal tries them): its foot-point rounds must not end at the stall stop
// while the parameters are still far from converged. Points bunched
// towards one end make chord-length parameters a poor start.
TEST(CeresCurveFitter, GivenKnotsFootPointRoundsRunPastTheStallStop) {
  FitRequest request;
  for (int i = 0; i <= 300; ++i) {
    const double t = std::pow(i / 300.0, 2.0);
    request.points.emplace_back(20.0 * t, 3.0 * std::sin(2.0 * M_PI * t), 0.0);
  }
  request.tolerance_mm = 1e-6;  // never on target: the rounds run out
  request.knots = ClampedUniformKnots(10, 3);
  CeresCurveFitterOptions stalled;
  stalled.fit.foot_point_rounds = 8;
  stalled.fit.min_round_improvement = 0.5;
  CeresCurveFitterOptions converged = stalled;
  converged.given_knots_foot_point_rounds = 8;
  const FitResult a = CeresCurveFitter(stalled).Fit(request);
  const FitResult b = CeresCurveFitter(converged).Fit(request);
  ASSERT_TRUE(a.usable) << a.message;
  ASSERT_TRUE(b.usable) << b.message;
  const double da = MaxIndependentDistance(a.curve, request.points);
  const double db = MaxIndependentDistance(b.curve, request.points);
  EXPECT_LT(db, 0.8 * da) << "stall-stopped " << da << " mm, converged " << db << " mm";
  // Only fits on given knots: the adaptive rounds keep the stall stop.
  FitRequest adaptive = request;
  adaptive.knots.clear();
  adaptive.tolerance_mm = 0.05;
  const FitResult c = CeresCurveFitter(stalled).Fit(adaptive);
  const FitResult d = CeresCurveFitter(converged).Fit(adaptive);
  ASSERT_TRUE(c.usable && d.usable);
  EXPECT_EQ(c.curve.knots, d.curve.knots);
  EXPECT_EQ(c.curve.control_points, d.curve.control_points);
}

TEST(CeresCurveFitter, TwoPointsGiveTheSegmentAndCoincidentPointsFail) {
  const Eigen::Vector3d a(1, 2, 3);
  const Eigen::Vector3d b(4, 6, 3);
  const FitResult r = CeresCurveFitter(CeresCurveFitterOptions()).Fit(RequestFor({a, b}, 1e-3));
  ASSERT_TRUE(r.usable) << r.message;
  const Eigen::Vector3d mid = r.curve.Evaluate(0.5);
  EXPECT_LT((mid - a).cross(b - a).norm() / (b - a).norm(), 1e-9);  // on the line
  const FitResult bad =
      CeresCurveFitter(CeresCurveFitterOptions()).Fit(RequestFor({a, a, a}, 1e-3));
  EXPECT_FALSE(bad.usable);
  EXPECT_FALSE(bad.message.empty());
}

// Options reach the fitter validated at the boundary, or derived per
// request; the fitter still refuses invalid ones rather than fitting.
TEST(CeresCurveFitter, InvalidOptionsAreReportedNotFitted) {
  CeresCurveFitterOptions options;
  options.growth_factor = 1.0;
  const FitResult r = CeresCurveFitter(options).Fit(RequestFor(CircleArc(5, 1, 10).points, 0.01));
  EXPECT_FALSE(r.usable);
  EXPECT_NE(r.message.find("growth_factor"), std::string::npos) << r.message;
}

// IsValid names the bad field with the nested struct's path (the registry
// key below c2_fit.).
TEST(CeresCurveFitter, InvalidOptionsAreNamedByIsValid) {
  CeresCurveFitterOptions options;
  options.growth_factor = 1.0;
  std::string why;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("growth_factor"), std::string::npos) << why;
  options = CeresCurveFitterOptions();
  options.fit.bend_weight = -1.0;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_EQ(why.rfind("fit.bend_weight", 0), 0u) << why;
  options = CeresCurveFitterOptions();
  options.fit.tangential_weight = 1.5;  // outside [0, 1]
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_EQ(why.rfind("fit.tangential_weight", 0), 0u) << why;
  options = CeresCurveFitterOptions();
  options.alternating_below_chordal_ratio = -1.0;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("alternating_below_chordal_ratio"), std::string::npos) << why;
}

// CAM chords of an ellipse cut at 0.005 mm of sagitta, on given knots: the
// points of the chordal guard's tests.
FitRequest EllipseChordsOnGivenKnots() {
  FitRequest request;
  request.points = EllipseCamChords(20.0, 2.0, 0.005).points;
  request.knots = ClampedUniformKnots(16, 3);
  return request;
}

// One fit with all its rounds run (no stop at the tolerance), unfaired, so
// the foot-point mode alone decides the curve.
CeresCurveFitterOptions AlternatingAllRoundsUnfaired() {
  CeresCurveFitterOptions o;
  o.stop_rounds_at_tolerance = false;
  o.fit.foot_point_rounds = 4;
  o.fit.bend_weight = 0.0;
  return o;
}

TEST(CeresCurveFitter, TangentRefitsGiveWayToAlternatingBelowThePointsOwnChordalTolerance) {
  FitRequest request = EllipseChordsOnGivenKnots();
  const CeresCurveFitterOptions alternating = AlternatingAllRoundsUnfaired();
  CeresCurveFitterOptions tangent = alternating;
  tangent.fit.foot_point_mode = FootPointMode::kTangentDistance;
  CeresCurveFitterOptions guarded = tangent;
  guarded.alternating_below_chordal_ratio = 2.0;
  // The guard's reading of the points' chordal tolerance, from the sagittas
  // the CAM cut left (checked in tests/geometry/chord_sagitta_test.cc):
  // between 0.004 and 0.008 mm, so 2x it lies between the two tolerances.
  for (const double tolerance : {0.004, 0.02}) {
    request.tolerance_mm = tolerance;
    const FitResult a = CeresCurveFitter(alternating).Fit(request);
    const FitResult t = CeresCurveFitter(tangent).Fit(request);
    const FitResult g = CeresCurveFitter(guarded).Fit(request);
    ASSERT_TRUE(a.usable && t.usable && g.usable) << a.message << t.message << g.message;
    double modes_apart = 0.0;
    for (std::size_t i = 0; i < a.curve.control_points.size(); ++i) {
      modes_apart = std::max(modes_apart,
                             (a.curve.control_points[i] - t.curve.control_points[i]).norm());
    }
    ASSERT_GT(modes_apart, 1e-3) << "the two modes must give different curves here";
    const FitResult& expected = tolerance < 0.008 ? a : t;
    EXPECT_EQ(g.curve.control_points, expected.curve.control_points) << "tolerance " << tolerance;
  }
}

// Below the guard's ratio a faired tangent request is fitted as an unfaired
// alternating one: the fairing holds back sliding foot points, which the
// guard has switched off. fair_guarded_refits keeps the fairing there.
TEST(CeresCurveFitter, AGuardedRequestDropsItsFairingUnlessAskedToKeepIt) {
  FitRequest request = EllipseChordsOnGivenKnots();
  request.tolerance_mm = 0.004;  // below 2x the chords' own tolerance
  const CeresCurveFitterOptions alternating = AlternatingAllRoundsUnfaired();
  CeresCurveFitterOptions faired = alternating;
  faired.fit.bend_weight = 1e-4;
  CeresCurveFitterOptions guarded = faired;
  guarded.fit.foot_point_mode = FootPointMode::kTangentDistance;
  guarded.alternating_below_chordal_ratio = 2.0;
  CeresCurveFitterOptions guarded_faired = guarded;
  guarded_faired.fair_guarded_refits = true;
  const FitResult a = CeresCurveFitter(alternating).Fit(request);
  const FitResult f = CeresCurveFitter(faired).Fit(request);
  const FitResult g = CeresCurveFitter(guarded).Fit(request);
  const FitResult gf = CeresCurveFitter(guarded_faired).Fit(request);
  ASSERT_TRUE(a.usable && f.usable && g.usable && gf.usable);
  double apart = 0.0;
  for (std::size_t i = 0; i < a.curve.control_points.size(); ++i) {
    apart = std::max(apart, (a.curve.control_points[i] - f.curve.control_points[i]).norm());
  }
  ASSERT_GT(apart, 1e-6) << "the bend energy must change the curve here";
  EXPECT_EQ(g.curve.control_points, a.curve.control_points);
  EXPECT_EQ(gf.curve.control_points, f.curve.control_points);
}

}  // namespace
}  // namespace tpfit
