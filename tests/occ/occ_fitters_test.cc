// Each OCC baseline, through the CurveFitter interface, judged by the test's
// own dense-sampling distance (tests/occ/occ_fit_support.h).

#include <gtest/gtest.h>

#include <cmath>

#include "solvers/occ/occ_fitter_factory.h"
#include "tests/occ/occ_fit_support.h"

namespace tpfit {
namespace {

constexpr double kToleranceMm = 0.01;
constexpr double kArcRadiusMm = 10.0;
constexpr double kArcSweepRad = M_PI / 2;
constexpr int kArcPoints = 40;
constexpr int kCubicPoints = 60;
constexpr double kEndPointExactMm = 1e-9;  // an interpolated end point

FitRequest RequestFor(const std::vector<Eigen::Vector3d>& points) {
  FitRequest request;
  request.points = points;
  request.tolerance_mm = kToleranceMm;
  return request;
}

void ExpectWithinTolerance(const std::string& name, const FitRequest& request) {
  const std::unique_ptr<CurveFitter> fitter = MakeOccFitter(name);
  ASSERT_NE(fitter, nullptr) << name;
  const FitResult result = fitter->Fit(request);
  ASSERT_TRUE(result.usable) << name << ": " << result.message;
  std::string why;
  ASSERT_TRUE(result.curve.IsValid(&why)) << name << ": " << why;
  EXPECT_LE(occ_test::IndependentMaxDistanceMm(result.curve, request.points), kToleranceMm)
      << name << ": " << result.message;
  EXPECT_GT(result.seconds, 0.0) << name;
  // Fewer control points than data points: an approximation, not interpolation.
  EXPECT_LT(result.curve.NumControlPoints(), static_cast<int>(request.points.size())) << name;
}

TEST(OccFitters, FactoryKnowsExactlyTheThreeBaselines) {
  const std::vector<std::string> names = OccFitterNames();
  ASSERT_EQ(names.size(), 3u);
  for (const std::string& name : names) {
    const std::unique_ptr<CurveFitter> fitter = MakeOccFitter(name);
    ASSERT_NE(fitter, nullptr) << name;
    EXPECT_EQ(fitter->Name(), name);
  }
  EXPECT_EQ(MakeOccFitter("ceres"), nullptr);
  EXPECT_EQ(MakeOccFitter(""), nullptr);
}

TEST(OccFitters, EachFitsACircleArcWithinTolerance) {
  const FitRequest request = RequestFor(occ_test::SampleArc(kArcRadiusMm, kArcSweepRad, kArcPoints));
  for (const std::string& name : OccFitterNames()) ExpectWithinTolerance(name, request);
}

TEST(OccFitters, EachFitsASampledCubicBSplineWithinTolerance) {
  const FitRequest request = RequestFor(occ_test::SampleCurve(occ_test::ReferenceCubic(), kCubicPoints));
  for (const std::string& name : OccFitterNames()) ExpectWithinTolerance(name, request);
}

TEST(OccFitters, EachInterpolatesFixedEndPoints) {
  const FitRequest request = RequestFor(occ_test::SampleCurve(occ_test::ReferenceCubic(), kCubicPoints));
  for (const std::string& name : OccFitterNames()) {
    const FitResult result = MakeOccFitter(name)->Fit(request);
    ASSERT_TRUE(result.usable) << name << ": " << result.message;
    const BSplineCurve& c = result.curve;
    EXPECT_LT((c.Evaluate(c.StartParameter()) - request.points.front()).norm(), kEndPointExactMm)
        << name;
    EXPECT_LT((c.Evaluate(c.EndParameter()) - request.points.back()).norm(), kEndPointExactMm)
        << name;
  }
}

TEST(OccFitters, EachReportsTooFewPointsAsAFailedFit) {
  FitRequest request = RequestFor({Eigen::Vector3d(1, 2, 3)});
  for (const std::string& name : OccFitterNames()) {
    const FitResult result = MakeOccFitter(name)->Fit(request);
    EXPECT_FALSE(result.usable) << name;
    EXPECT_EQ(result.message.rfind(name + ": ", 0), 0u) << result.message;
  }
}

// The OCC fitters choose their own knots: a request for given knots is
// refused, not silently fitted on others (knot removal relies on it).
TEST(OccFitters, EachRefusesGivenKnots) {
  FitRequest request = RequestFor(occ_test::SampleCurve(occ_test::ReferenceCubic(), kCubicPoints));
  request.knots = ClampedUniformKnots(8, 3);
  for (const std::string& name : OccFitterNames()) {
    const std::unique_ptr<CurveFitter> fitter = MakeOccFitter(name);
    EXPECT_FALSE(fitter->FitsOnGivenKnots()) << name;
    const FitResult result = fitter->Fit(request);
    EXPECT_FALSE(result.usable) << name;
    EXPECT_NE(result.message.find("knots"), std::string::npos) << result.message;
  }
}

TEST(OccFitters, EachSurvivesAllIdenticalPoints) {
  // Degenerate input: OCC may throw, refuse, or return a point-like curve;
  // whatever it does must come back through FitResult, never as a crash.
  const FitRequest request = RequestFor(std::vector<Eigen::Vector3d>(20, Eigen::Vector3d(1, 1, 1)));
  for (const std::string& name : OccFitterNames()) {
    const FitResult result = MakeOccFitter(name)->Fit(request);
    if (result.usable) {
      std::string why;
      EXPECT_TRUE(result.curve.IsValid(&why)) << name << ": " << why;
    } else {
      EXPECT_EQ(result.message.rfind(name + ": ", 0), 0u) << result.message;
    }
  }
}

}  // namespace
}  // namespace tpfit
