#include "geometry/frenet.h"

#include <gtest/gtest.h>

#include <cmath>

#include "geometry/test_bspline_curves.h"

namespace tpfit {
namespace {

constexpr double kAnalytic = 1e-12;  // closed-form derivatives: round-off only
// Curvature of the 64-segment Bezier circle: the arcs' curvature deviates
// from 1/R by a relative amount of order (theta)^4, well below this.
constexpr double kBezierCircleCurvatureRelative = 1e-6;

using V = Eigen::Vector3d;

struct Derivatives {
  V d1, d2, d3;
};

// Derivatives of x(t) = (r cos t, r sin t, c t) (c = 0: a circle).
Derivatives HelixDerivatives(double r, double c, double t) {
  return {{-r * std::sin(t), r * std::cos(t), c},
          {-r * std::cos(t), -r * std::sin(t), 0},
          {r * std::sin(t), -r * std::cos(t), 0}};
}

// The same curve reparametrised by t = g(u), given g', g'', g''' at u.
Derivatives Reparametrise(const Derivatives& d, double g1, double g2, double g3) {
  return {g1 * d.d1, g1 * g1 * d.d2 + g2 * d.d1,
          g1 * g1 * g1 * d.d3 + 3 * g1 * g2 * d.d2 + g3 * d.d1};
}

TEST(Frenet, CircleHasCurvatureOneOverRadiusAndNoTorsion) {
  const double r = 4.0;
  for (double t : {0.0, 0.4, 2.0, 5.5}) {
    const Derivatives d = HelixDerivatives(r, 0.0, t);
    EXPECT_NEAR(Curvature(d.d1, d.d2), 1 / r, kAnalytic);
    EXPECT_NEAR(Torsion(d.d1, d.d2, d.d3), 0.0, kAnalytic);
    EXPECT_NEAR(CurvatureDerivativeWrtArcLength(d.d1, d.d2, d.d3), 0.0, kAnalytic);
    // kappa N points to the centre with length 1/R.
    const V expected = -V(std::cos(t), std::sin(t), 0) / r;
    EXPECT_LT((CurvatureVector(d.d1, d.d2) - expected).norm(), kAnalytic);
    EXPECT_LT((UnitTangent(d.d1) - V(-std::sin(t), std::cos(t), 0)).norm(), kAnalytic);
  }
}

TEST(Frenet, HelixMatchesClosedFormsInAnyParametrisation) {
  const double r = 3.0, c = 0.8;
  const double kappa = r / (r * r + c * c), tau = c / (r * r + c * c);
  for (double t : {0.1, 1.3, 4.0}) {
    const Derivatives natural = HelixDerivatives(r, c, t);
    // A non-uniform speed: g' = 2.5, g'' = -1.2, g''' = 0.7.
    for (const Derivatives& d : {natural, Reparametrise(natural, 2.5, -1.2, 0.7)}) {
      EXPECT_NEAR(Curvature(d.d1, d.d2), kappa, kAnalytic);
      EXPECT_NEAR(std::sqrt(CurvatureSquared(d.d1, d.d2)), kappa, kAnalytic);
      EXPECT_NEAR(Torsion(d.d1, d.d2, d.d3), tau, kAnalytic);
      EXPECT_NEAR(CurvatureDerivativeWrtArcLength(d.d1, d.d2, d.d3), 0.0, kAnalytic);
      EXPECT_NEAR(CurvatureVector(d.d1, d.d2).norm(), kappa, kAnalytic);
    }
  }
  // Left-handed helix: torsion changes sign.
  const Derivatives left = HelixDerivatives(r, -c, 1.0);
  EXPECT_NEAR(Torsion(left.d1, left.d2, left.d3), -tau, kAnalytic);
}

TEST(Frenet, StraightLineIsGuardedToZero) {
  const V d1(1, 2, 2), d2 = 0.3 * d1, d3 = -0.1 * d1;
  EXPECT_EQ(Curvature(d1, d2), 0.0);
  EXPECT_EQ(Torsion(d1, d2, d3), 0.0);
  EXPECT_EQ(CurvatureDerivativeWrtArcLength(d1, d2, d3), 0.0);
  EXPECT_LT(CurvatureVector(d1, d2).norm(), kAnalytic);
  EXPECT_TRUE(UnitTangent(V::Zero().eval()).isZero());
  EXPECT_EQ(Curvature(V::Zero().eval(), d2), 0.0);
}

TEST(Frenet, CurvatureDerivativeMatchesFiniteDifferencesOnPlaneSine) {
  // y = A sin x with x as parameter: kappa(x) = A |sin x| / (1 + A^2 cos^2 x)^{3/2},
  // ds/dx = sqrt(1 + A^2 cos^2 x).
  const double a = 1.7, h = 1e-5;
  const auto kappa = [a](double x) {
    return a * std::abs(std::sin(x)) / std::pow(1 + a * a * std::cos(x) * std::cos(x), 1.5);
  };
  for (double x : {0.3, 1.0, 2.2, 2.9}) {
    const V d1(1, a * std::cos(x), 0), d2(0, -a * std::sin(x), 0), d3(0, -a * std::cos(x), 0);
    EXPECT_NEAR(Curvature(d1, d2), kappa(x), kAnalytic);
    const double expected =
        (kappa(x + h) - kappa(x - h)) / (2 * h) / std::sqrt(1 + a * a * std::cos(x) * std::cos(x));
    EXPECT_NEAR(CurvatureDerivativeWrtArcLength(d1, d2, d3), expected, 1e-8);
  }
}

TEST(Frenet, BezierCircleBSplineHasNearlyConstantCurvature) {
  const double r = 12.0;
  const BSplineCurve circle = BezierCircle(r, 64);
  for (double u = 0.001; u < 1.0; u += 0.0123) {
    V d[4];
    circle.EvaluateDerivatives(u, 3, d);
    EXPECT_NEAR(Curvature(d[1], d[2]) * r, 1.0, kBezierCircleCurvatureRelative) << "u=" << u;
    EXPECT_EQ(Torsion(d[1], d[2], d[3]), 0.0);  // planar: (C' x C'') . C''' = 0 exactly
  }
}

// A helix as a C1 B-spline of cubic Hermite arcs (Bezier points from the
// end points and end derivatives of each of `segments` equal steps in t).
BSplineCurve HermiteHelix(double r, double c, double angle_rad, int segments) {
  BSplineCurve curve;
  curve.degree = 3;
  curve.knots = {0, 0, 0, 0};
  const double h = angle_rad / segments;
  for (int i = 0; i < segments; ++i) {
    const double t0 = i * h, t1 = (i + 1) * h;
    const V p0(r * std::cos(t0), r * std::sin(t0), c * t0),
        p1(r * std::cos(t1), r * std::sin(t1), c * t1);
    if (i == 0) curve.control_points.push_back(p0);
    curve.control_points.push_back(p0 + h / 3 * HelixDerivatives(r, c, t0).d1);
    curve.control_points.push_back(p1 - h / 3 * HelixDerivatives(r, c, t1).d1);
    curve.control_points.push_back(p1);
    for (int m = 0; m < (i + 1 < segments ? 3 : 4); ++m) {
      curve.knots.push_back(i + 1 < segments ? (i + 1.0) / segments : 1.0);
    }
  }
  return curve;
}

TEST(Frenet, HermiteHelixBSplineApproachesTheClosedForms) {
  const double r = 3.0, c = 0.8;
  const double kappa = r / (r * r + c * c), tau = c / (r * r + c * c);
  // At the middles of the arcs the worst relative error of curvature and
  // torsion was measured as 2.5e-2, 1.6e-3 and 1.0e-4 for 16, 64 and 256
  // arcs over two turns: second order, so each 4x refinement must at least
  // halve it.
  double previous_error = 1e9;
  for (int segments : {16, 64, 256}) {
    const BSplineCurve helix = HermiteHelix(r, c, 4 * M_PI, segments);
    double error = 0;
    for (int i = 0; i < segments; ++i) {
      V d[4];
      helix.EvaluateDerivatives((i + 0.5) / segments, 3, d);
      error = std::max({error, std::abs(Curvature(d[1], d[2]) / kappa - 1),
                        std::abs(Torsion(d[1], d[2], d[3]) / tau - 1)});
    }
    EXPECT_LT(error, 0.5 * previous_error) << segments << " arcs";
    previous_error = error;
  }
  EXPECT_LT(previous_error, 1e-3);
}

TEST(Frenet, WorksOnOtherScalarTypes) {
  using VL = Vector3T<long double>;
  const VL d1(-3, 0, 0.5), d2(0, -3, 0), d3(3, 0, 0);  // helix r = 3, c = 0.5 at t = pi/2
  EXPECT_NEAR(static_cast<double>(Torsion(d1, d2, d3)), 0.5 / 9.25, kAnalytic);
}

}  // namespace
}  // namespace tpfit
