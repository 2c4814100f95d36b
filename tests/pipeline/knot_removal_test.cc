// RemoveKnotsInsideBand: an accepted fit keeps only the knots the two-sided
// band needs. Checked by independent code both ways (exact point distances,
// dense curve samples against the polyline), and against a fitter that
// cannot fit on given knots (nothing may change).

#include <gtest/gtest.h>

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

// The wave fitted on a deliberately dense uniform knot vector: inside the
// band, with far more control points than it needs.
FitRequest DenseRequest() {
  FitRequest r;
  r.points = Wave();
  r.tolerance_mm = kToleranceMm;
  r.knots = ClampedUniformKnots(120, 3);
  return r;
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
      fitter, accepted, dense.curve, field, kToleranceMm, 8,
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
      fitter, accepted, dense.curve, field, kToleranceMm, 8,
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

TEST(KnotRemoval, AFitterThatCannotFitOnGivenKnotsChangesNothing) {
  const FitResult dense = CeresCurveFitter(CeresCurveFitterOptions()).Fit(DenseRequest());
  ASSERT_TRUE(dense.usable) << dense.message;
  const PolylineDistanceField field(Wave());
  FitRequest accepted = DenseRequest();
  accepted.knots.clear();
  const KnotRemovalOutcome same = RemoveKnotsInsideBand(
      OwnKnotsFitter(), accepted, dense.curve, field, kToleranceMm, 8,
      [](const BSplineCurve&) { return true; });
  EXPECT_EQ(same.removed, 0);
  EXPECT_EQ(same.trials, 0);
  EXPECT_EQ(same.curve.knots, dense.curve.knots);
}

}  // namespace
}  // namespace tpfit
