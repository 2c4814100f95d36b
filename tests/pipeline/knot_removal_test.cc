// RemoveKnotsInsideBand and RedistributeKnotsInsideBand: an accepted fit
// keeps only the knots the two-sided band needs. Checked by independent code both ways (exact point distances,
// dense curve samples against the polyline), and against a fitter that
// cannot fit on given knots (nothing may change).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "geometry/curve_polyline_bound.h"
#include "geometry/point_curve_distance.h"
#include "pipeline/band_fit.h"
#include "solvers/ceres_curve_fitter.h"

namespace tpfit {
namespace {

constexpr double kToleranceMm = 0.01;

// A smooth planar curve (two sine periods of 3 mm amplitude over 40 mm) in
// 400 points.
std::vector<Eigen::Vector3d> Wave() {
  std::vector<Eigen::Vector3d> p;
  for (int i = 0; i <= 400; ++i) {
    const double x = 0.1 * i;
    p.emplace_back(x, 3.0 * std::sin(x * M_PI / 20.0), 0.2 * std::cos(x / 7.0));
  }
  return p;
}

// `points` on a deliberately dense uniform knot vector: the fit is inside
// the band, with far more control points than it needs.
FitRequest DenseRequest(std::vector<Eigen::Vector3d> points, int num_control_points) {
  FitRequest r;
  r.points = std::move(points);
  r.tolerance_mm = kToleranceMm;
  r.knots = ClampedUniformKnots(num_control_points, 3);
  return r;
}

FitRequest DenseRequest() { return DenseRequest(Wave(), 120); }

KnotRefitOptions Refit(int minimax_rounds, int path_samplings = 0) {
  KnotRefitOptions o;
  o.minimax_rounds = minimax_rounds;
  o.path_samplings = path_samplings;
  return o;
}

void ExpectInsideBothWays(const BSplineCurve& c, const std::vector<Eigen::Vector3d>& points) {
  for (double d : DistancesToCurve(c, points)) EXPECT_LE(d, kToleranceMm);
  const PolylineDistanceField field(points);
  for (int i = 0; i <= 20000; ++i) {
    ASSERT_LE(field.Distance(c.Evaluate(i / 20000.0)), kToleranceMm) << "u " << i / 20000.0;
  }
}

TEST(KnotRemoval, RemovesKnotsTheBandDoesNotNeedAndStaysInside) {
  const CeresCurveFitter fitter{CeresCurveFitterOptions()};
  const FitRequest request = DenseRequest();
  const FitResult dense = fitter.Fit(request);
  ASSERT_TRUE(dense.usable) << dense.message;
  ASSERT_EQ(dense.curve.NumControlPoints(), 120);
  ExpectInsideBothWays(dense.curve, request.points);

  const PolylineDistanceField field(request.points);
  FitRequest accepted = request;
  accepted.knots.clear();  // removal supplies its own
  const KnotRemovalOutcome fewer = RemoveKnotsInsideBand(
      fitter, accepted, dense.curve, dense.parameters, field, kToleranceMm, 8, Refit(0),
      [](const BSplineCurve&) { return true; });
  EXPECT_GT(fewer.removed, 60);
  EXPECT_EQ(fewer.curve.NumControlPoints(), 120 - fewer.removed);
  EXPECT_LE(fewer.trials, 8);
  ExpectInsideBothWays(fewer.curve, request.points);
}

TEST(KnotRemoval, AnAcceptabilityVetoKeepsEveryKnot) {
  const CeresCurveFitter fitter{CeresCurveFitterOptions()};
  const FitRequest request = DenseRequest();
  const FitResult dense = fitter.Fit(request);
  ASSERT_TRUE(dense.usable) << dense.message;
  const PolylineDistanceField field(request.points);
  FitRequest accepted = request;
  accepted.knots.clear();
  const KnotRemovalOutcome kept = RemoveKnotsInsideBand(
      fitter, accepted, dense.curve, dense.parameters, field, kToleranceMm, 8, Refit(0),
      [](const BSplineCurve&) { return false; });
  EXPECT_EQ(kept.removed, 0);
  EXPECT_EQ(kept.curve.knots, dense.curve.knots);
}

// A fitter that chooses its own knots is left alone.
class OwnKnotsFitter : public CurveFitter {
 public:
  std::string Name() const override { return "own-knots"; }
  FitResult Fit(const FitRequest&) const override {
    ADD_FAILURE() << "must not be asked to fit on given knots";
    return FitResult();
  }
};

// Neither removal nor re-placement touches a fit such a fitter made.
TEST(KnotRemoval, AFitterThatCannotFitOnGivenKnotsChangesNothing) {
  const FitResult dense = CeresCurveFitter(CeresCurveFitterOptions()).Fit(DenseRequest());
  ASSERT_TRUE(dense.usable) << dense.message;
  const PolylineDistanceField field(Wave());
  FitRequest accepted = DenseRequest();
  accepted.knots.clear();
  const auto any = [](const BSplineCurve&) { return true; };
  for (const auto step : {&RemoveKnotsInsideBand, &RedistributeKnotsInsideBand}) {
    const KnotRemovalOutcome same = step(OwnKnotsFitter(), accepted, dense.curve, dense.parameters,
                                         field, kToleranceMm, 8, Refit(0), any);
    EXPECT_EQ(same.removed, 0);
    EXPECT_EQ(same.trials, 0);
    EXPECT_EQ(same.curve.knots, dense.curve.knots);
  }
}

// A straight line with one narrow bump: uniform knots fine enough for the
// bump are far too fine elsewhere; knots placed by the curve's need save
// most of them, and more than removal alone in the same number of re-fits.
std::vector<Eigen::Vector3d> BumpedLine() {
  std::vector<Eigen::Vector3d> p;
  for (int i = 0; i <= 600; ++i) {
    const double x = 0.1 * i - 30.0;
    p.emplace_back(x, 1.5 * std::exp(-x * x / 2.0), 0.0);
  }
  return p;
}

TEST(KnotRedistribution, PlacesKnotsWhereTheCurveNeedsThemAndStaysInside) {
  const CeresCurveFitter fitter{CeresCurveFitterOptions()};
  FitRequest request = DenseRequest(BumpedLine(), 150);
  const FitResult dense = fitter.Fit(request);
  ASSERT_TRUE(dense.usable) << dense.message;
  ExpectInsideBothWays(dense.curve, request.points);

  const PolylineDistanceField field(request.points);
  request.knots.clear();
  const auto any = [](const BSplineCurve&) { return true; };
  const KnotRemovalOutcome placed = RedistributeKnotsInsideBand(
      fitter, request, dense.curve, dense.parameters, field, kToleranceMm, 10, Refit(0), any);
  EXPECT_LE(placed.trials, 10);
  EXPECT_EQ(placed.curve.NumControlPoints(), 150 - placed.removed);
  EXPECT_LT(placed.curve.NumControlPoints(), 30);
  ExpectInsideBothWays(placed.curve, request.points);
  // Half of the knots at most lie outside the bump's [-4, 4] mm (u in
  // about [0.43, 0.57]).
  int outside = 0, interior = 0;
  for (std::size_t j = 4; j + 4 < placed.curve.knots.size(); ++j, ++interior) {
    const double x = placed.curve.Evaluate(placed.curve.knots[j]).x();
    if (std::abs(x) > 4.0) ++outside;
  }
  EXPECT_LE(2 * outside, interior);

  const KnotRemovalOutcome removed = RemoveKnotsInsideBand(
      fitter, request, dense.curve, dense.parameters, field, kToleranceMm, 10, Refit(0), any);
  EXPECT_GT(placed.removed, removed.removed);
}

// Re-weighting towards the minimax fit lets fewer knots hold the band: on
// the bump, re-placement with Lawson rounds ends with fewer control points
// than plain least squares, still inside both ways.
TEST(KnotRedistribution, MinimaxReweightingHoldsTheBandWithFewerControlPoints) {
  const CeresCurveFitter fitter{CeresCurveFitterOptions()};
  FitRequest request = DenseRequest(BumpedLine(), 150);
  const FitResult dense = fitter.Fit(request);
  ASSERT_TRUE(dense.usable) << dense.message;
  const PolylineDistanceField field(request.points);
  request.knots.clear();
  const auto any = [](const BSplineCurve&) { return true; };
  const KnotRemovalOutcome plain = RedistributeKnotsInsideBand(
      fitter, request, dense.curve, dense.parameters, field, kToleranceMm, 10, Refit(0), any);
  const KnotRemovalOutcome minimax = RedistributeKnotsInsideBand(
      fitter, request, dense.curve, dense.parameters, field, kToleranceMm, 10, Refit(2), any);
  EXPECT_LT(minimax.curve.NumControlPoints(), plain.curve.NumControlPoints());
  ExpectInsideBothWays(minimax.curve, request.points);
}

// Points inside the band do not make a curve inside it: where the polyline
// has long segments, a re-fit on fewer knots may bulge between the points.
// Sampling the polyline there, as the first fit did, keeps re-fits that the
// points alone reject; the result stays inside both ways.
// Half an ellipse (20 x 3 mm) in chords whose sagitta is half the
// tolerance, as a CAM system writes it: long chords where it is flat,
// short ones at its ends.
std::vector<Eigen::Vector3d> CamSampledEllipse() {
  const auto at = [](double t) { return Eigen::Vector3d(20.0 * std::cos(t), 3.0 * std::sin(t), 0.0); };
  const auto sagitta = [&](double t0, double t1) {
    const Eigen::Vector3d a = at(t0), b = at(t1), m = at(0.5 * (t0 + t1));
    return (m - a).cross(b - a).norm() / (b - a).norm();
  };
  std::vector<Eigen::Vector3d> p = {at(0.0)};
  for (double t = 0.0; t < M_PI;) {
    double lo = 1e-6, hi = 0.5;
    for (int k = 0; k < 50; ++k) {
      const double mid = 0.5 * (lo + hi);
      (sagitta(t, std::min(M_PI, t + mid)) > 0.5 * kToleranceMm ? hi : lo) = mid;
    }
    t = std::min(M_PI, t + lo);
    p.push_back(at(t));
  }
  return p;
}

TEST(KnotRemoval, SamplingWhereTheCurveLeavesBetweenPointsSavesKnots) {
  const CeresCurveFitter fitter{CeresCurveFitterOptions()};
  const std::vector<Eigen::Vector3d> points = CamSampledEllipse();
  const PolylineDistanceField field(points);
  const BandFitOutcome first =
      FitInsideBand(fitter, points, field, kToleranceMm, BandOptions(), std::nullopt, std::nullopt);
  ASSERT_TRUE(first.accepted);
  ExpectInsideBothWays(first.curve, points);
  FitRequest request = first.request;
  request.knots.clear();
  const auto any = [](const BSplineCurve&) { return true; };
  const KnotRemovalOutcome points_only = RemoveKnotsInsideBand(
      fitter, request, first.curve, first.parameters, field, kToleranceMm, 8, Refit(0, 0), any);
  const KnotRemovalOutcome sampled = RemoveKnotsInsideBand(
      fitter, request, first.curve, first.parameters, field, kToleranceMm, 8, Refit(0, 2), any);
  EXPECT_LT(sampled.curve.NumControlPoints(), points_only.curve.NumControlPoints());
  ExpectInsideBothWays(sampled.curve, points);
  // The parameters returned are of the request's points, not the samples.
  ASSERT_EQ(sampled.parameters.size(), request.points.size());
  for (std::size_t i = 0; i < request.points.size(); ++i) {
    EXPECT_LE((sampled.curve.Evaluate(sampled.parameters[i]) - request.points[i]).norm(),
              kToleranceMm);
  }
}

// A figure eight sampled unevenly crosses itself (the points' nearest feet
// can jump between its branches at the crossing; removal starts from the
// fit's own parameters instead): the curve stays inside the band and the
// parameters returned are the points' on the returned curve.
TEST(KnotRemoval, KeepsACurveThatCrossesItselfInsideAndReturnsItsParameters) {
  std::vector<Eigen::Vector3d> eight;
  for (int i = 0; i <= 500; ++i) {
    const double t = 2.0 * M_PI * std::pow(i / 500.0, 1.3);
    eight.emplace_back(10.0 * std::sin(t), 5.0 * std::sin(2.0 * t), 0.0);
  }
  const CeresCurveFitter fitter{CeresCurveFitterOptions()};
  FitRequest request;
  request.points = eight;
  request.tolerance_mm = kToleranceMm;
  request.knots = ClampedUniformKnots(160, 3);
  const FitResult dense = fitter.Fit(request);
  ASSERT_TRUE(dense.usable) << dense.message;
  ASSERT_EQ(dense.parameters.size(), eight.size());
  ExpectInsideBothWays(dense.curve, eight);
  const PolylineDistanceField field(eight);
  request.knots.clear();
  const KnotRemovalOutcome fewer = RemoveKnotsInsideBand(
      fitter, request, dense.curve, dense.parameters, field, kToleranceMm, 8, Refit(0),
      [](const BSplineCurve&) { return true; });
  EXPECT_GT(fewer.removed, 60);
  ASSERT_EQ(fewer.parameters.size(), eight.size());
  EXPECT_TRUE(std::is_sorted(fewer.parameters.begin(), fewer.parameters.end()));
  for (std::size_t i = 0; i < eight.size(); ++i) {
    EXPECT_LE((fewer.curve.Evaluate(fewer.parameters[i]) - eight[i]).norm(), kToleranceMm) << i;
  }
  ExpectInsideBothWays(fewer.curve, eight);
}

// A dense quarter arc, one straight move `length` mm long, a dense quarter
// arc (10 mm radius, 40 chords each).
std::vector<Eigen::Vector3d> ArcLineArc(double length) {
  std::vector<Eigen::Vector3d> p;
  const double r = 10.0;
  for (int i = 0; i <= 40; ++i) {
    const double a = M_PI / 2 * i / 40.0;
    p.emplace_back(r * std::sin(a), r - r * std::cos(a), 0.0);
  }
  for (int i = 0; i <= 40; ++i) {
    const double a = M_PI / 2 * i / 40.0;
    p.emplace_back(r * std::cos(a), r + length + r * std::sin(a), 0.0);
  }
  return p;
}

// The largest distance of dense curve samples to the polyline.
double WorstPathDistance(const BSplineCurve& c, const PolylineDistanceField& field) {
  double worst = 0.0;
  for (int i = 0; i <= 20000; ++i) {
    const double u = c.StartParameter() + (c.EndParameter() - c.StartParameter()) * i / 2e4;
    worst = std::max(worst, field.Distance(c.Evaluate(u)));
  }
  return worst;
}

// Fitted from its points alone (no samples on the long move), the adaptive
// fit holds the points but bulges on the long move. With a 2 mm move the
// miss is small: knots inserted where the curve leaves, re-fitted as the
// knot re-fits are, bring it inside both ways. With a 5 mm move it misses by
// 8 tolerances, and the rescue, for near misses only, is not tried.
TEST(KnotRemoval, AFitThatLeavesTheBandBetweenItsPointsIsRescuedByKnotsThere) {
  const CeresCurveFitter fitter{CeresCurveFitterOptions()};
  BandOptions no_samples;
  no_samples.long_segment_factor = 0.0;
  no_samples.max_refinements = 0;
  for (const double length : {2.0, 5.0}) {
    const std::vector<Eigen::Vector3d> p = ArcLineArc(length);
    const PolylineDistanceField field(p);
    BandFitOutcome fit =
        FitInsideBand(fitter, p, field, kToleranceMm, no_samples, std::nullopt, std::nullopt);
    ASSERT_FALSE(fit.accepted);
    ASSERT_TRUE(fit.path_off) << fit.band.points_mm << " " << fit.band.path_mm;
    const double worst = WorstPathDistance(fit.curve, field);  // independent of the bound
    EXPECT_GT(worst, kToleranceMm);
    BandFitOutcome no_insertions = fit;
    EXPECT_FALSE(RescueOffPathFit(fitter, field, kToleranceMm, Refit(2, 2), 0, &no_insertions));
    const bool rescued = RescueOffPathFit(fitter, field, kToleranceMm, Refit(2, 2), 2, &fit);
    if (length == 2.0) {
      EXPECT_LT(worst, 1.5 * kToleranceMm);
      ASSERT_TRUE(rescued);
      EXPECT_TRUE(fit.accepted);
      ExpectInsideBothWays(fit.curve, p);
    } else {
      EXPECT_GT(worst, 1.5 * kToleranceMm);
      EXPECT_FALSE(rescued);
      EXPECT_FALSE(fit.accepted);
    }
  }
}

}  // namespace
}  // namespace tpfit
