// The guarded boundary alone, with bodies that throw or return chosen curves,
// so each failure path is exercised independently of what OCC happens to do.

#include "solvers/occ/occ_fit_guard.h"

#include <gtest/gtest.h>

#include <Standard_OutOfRange.hxx>

#include <stdexcept>

#include "geometry/bspline_curve.h"

namespace tpfit {
namespace {

constexpr double kToleranceMm = 0.01;
constexpr double kOffsetMm = 1.0;  // far above kFarAboveToleranceFactor * tolerance

// The segment from (0,0,0) to (10,0,0) as a clamped cubic with n control points.
BSplineCurve StraightCubic(int n) {
  BSplineCurve c;
  c.degree = 3;
  c.knots = ClampedUniformKnots(n, 3);
  for (int i = 0; i < n; ++i) c.control_points.emplace_back(10.0 * i / (n - 1), 0, 0);
  return c;
}

FitRequest PointsOnLineOffsetBy(double offset_mm, int count) {
  FitRequest r;
  r.tolerance_mm = kToleranceMm;
  for (int i = 0; i < count; ++i) r.points.emplace_back(10.0 * i / (count - 1), offset_mm, 0);
  return r;
}

OccFitBody Returning(const BSplineCurve& curve) {
  return [curve](const FitRequest&, OccFitOutput* out) {
    out->result.curve = curve;
    return true;
  };
}

TEST(OccFitGuard, OccExceptionBecomesAFailedFitNamingTheType) {
  const FitResult r = RunGuardedOccFit("occ-x", PointsOnLineOffsetBy(0, 10),
                                       [](const FitRequest&, OccFitOutput*) -> bool {
                                         throw Standard_OutOfRange("index 7");
                                       });
  EXPECT_FALSE(r.usable);
  EXPECT_EQ(r.message, "occ-x: Standard_OutOfRange: index 7");
  EXPECT_GE(r.seconds, 0.0);
}

TEST(OccFitGuard, StdExceptionBecomesAFailedFit) {
  const FitResult r = RunGuardedOccFit("occ-x", PointsOnLineOffsetBy(0, 10),
                                       [](const FitRequest&, OccFitOutput*) -> bool {
                                         throw std::runtime_error("boom");
                                       });
  EXPECT_FALSE(r.usable);
  EXPECT_EQ(r.message, "occ-x: std::exception: boom");
}

TEST(OccFitGuard, BodyFailureKeepsItsReasonAndDropsTheCurve) {
  const FitResult r = RunGuardedOccFit("occ-x", PointsOnLineOffsetBy(0, 10),
                                       [](const FitRequest&, OccFitOutput* out) {
                                         out->result.curve = StraightCubic(4);
                                         out->failure = "not done";
                                         return false;
                                       });
  EXPECT_FALSE(r.usable);
  EXPECT_EQ(r.message, "occ-x: not done");
  EXPECT_TRUE(r.curve.control_points.empty());
}

TEST(OccFitGuard, InvalidRequestNeverReachesTheBody) {
  bool called = false;
  FitRequest request = PointsOnLineOffsetBy(0, 10);
  request.tolerance_mm = 0.0;
  const FitResult r = RunGuardedOccFit("occ-x", request, [&called](const FitRequest&,
                                                                   OccFitOutput*) {
    called = true;
    return false;
  });
  EXPECT_FALSE(called);
  EXPECT_FALSE(r.usable);
  EXPECT_NE(r.message.find("tolerance_mm"), std::string::npos) << r.message;
}

TEST(OccFitGuard, GoodCurveComesBackWithoutNotes) {
  const FitResult r = RunGuardedOccFit("occ-x", PointsOnLineOffsetBy(0.5 * kToleranceMm, 20),
                                       Returning(StraightCubic(5)));
  EXPECT_TRUE(r.usable);
  EXPECT_EQ(r.message, "");
}

TEST(OccFitGuard, CurveFarFromThePointsIsKeptButNoted) {
  const FitResult r = RunGuardedOccFit("occ-x", PointsOnLineOffsetBy(kOffsetMm, 20),
                                       Returning(StraightCubic(5)));
  EXPECT_TRUE(r.usable);
  EXPECT_EQ(r.curve.NumControlPoints(), 5);
  EXPECT_NE(r.message.find("far above tolerance"), std::string::npos) << r.message;
  EXPECT_EQ(r.message.rfind("occ-x: ", 0), 0u) << r.message;
}

TEST(OccFitGuard, AsManyControlPointsAsDataPointsIsNotedAsNearInterpolation) {
  const FitResult r = RunGuardedOccFit("occ-x", PointsOnLineOffsetBy(0, 12),
                                       Returning(StraightCubic(12)));
  EXPECT_TRUE(r.usable);
  EXPECT_NE(r.message.find("near-interpolation: 12 control points for 12 data points"),
            std::string::npos)
      << r.message;
  const FitResult fewer = RunGuardedOccFit("occ-x", PointsOnLineOffsetBy(0, 12),
                                           Returning(StraightCubic(11)));
  EXPECT_EQ(fewer.message.find("near-interpolation"), std::string::npos) << fewer.message;
}

}  // namespace
}  // namespace tpfit
