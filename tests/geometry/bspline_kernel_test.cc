#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "geometry/bspline_curve.h"
#include "geometry/bspline_kernel.h"

namespace tpfit {
namespace {

constexpr double kExact = 1e-12;

// A single cubic Bezier segment, written as a clamped B-spline: its value and
// derivatives have closed forms in the Bernstein basis.
BSplineCurve CubicBezier() {
  BSplineCurve c;
  c.degree = 3;
  c.knots = {0, 0, 0, 0, 1, 1, 1, 1};
  c.control_points = {{0, 0, 0}, {1, 2, 0}, {3, 2, 1}, {4, 0, 2}};
  return c;
}

TEST(BSplineKernel, BezierValueAndDerivativesMatchBernsteinForm) {
  const BSplineCurve c = CubicBezier();
  const auto& P = c.control_points;
  for (double t : {0.0, 0.2, 0.5, 0.9, 1.0}) {
    const double s = 1 - t;
    const Eigen::Vector3d value =
        s * s * s * P[0] + 3 * s * s * t * P[1] + 3 * s * t * t * P[2] + t * t * t * P[3];
    const Eigen::Vector3d d1 =
        3 * (s * s * (P[1] - P[0]) + 2 * s * t * (P[2] - P[1]) + t * t * (P[3] - P[2]));
    const Eigen::Vector3d d2 = 6 * (s * (P[2] - 2 * P[1] + P[0]) + t * (P[3] - 2 * P[2] + P[1]));
    const Eigen::Vector3d d3 = 6 * (P[3] - 3 * P[2] + 3 * P[1] - P[0]);
    Eigen::Vector3d d[5];
    c.EvaluateDerivatives(t, 4, d);
    EXPECT_LT((d[0] - value).norm(), kExact) << "t=" << t;
    EXPECT_LT((d[1] - d1).norm(), 1e-11) << "t=" << t;
    EXPECT_LT((d[2] - d2).norm(), 1e-11) << "t=" << t;
    EXPECT_LT((d[3] - d3).norm(), 1e-11) << "t=" << t;
    EXPECT_LT(d[4].norm(), kExact);
  }
}

TEST(BSplineKernel, DerivativesMatchCentralDifferencesOnNonUniformKnots) {
  BSplineCurve c;
  c.degree = 3;
  c.knots = {0, 0, 0, 0, 0.1, 0.45, 0.5, 1, 1, 1, 1};
  c.control_points = {{0, 0, 0}, {1, 1, 0}, {2, -1, 1}, {3, 0, 0}, {4, 2, 1}, {5, 1, -1},
                      {6, 0, 0}};
  const double h = 1e-6;
  for (double u = 0.01; u < 0.99; u += 0.037) {
    Eigen::Vector3d d[3], dp[3], dm[3];
    c.EvaluateDerivatives(u, 2, d);
    c.EvaluateDerivatives(u + h, 2, dp);
    c.EvaluateDerivatives(u - h, 2, dm);
    EXPECT_LT((d[1] - (dp[0] - dm[0]) / (2 * h)).norm(), 1e-5 * (1 + d[1].norm()));
    EXPECT_LT((d[2] - (dp[1] - dm[1]) / (2 * h)).norm(), 1e-4 * (1 + d[2].norm()));
  }
}

TEST(BSplineKernel, BasisFunctionsFormAPartitionOfUnity) {
  const std::vector<double> knots = ClampedUniformKnots(9, 3);
  for (double u = 0.0; u <= 1.0; u += 0.05) {
    const int span = FindSpan(knots, 3, u);
    double ders[4 * 4];
    BasisFunctionDerivatives(knots, 3, span, u, 3, ders);
    double sum0 = 0, sum1 = 0;
    for (int j = 0; j < 4; ++j) {
      sum0 += ders[j];
      sum1 += ders[4 + j];
      EXPECT_GE(ders[j], -kExact);
    }
    EXPECT_NEAR(sum0, 1.0, kExact);
    EXPECT_NEAR(sum1, 0.0, 1e-10);
  }
}

// The basis table and de Boor on unit control vectors are two independent
// routes to the same numbers, for every degree, order (also above the
// degree) and span, on non-uniform knots with a double knot.
TEST(BSplineKernel, BasisDerivativesAgreeWithDeBoorOnUnitControlPoints) {
  for (int p = 1; p <= 5; ++p) {
    std::vector<double> knots(p + 1, 0.0);
    for (double k : {0.1, 0.35, 0.35, 0.6, 0.9}) knots.push_back(k);
    for (int i = 0; i <= p; ++i) knots.push_back(1.0);
    for (double u = 0.0; u <= 1.0; u += 0.0125) {
      const int span = FindSpan(knots, p, u);
      const int order = p + 1;
      std::vector<double> ders((order + 1) * (p + 1));
      BasisFunctionDerivatives(knots, p, span, u, order, ders.data());
      for (int j = 0; j <= p; ++j) {
        double unit[kMaxBSplineDegree + 1] = {};
        unit[j] = 1.0;
        double reference[kMaxBSplineDegree + 2];
        EvaluateSpanDerivatives<double, double>(knots.data(), p, span, u, unit, order, reference);
        for (int k = 0; k <= order; ++k) {
          const double scale = 1.0 + std::abs(reference[k]);
          EXPECT_NEAR(ders[k * (p + 1) + j], reference[k], 1e-9 * scale)
              << "p " << p << " u " << u << " j " << j << " k " << k;
        }
      }
    }
  }
}

TEST(BSplineKernel, FindSpanHandlesRangeEndsAndRepeatedKnots) {
  const std::vector<double> knots = {0, 0, 0, 0, 0.5, 0.5, 1, 1, 1, 1};
  EXPECT_EQ(FindSpan(knots, 3, 0.0), 3);
  EXPECT_EQ(FindSpan(knots, 3, 0.25), 3);
  EXPECT_EQ(FindSpan(knots, 3, 0.5), 5);
  EXPECT_EQ(FindSpan(knots, 3, 1.0), 5);
  EXPECT_EQ(FindSpan(knots, 3, 2.0), 5);
  EXPECT_EQ(FindSpan(knots, 3, -1.0), 3);
}

}  // namespace
}  // namespace tpfit
