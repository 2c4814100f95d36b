#include "problems/data_residual.h"

#include <gtest/gtest.h>

#include <memory>

#include "geometry/bspline_curve.h"
#include "tests/problems/residual_test_support.h"

namespace tpfit {
namespace {

constexpr double kExactTolerance = 1e-14;
constexpr double kGradientPrecision = 1e-7;

const std::vector<double> kBezierKnots = {0, 0, 0, 0, 1, 1, 1, 1};
const std::vector<double> kTwoSpanKnots = {0, 0, 0, 0, 0.4, 1, 1, 1, 1};

std::vector<Eigen::Vector3d> CurvyControlPoints(int n) {
  std::vector<Eigen::Vector3d> p;
  for (int j = 0; j < n; ++j) p.emplace_back(j, std::sin(1.3 * j), 0.2 * j * j);
  return p;
}

TEST(FixedParameterDataResidual, MatchesHandComputedBezierMidpoint) {
  // Bezier basis at u = 1/2 is (1, 3, 3, 1) / 8; collinear control points at
  // x = 0..3 give C(1/2) = (1.5, 0, 0). Point (1.5, 2, 0), weight 4:
  // r = sqrt(4) * ((1.5, 0, 0) - (1.5, 2, 0)) = (0, -4, 0).
  std::unique_ptr<ceres::CostFunction> cost(FixedParameterDataResidual::Create(
      kBezierKnots, 0.5, Eigen::Vector3d(1.5, 2.0, 0.0), 4.0));
  const double p[4][3] = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
  const auto r = EvaluateResiduals(*cost, {p[0], p[1], p[2], p[3]}, true);
  EXPECT_NEAR(r[0], 0.0, kExactTolerance);
  EXPECT_NEAR(r[1], -4.0, kExactTolerance);
  EXPECT_NEAR(r[2], 0.0, kExactTolerance);
}

TEST(FixedParameterDataResidual, TangentDistanceScalesOnlyTheComponentAlongTheTangent) {
  // Same curve point C(1/2) = (1.5, 0, 0) as above; point (2.5, 2, 0), weight
  // 4: C - x = (-1, -2, 0). Along t = x the residual keeps a = 0.25 of its
  // -1, across it all of its -2: r = 2 * (-0.25, -2, 0).
  std::unique_ptr<ceres::CostFunction> cost(FixedParameterDataResidual::CreateTangentDistance(
      kBezierKnots, 0.5, Eigen::Vector3d(2.5, 2.0, 0.0), 4.0, Eigen::Vector3d::UnitX(), 0.25));
  const double p[4][3] = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
  const auto r = EvaluateResiduals(*cost, {p[0], p[1], p[2], p[3]}, true);
  EXPECT_NEAR(r[0], -0.5, kExactTolerance);
  EXPECT_NEAR(r[1], -4.0, kExactTolerance);
  EXPECT_NEAR(r[2], 0.0, kExactTolerance);
  // Weight 1 along the tangent is the point-distance residual.
  std::unique_ptr<ceres::CostFunction> full(FixedParameterDataResidual::CreateTangentDistance(
      kBezierKnots, 0.5, Eigen::Vector3d(2.5, 2.0, 0.0), 4.0, Eigen::Vector3d::UnitX(), 1.0));
  const auto f = EvaluateResiduals(*full, {p[0], p[1], p[2], p[3]}, true);
  EXPECT_NEAR(f[0], -2.0, kExactTolerance);
  EXPECT_NEAR(f[1], -4.0, kExactTolerance);
}

TEST(FreeParameterDataResidual, MatchesHandComputedBezierMidpoint) {
  std::unique_ptr<ceres::CostFunction> cost(
      FreeParameterDataResidual::Create(kBezierKnots, 3, Eigen::Vector3d(1.5, 2.0, 0.0), 4.0));
  const double p[4][3] = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
  const double u = 0.5;
  const auto r = EvaluateResiduals(*cost, {p[0], p[1], p[2], p[3], &u}, true);
  EXPECT_NEAR(r[0], 0.0, kExactTolerance);
  EXPECT_NEAR(r[1], -4.0, kExactTolerance);
  EXPECT_NEAR(r[2], 0.0, kExactTolerance);
}

TEST(DataResidual, FixedAndFreeAgreeWithCurveEverywhereIncludingRangeEnds) {
  BSplineCurve curve;
  curve.knots = kTwoSpanKnots;
  curve.control_points = CurvyControlPoints(5);
  const Eigen::Vector3d x(0.3, -0.7, 1.1);
  const double weight = 2.5;
  for (double u : {0.0, 0.1, 0.4, 0.77, 1.0}) {
    const int s = FindSpan(curve.knots, 3, u);
    const auto& cp = curve.control_points;
    std::vector<const double*> blocks = {cp[s - 3].data(), cp[s - 2].data(), cp[s - 1].data(),
                                         cp[s].data()};
    const Eigen::Vector3d expected = std::sqrt(weight) * (curve.Evaluate(u) - x);
    std::unique_ptr<ceres::CostFunction> fixed(
        FixedParameterDataResidual::Create(curve.knots, u, x, weight));
    std::unique_ptr<ceres::CostFunction> free(
        FreeParameterDataResidual::Create(curve.knots, s, x, weight));
    const auto rf = EvaluateResiduals(*fixed, blocks, true);
    blocks.push_back(&u);
    const auto rv = EvaluateResiduals(*free, blocks, true);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(rf[k], expected[k], kExactTolerance) << "u=" << u;
      EXPECT_NEAR(rv[k], expected[k], kExactTolerance) << "u=" << u;
    }
  }
}

TEST(DataResidual, ResidualsSameWithAndWithoutJacobians) {
  const auto cp = CurvyControlPoints(5);
  const Eigen::Vector3d x(1, 2, 3);
  const double u = 0.6;
  std::unique_ptr<ceres::CostFunction> fixed(
      FixedParameterDataResidual::Create(kTwoSpanKnots, u, x, 0.3));
  std::unique_ptr<ceres::CostFunction> free(FreeParameterDataResidual::Create(kTwoSpanKnots, 4, x, 0.3));
  std::vector<const double*> blocks = {cp[1].data(), cp[2].data(), cp[3].data(), cp[4].data()};
  EXPECT_EQ(EvaluateResiduals(*fixed, blocks, true), EvaluateResiduals(*fixed, blocks, false));
  blocks.push_back(&u);
  EXPECT_EQ(EvaluateResiduals(*free, blocks, true), EvaluateResiduals(*free, blocks, false));
}

TEST(DataResidual, JacobiansMatchFiniteDifferencesInsideAndAtKnotRangeEnds) {
  const auto cp = CurvyControlPoints(5);
  const Eigen::Vector3d x(0.5, 0.5, 0.5);
  for (double u : {0.0, 0.25, 0.4, 0.9, 1.0}) {
    const int s = FindSpan(kTwoSpanKnots, 3, u);
    std::vector<const double*> blocks = {cp[s - 3].data(), cp[s - 2].data(), cp[s - 1].data(),
                                         cp[s].data()};
    std::unique_ptr<ceres::CostFunction> fixed(
        FixedParameterDataResidual::Create(kTwoSpanKnots, u, x, 1.7));
    EXPECT_TRUE(JacobiansMatchFiniteDifferences(*fixed, blocks, kGradientPrecision)) << u;
    std::unique_ptr<ceres::CostFunction> tangent(FixedParameterDataResidual::CreateTangentDistance(
        kTwoSpanKnots, u, x, 1.7, Eigen::Vector3d(1, 2, 2) / 3.0, 0.1));
    EXPECT_TRUE(JacobiansMatchFiniteDifferences(*tangent, blocks, kGradientPrecision)) << u;
    std::unique_ptr<ceres::CostFunction> free(
        FreeParameterDataResidual::Create(kTwoSpanKnots, s, x, 1.7));
    blocks.push_back(&u);
    EXPECT_TRUE(JacobiansMatchFiniteDifferences(*free, blocks, kGradientPrecision)) << u;
  }
}

TEST(FreeParameterDataResidual, RepeatedControlPointsGiveConstantCurveAndZeroParameterDerivative) {
  // All control points equal: C(u) = P for every u, so dr/du = 0 and the
  // residual is sqrt(w) (P - x) whatever u is.
  const Eigen::Vector3d p(1, 1, 1);
  const Eigen::Vector3d x(0, 1, 3);
  std::unique_ptr<ceres::CostFunction> cost(FreeParameterDataResidual::Create(kBezierKnots, 3, x, 1.0));
  const double u = 0.3;
  const double* blocks[5] = {p.data(), p.data(), p.data(), p.data(), &u};
  double r[3];
  double j[4][9];
  double ju[3];
  double* jacobians[5] = {j[0], j[1], j[2], j[3], ju};
  ASSERT_TRUE(cost->Evaluate(blocks, r, jacobians));
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(r[k], p[k] - x[k], kExactTolerance);
    EXPECT_NEAR(ju[k], 0.0, kExactTolerance);
  }
}

TEST(FreeParameterDataResidual, StraightLineParameterDerivativeIsTheChordVelocity) {
  // Control points evenly on a segment: C(u) = A + u (B - A), so dr/du = B - A.
  const Eigen::Vector3d a(0, 0, 0);
  const Eigen::Vector3d b(3, -6, 9);
  std::vector<Eigen::Vector3d> cp;
  for (int j = 0; j < 4; ++j) cp.push_back(a + j / 3.0 * (b - a));
  std::unique_ptr<ceres::CostFunction> cost(
      FreeParameterDataResidual::Create(kBezierKnots, 3, Eigen::Vector3d::Zero(), 1.0));
  const double u = 0.8;
  const double* blocks[5] = {cp[0].data(), cp[1].data(), cp[2].data(), cp[3].data(), &u};
  double r[3];
  double j[4][9];
  double ju[3];
  double* jacobians[5] = {j[0], j[1], j[2], j[3], ju};
  ASSERT_TRUE(cost->Evaluate(blocks, r, jacobians));
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(r[k], 0.8 * (b - a)[k], 1e-13);
    EXPECT_NEAR(ju[k], (b - a)[k], 1e-13);
  }
}

}  // namespace
}  // namespace tpfit
