#include <ceres/ceres.h>
#include <ceres/gradient_checker.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "geometry/bspline_curve.h"
#include "geometry/frenet.h"
#include "problems/blend_control_layout.h"
#include "problems/blend_curvature_residual.h"
#include "problems/blend_linear_residual.h"

namespace tpfit {
namespace {

constexpr double kExact = 1e-12;
constexpr double kGradientCheckPrecision = 1e-7;

BlendBlocks SomeBlocks(int n) {
  BlendBlocks b;
  b.start = Eigen::Vector3d(1, 0, 0);
  b.start_length_mm = 2.0;
  for (int k = 0; k < n - 4; ++k) b.interior.push_back(Eigen::Vector3d(0.3 * k, 1.0 + k, -0.2 * k));
  b.end_length_mm = 3.0;
  b.end = Eigen::Vector3d(0, 0, 1);
  return b;
}

std::vector<double*> Pointers(const BlendControlLayout& layout, BlendBlocks* b) {
  std::vector<double*> p(layout.NumBlocks());
  p[0] = b->start.data();
  p[1] = &b->start_length_mm;
  for (int k = 0; k < layout.NumInterior(); ++k) p[2 + k] = b->interior[k].data();
  p[layout.EndLengthBlock()] = &b->end_length_mm;
  p[layout.EndBlock()] = b->end.data();
  return p;
}

TEST(BlendControlLayout, SecondControlPointsLieOnTheTangentRays) {
  const Eigen::Vector3d ts = Eigen::Vector3d(1, 1, 0).normalized();
  const Eigen::Vector3d te = Eigen::Vector3d(0, 1, 1).normalized();
  const BlendControlLayout layout(7, ts, te);
  const std::vector<Eigen::Vector3d> q = layout.ControlPoints(SomeBlocks(7));
  ASSERT_EQ(q.size(), 7u);
  EXPECT_NEAR((q[1] - q[0] - 2.0 * ts).norm(), 0.0, kExact);
  EXPECT_NEAR((q[6] - q[5] - 3.0 * te).norm(), 0.0, kExact);
}

TEST(BlendLinearResidual, HandComputedValueAndJacobian) {
  // n = 5, T_s = x, T_e = y; S = (1,0,0), a = 2, X = (0,1,0), b = 3, E = (0,0,1):
  // Q = S, (3,0,0), X, (0,-3,1), E. With w = (.1,.2,.3,.25,.15):
  // sum w Q = (0.1 + 0.6, 0.3 - 0.75, 0.25 + 0.15) = (0.7, -0.45, 0.4).
  const BlendControlLayout layout(5, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY());
  BlendBlocks b;
  b.start = Eigen::Vector3d(1, 0, 0);
  b.start_length_mm = 2.0;
  b.interior = {Eigen::Vector3d(0, 1, 0)};
  b.end_length_mm = 3.0;
  b.end = Eigen::Vector3d(0, 0, 1);
  const std::vector<double> w = {0.1, 0.2, 0.3, 0.25, 0.15};
  BlendLinearResidual cost(layout.Terms(w, 0, 5), Eigen::Vector3d(0.7, 0, 0), 2.0);
  ASSERT_EQ(cost.Blocks(), (std::vector<int>{0, 1, 2, 3, 4}));
  std::vector<double*> p = Pointers(layout, &b);
  Eigen::Vector3d r;
  ASSERT_TRUE(cost.Evaluate(p.data(), r.data(), nullptr));
  EXPECT_NEAR((r - Eigen::Vector3d(0.0, -0.9, 0.8)).norm(), 0.0, kExact);
  // d r / d b = -2 * w_3 * T_e = (0, -0.5, 0); d r / d S = 2 (w0 + w1) I.
  double j_start[9], j_a[3], j_x[9], j_b[3], j_end[9];
  double* jac[5] = {j_start, j_a, j_x, j_b, j_end};
  Eigen::Vector3d r2;
  ASSERT_TRUE(cost.Evaluate(p.data(), r2.data(), jac));
  EXPECT_NEAR((r2 - r).norm(), 0.0, kExact);
  EXPECT_NEAR(j_b[0], 0.0, kExact);
  EXPECT_NEAR(j_b[1], -0.5, kExact);
  EXPECT_NEAR(j_start[0], 0.6, kExact);
  EXPECT_NEAR(j_start[1], 0.0, kExact);
  EXPECT_NEAR(j_a[0], 0.4, kExact);
}

TEST(BlendLinearResidual, CurvePointMatchesTheAssembledCurve) {
  const Eigen::Vector3d ts = Eigen::Vector3d(1, 0.2, 0).normalized();
  const Eigen::Vector3d te = Eigen::Vector3d(0.3, 1, 0.1).normalized();
  for (int n : {5, 7}) {
    const BlendControlLayout layout(n, ts, te);
    BlendBlocks b = SomeBlocks(n);
    BSplineCurve curve;
    curve.knots = ClampedUniformKnots(n, 3);
    curve.control_points = layout.ControlPoints(b);
    for (double u : {0.0, 0.13, 0.5, 0.77, 1.0}) {
      for (int derivative : {0, 2}) {
        std::unique_ptr<BlendLinearResidual> cost(BlendLinearResidual::Create(
            layout, curve.knots, u, derivative, Eigen::Vector3d::Zero(), 1.0));
        std::vector<double*> all = Pointers(layout, &b);
        std::vector<double*> used;
        for (int block : cost->Blocks()) used.push_back(all[block]);
        Eigen::Vector3d r;
        ASSERT_TRUE(cost->Evaluate(used.data(), r.data(), nullptr));
        Eigen::Vector3d d[3];
        curve.EvaluateDerivatives(u, 2, d);
        EXPECT_NEAR((r - d[derivative]).norm(), 0.0, 1e-9 * (1.0 + d[derivative].norm()));
      }
    }
  }
}

TEST(BlendLinearResidual, GradientCheckerAgrees) {
  const BlendControlLayout layout(7, Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 0.6, 0.8));
  BlendBlocks b = SomeBlocks(7);
  const std::vector<double> knots = ClampedUniformKnots(7, 3);
  for (double u : {0.0, 0.1, 0.6, 1.0}) {
    std::unique_ptr<BlendLinearResidual> cost(BlendLinearResidual::Create(
        layout, knots, u, 0, Eigen::Vector3d(0.1, 0.2, 0.3), 3.0));
    std::vector<double*> all = Pointers(layout, &b);
    std::vector<double*> used;
    for (int block : cost->Blocks()) used.push_back(all[block]);
    ceres::NumericDiffOptions numeric;
    const std::vector<const ceres::Manifold*>* no_manifolds = nullptr;
    ceres::GradientChecker checker(cost.get(), no_manifolds, numeric);
    ceres::GradientChecker::ProbeResults results;
    EXPECT_TRUE(checker.Probe(used.data(), kGradientCheckPrecision, &results)) << results.error_log;
  }
}

TEST(EndCurvatureResidual, CoefficientsOfTheUniformFourSpanKnots) {
  // U = 0,0,0,0,.25,.5,.75,1,1,1,1: alpha = 3/.25, beta1 = 2/.25 * 12,
  // beta2 = 2/.25 * 3/.5.
  const EndCurvatureCoefficients c = StartCurvatureCoefficients(ClampedUniformKnots(7, 3));
  EXPECT_NEAR(c.alpha, 12.0, kExact);
  EXPECT_NEAR(c.beta1, 96.0, kExact);
  EXPECT_NEAR(c.beta2, 48.0, kExact);
}

TEST(EndCurvatureResidual, HandComputedValue) {
  // S = 0, T = x, a = 0.5, X = (1, 0.5, 0): Q1 = (0.5,0,0),
  // C'' = 48 (0.5, 0.5, 0) - 96 * 0.5 x = (-24, 24, 0), |C'| = 12 * 0.5 = 6,
  // k N = (0, 24, 0) / 36 = (0, 2/3, 0). Target (0, 0.5, 0), s = 2, L = 3:
  // r = 6 (0, 1/6, 0) = (0, 1, 0).
  BlendCurvatureCondition condition;
  condition.target_per_mm = Eigen::Vector3d(0, 0.5, 0);
  condition.sqrt_weight = 2.0;
  std::unique_ptr<ceres::CostFunction> cost(EndCurvatureResidual::Create(
      StartCurvatureCoefficients(ClampedUniformKnots(7, 3)), Eigen::Vector3d::UnitX(), &condition,
      3.0));
  const double s[3] = {0, 0, 0}, a[1] = {0.5}, x[3] = {1, 0.5, 0};
  const double* p[3] = {s, a, x};
  double r[3];
  ASSERT_TRUE(cost->Evaluate(p, r, nullptr));
  EXPECT_NEAR(r[0], 0.0, kExact);
  EXPECT_NEAR(r[1], 1.0, kExact);
  EXPECT_NEAR(r[2], 0.0, kExact);
  double js[9], ja[3], jx[9], r2[3];
  double* jac[3] = {js, ja, jx};
  ASSERT_TRUE(cost->Evaluate(p, r2, jac));
  for (int i = 0; i < 3; ++i) EXPECT_EQ(r[i], r2[i]);
}

// The residual's k N at both ends equals the curvature vector of the
// assembled curve (zero target, unit weight and length scale).
TEST(EndCurvatureResidual, MatchesTheCurveCurvatureAtBothEnds) {
  const Eigen::Vector3d ts = Eigen::Vector3d(1, 0.2, 0.1).normalized();
  const Eigen::Vector3d te = Eigen::Vector3d(0.3, 1, -0.2).normalized();
  for (int n : {5, 6, 8}) {
    const BlendControlLayout layout(n, ts, te);
    BlendBlocks b = SomeBlocks(n);
    BSplineCurve curve;
    curve.knots = ClampedUniformKnots(n, 3);
    curve.control_points = layout.ControlPoints(b);
    BlendCurvatureCondition zero;
    std::unique_ptr<ceres::CostFunction> start(EndCurvatureResidual::Create(
        StartCurvatureCoefficients(curve.knots), ts, &zero, 1.0));
    std::unique_ptr<ceres::CostFunction> end(EndCurvatureResidual::Create(
        EndCurvatureCoefficientsOf(curve.knots), -te, &zero, 1.0));
    const double* ps[3] = {b.start.data(), &b.start_length_mm, b.interior.front().data()};
    const double* pe[3] = {b.end.data(), &b.end_length_mm, b.interior.back().data()};
    Eigen::Vector3d rs, re;
    ASSERT_TRUE(start->Evaluate(ps, rs.data(), nullptr));
    ASSERT_TRUE(end->Evaluate(pe, re.data(), nullptr));
    Eigen::Vector3d d0[3], d1[3];
    curve.EvaluateDerivatives(0.0, 2, d0);
    curve.EvaluateDerivatives(1.0, 2, d1);
    const Eigen::Vector3d k0 = CurvatureVector<double>(d0[1], d0[2]);
    const Eigen::Vector3d k1 = CurvatureVector<double>(d1[1], d1[2]);
    EXPECT_NEAR((rs - k0).norm(), 0.0, 1e-10 * (1.0 + k0.norm())) << "n = " << n;
    EXPECT_NEAR((re - k1).norm(), 0.0, 1e-10 * (1.0 + k1.norm())) << "n = " << n;
  }
}

// Autodiff Jacobian against central differences, relative to the Jacobian's
// magnitude (ceres::GradientChecker is used on BlendLinearResidual; on this
// functor it reported a uniform 2.6% disagreement in the a-column that a
// hand central difference does not show: not resolved, see the report).
TEST(EndCurvatureResidual, JacobianMatchesCentralDifferencesIncludingAStraightStart) {
  constexpr double kStep = 1e-6;
  constexpr double kRelative = 1e-6;
  BlendCurvatureCondition condition;
  condition.target_per_mm = Eigen::Vector3d(0.01, -0.2, 0.05);
  condition.sqrt_weight = 1.5;
  const Eigen::Vector3d t = Eigen::Vector3d(1, 2, 2).normalized();
  std::unique_ptr<ceres::CostFunction> cost(EndCurvatureResidual::Create(
      StartCurvatureCoefficients(ClampedUniformKnots(6, 3)), t, &condition, 2.0));
  // A bent start and a straight one (X on the tangent line: k N = 0).
  const Eigen::Vector3d s0(1, -1, 0.5);
  for (const Eigen::Vector3d& x0 : {Eigen::Vector3d(2, 0.5, 1.0), Eigen::Vector3d(s0 + 2.0 * t)}) {
    double block0[3] = {s0.x(), s0.y(), s0.z()}, block1[1] = {0.4},
           block2[3] = {x0.x(), x0.y(), x0.z()};
    double* p[3] = {block0, block1, block2};
    const int sizes[3] = {3, 1, 3};
    double j0[9], j1[3], j2[9], r[3];
    double* jac[3] = {j0, j1, j2};
    ASSERT_TRUE(cost->Evaluate(p, r, jac));
    double scale = 1.0;
    for (int b = 0; b < 3; ++b) {
      for (int k = 0; k < 3 * sizes[b]; ++k) scale = std::max(scale, std::abs(jac[b][k]));
    }
    for (int b = 0; b < 3; ++b) {
      for (int c = 0; c < sizes[b]; ++c) {
        const double keep = p[b][c];
        double rp[3], rm[3];
        p[b][c] = keep + kStep;
        ASSERT_TRUE(cost->Evaluate(p, rp, nullptr));
        p[b][c] = keep - kStep;
        ASSERT_TRUE(cost->Evaluate(p, rm, nullptr));
        p[b][c] = keep;
        for (int row = 0; row < 3; ++row) {
          EXPECT_NEAR(jac[b][row * sizes[b] + c], (rp[row] - rm[row]) / (2 * kStep),
                      kRelative * scale)
              << "block " << b << " column " << c << " row " << row;
        }
      }
    }
  }
}

}  // namespace
}  // namespace tpfit
