// The measured pitfalls and the end conditions of the real OCC methods: each
// must come back through FitResult with a truthful message, never crash.

#include <gtest/gtest.h>

#include <cmath>

#include "solvers/occ/occ_bspline_compute_fitter.h"
#include "solvers/occ/occ_fit_guard.h"
#include "solvers/occ/occ_points_to_bspline_fitter.h"
#include "solvers/occ/occ_variational_fitter.h"
#include "tests/occ/occ_fit_support.h"

namespace tpfit {
namespace {

constexpr double kToleranceMm = 0.01;
constexpr double kArcRadiusMm = 10.0;
constexpr double kArcSweepRad = M_PI / 2;
constexpr int kArcPoints = 40;
constexpr double kNoiseMm = 0.003;        // per coordinate, uniform
constexpr double kBelowNoiseTolMm = 1e-3;  // a tolerance the noisy points cannot meet
constexpr double kTangentTilt = 0.1;       // requested tangent vs the arc's, rad-ish
constexpr double kTangentAgreement = 1e-9;  // 1 - cos(angle) for an imposed tangent
constexpr double kEndPointExactMm = 1e-9;
constexpr unsigned kSeed = 7;

FitRequest ArcRequest() {
  FitRequest r;
  r.points = occ_test::SampleArc(kArcRadiusMm, kArcSweepRad, kArcPoints);
  r.tolerance_mm = kToleranceMm;
  return r;
}

bool Contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

// Unit tangent directions at the curve's ends.
void EndTangents(const BSplineCurve& c, Eigen::Vector3d* start, Eigen::Vector3d* end) {
  Eigen::Vector3d d[2];
  c.EvaluateDerivatives(c.StartParameter(), 1, d);
  *start = d[1].normalized();
  c.EvaluateDerivatives(c.EndParameter(), 1, d);
  *end = d[1].normalized();
}

// Tangents tilted away from the arc's own end tangents (0,1,0) and (-1,0,0),
// so honouring them is distinguishable from fitting the data.
FitRequest ArcRequestWithTiltedTangents() {
  FitRequest r = ArcRequest();
  r.start_tangent = Eigen::Vector3d(kTangentTilt, 1, 0).normalized();
  r.end_tangent = Eigen::Vector3d(-1, kTangentTilt, 0).normalized();
  return r;
}

TEST(OccVariationalFitter, DegreeThreeWithC2ThrowsInsideOccAndIsAFailedFit) {
  OccVariationalOptions options;
  options.max_degree = 3;  // with continuity 2: OCC throws Standard_OutOfRange
  const FitResult r = OccVariationalFitter(options).Fit(ArcRequest());
  EXPECT_FALSE(r.usable);
  EXPECT_EQ(r.message.rfind("occ-var: Standard_OutOfRange", 0), 0u) << r.message;
}

TEST(OccVariationalFitter, DefaultDegreeFiveMeetsToleranceWithQuinticSpans) {
  const FitRequest request = ArcRequest();
  const FitResult r = OccVariationalFitter().Fit(request);
  ASSERT_TRUE(r.usable) << r.message;
  EXPECT_EQ(r.curve.degree, 5);
  EXPECT_LE(occ_test::IndependentMaxDistanceMm(r.curve, request.points), kToleranceMm);
  // The fitter's own claim agrees with the independent check here.
  EXPECT_LE(r.reported_max_error_mm, kToleranceMm);
}

TEST(OccVariationalFitter, UnreachableToleranceIsNotedWithTheCurveKept) {
  FitRequest request;
  request.points = occ_test::SampleNoisyArc(kArcRadiusMm, kArcSweepRad, 100, kNoiseMm, kSeed);
  request.tolerance_mm = kBelowNoiseTolMm;
  const FitResult r = OccVariationalFitter().Fit(request);
  ASSERT_TRUE(r.usable) << r.message;
  EXPECT_TRUE(Contains(r.message, "far above tolerance")) << r.message;
  EXPECT_GT(occ_test::IndependentMaxDistanceMm(r.curve, request.points),
            kFarAboveToleranceFactor * kBelowNoiseTolMm);
}

TEST(OccVariationalFitter, WithoutMinMaxTheToleranceIsOnlyAWeight) {
  // Measured: with_min_max = false returns one span ~2.4 mm off (240x the
  // tolerance) on this curve and OCC calls it done; with it, within tolerance.
  FitRequest request;
  request.points = occ_test::SampleWavyCurve(100);
  request.tolerance_mm = kToleranceMm;
  const FitResult with = OccVariationalFitter().Fit(request);
  ASSERT_TRUE(with.usable) << with.message;
  EXPECT_LE(occ_test::IndependentMaxDistanceMm(with.curve, request.points), kToleranceMm);
  OccVariationalOptions options;
  options.with_min_max = false;
  const FitResult without = OccVariationalFitter(options).Fit(request);
  ASSERT_TRUE(without.usable) << without.message;
  EXPECT_GT(occ_test::IndependentMaxDistanceMm(without.curve, request.points),
            kFarAboveToleranceFactor * kToleranceMm);
  EXPECT_TRUE(Contains(without.message, "far above tolerance")) << without.message;
}

TEST(OccVariationalFitter, OptionsRejectWhatTheConversionCannotHold) {
  std::string why;
  OccVariationalOptions o;
  EXPECT_TRUE(o.IsValid(&why)) << why;
  o.max_degree = 8;  // above the project's kMaxBSplineDegree
  EXPECT_FALSE(o.IsValid(&why));
  o = OccVariationalOptions();
  o.curvature_weight = -1;
  EXPECT_FALSE(o.IsValid(&why));
  o = OccVariationalOptions();
  o.length_weight = o.curvature_weight = o.torsion_weight = 0;
  EXPECT_FALSE(o.IsValid(&why));
}

TEST(OccBaselines, BSplineComputeAndVariationalImposeRequestedEndTangents) {
  const FitRequest request = ArcRequestWithTiltedTangents();
  const FitResult bsc = OccBSplineComputeFitter().Fit(request);
  const FitResult var = OccVariationalFitter().Fit(request);
  for (const FitResult* r : {&bsc, &var}) {
    ASSERT_TRUE(r->usable) << r->message;
    Eigen::Vector3d start, end;
    EndTangents(r->curve, &start, &end);
    EXPECT_GT(start.dot(*request.start_tangent), 1 - kTangentAgreement) << r->message;
    EXPECT_GT(end.dot(*request.end_tangent), 1 - kTangentAgreement) << r->message;
    EXPECT_LT((r->curve.Evaluate(r->curve.StartParameter()) - request.points.front()).norm(),
              kEndPointExactMm);
  }
}

TEST(OccBaselines, PointsToBSplineSaysItIgnoresTangentsAndDoesNotImposeThem) {
  const FitRequest request = ArcRequestWithTiltedTangents();
  const FitResult r = OccPointsToBSplineFitter().Fit(request);
  ASSERT_TRUE(r.usable) << r.message;
  EXPECT_TRUE(Contains(r.message, "tangents ignored")) << r.message;
  Eigen::Vector3d start, end;
  EndTangents(r.curve, &start, &end);
  EXPECT_LT(start.dot(*request.start_tangent), 1 - kTangentAgreement);
}

TEST(OccBaselines, TangentOnAFreeEndIsNotImposedAndSaysSo) {
  FitRequest request = ArcRequestWithTiltedTangents();
  request.fix_start_point = false;
  const FitResult r = OccBSplineComputeFitter().Fit(request);
  ASSERT_TRUE(r.usable) << r.message;
  EXPECT_TRUE(Contains(r.message, "start tangent ignored")) << r.message;
}

TEST(OccBaselines, PointsToBSplineNotesFreeEndsItCannotHonour) {
  FitRequest request = ArcRequest();
  request.fix_start_point = false;
  request.fix_end_point = false;
  const FitResult r = OccPointsToBSplineFitter().Fit(request);
  ASSERT_TRUE(r.usable) << r.message;
  EXPECT_TRUE(Contains(r.message, "free ends not supported")) << r.message;
  EXPECT_LT((r.curve.Evaluate(r.curve.StartParameter()) - request.points.front()).norm(),
            kEndPointExactMm);
}

TEST(OccBaselines, PointsToBSplineWarnsOfPlainLeastSquaresAtTightTolerance) {
  FitRequest request = ArcRequest();
  request.tolerance_mm = kOccPointsToBSplinePlainSquaresToleranceMm;
  const FitResult r = OccPointsToBSplineFitter().Fit(request);
  ASSERT_TRUE(r.usable) << r.message;
  EXPECT_TRUE(Contains(r.message, "plain least squares")) << r.message;
  request.tolerance_mm = kToleranceMm;
  EXPECT_FALSE(Contains(OccPointsToBSplineFitter().Fit(request).message, "plain least squares"));
}

TEST(OccBaselines, NearInterpolationFallbackIsNoted) {
  // Far below the noise, GeomAPI_PointsToBSpline ends up with one pole per point.
  FitRequest request;
  request.points = occ_test::SampleNoisyArc(kArcRadiusMm, kArcSweepRad, 100, kNoiseMm, kSeed);
  request.tolerance_mm = 1e-5;
  const FitResult r = OccPointsToBSplineFitter().Fit(request);
  ASSERT_TRUE(r.usable) << r.message;
  ASSERT_GE(r.curve.NumControlPoints(), static_cast<int>(request.points.size()));
  EXPECT_TRUE(Contains(r.message, "near-interpolation")) << r.message;
}

TEST(OccBSplineComputeFitter, FreeEndsMisreportedByOccAreCaughtByTheGuard) {
  // Measured: with AppParCurves_NoConstraint ends, OCC's Error() stays below
  // the tolerance while the first data point is ~3.6x the tolerance away.
  FitRequest request;
  request.points = occ_test::SampleCurve(occ_test::ReferenceCubic(), 60);
  request.tolerance_mm = kToleranceMm;
  request.fix_start_point = request.fix_end_point = false;
  const FitResult r = OccBSplineComputeFitter().Fit(request);
  ASSERT_TRUE(r.usable) << r.message;
  const double independent = occ_test::IndependentMaxDistanceMm(r.curve, request.points);
  if (independent > kFarAboveToleranceFactor * kToleranceMm) {
    EXPECT_TRUE(Contains(r.message, "far above tolerance")) << r.message;
  } else {
    EXPECT_FALSE(Contains(r.message, "far above tolerance")) << r.message;
  }
}

TEST(OccBSplineComputeFitter, OptionsRejectContinuityAboveTwo) {
  std::string why;
  OccBSplineComputeOptions o;
  EXPECT_TRUE(o.IsValid(&why));
  o.continuity = 3;
  EXPECT_FALSE(o.IsValid(&why));
}

}  // namespace
}  // namespace tpfit
