#include <ceres/ceres.h>
#include <ceres/gradient_checker.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <memory>
#include <vector>

#include "problems/smoothing_shape_residual.h"
#include "problems/smoothing_spread_residual.h"
#include "problems/smoothing_stretch_residual.h"

namespace tpfit {
namespace {

constexpr double kTol = 1e-12;
constexpr double kGradientCheckPrecision = 1e-8;

void ExpectGradientsMatch(const ceres::CostFunction* cost, std::vector<double*> params) {
  ceres::NumericDiffOptions nd;
  const std::vector<const ceres::Manifold*>* no_manifolds = nullptr;
  ceres::GradientChecker checker(cost, no_manifolds, nd);
  ceres::GradientChecker::ProbeResults results;
  EXPECT_TRUE(checker.Probe(params.data(), kGradientCheckPrecision, &results))
      << results.error_log;
}

// Evaluates with and without Jacobians and checks both give the residuals.
std::vector<double> Evaluate(const ceres::CostFunction* cost, std::vector<double*> params) {
  std::vector<double> r(cost->num_residuals()), r2(cost->num_residuals());
  EXPECT_TRUE(cost->Evaluate(params.data(), r.data(), nullptr));
  std::vector<std::vector<double>> jac;
  std::vector<double*> jac_ptrs;
  for (int size : cost->parameter_block_sizes()) {
    jac.emplace_back(size * cost->num_residuals());
  }
  for (auto& j : jac) jac_ptrs.push_back(j.data());
  EXPECT_TRUE(cost->Evaluate(params.data(), r2.data(), jac_ptrs.data()));
  for (std::size_t k = 0; k < r.size(); ++k) EXPECT_DOUBLE_EQ(r[k], r2[k]);
  return r;
}

TEST(SmoothingStretchResidual, HandComputedValueAndGradient) {
  std::unique_ptr<ceres::CostFunction> cost(SmoothingStretchResidual::Create(4.0));
  double a[3] = {1, 2, 3}, b[3] = {2, 0, 7};
  const std::vector<double> r = Evaluate(cost.get(), {a, b});
  // sqrt(4) * (b - a) = 2 * (1, -2, 4)
  EXPECT_NEAR(r[0], 2.0, kTol);
  EXPECT_NEAR(r[1], -4.0, kTol);
  EXPECT_NEAR(r[2], 8.0, kTol);
  ExpectGradientsMatch(cost.get(), {a, b});
  double same[3] = {1, 2, 3};  // repeated point: zero residual
  EXPECT_NEAR(Evaluate(cost.get(), {a, same})[0], 0.0, kTol);
  ExpectGradientsMatch(cost.get(), {a, same});
}

TEST(SmoothingShapeResidual, HandComputedValueAndGradient) {
  std::unique_ptr<ceres::CostFunction> cost(
      SmoothingShapeResidual::Create(Eigen::Vector3d(1, 1, 1), 0.25));
  double x[3] = {3, 1, -1};
  const std::vector<double> r = Evaluate(cost.get(), {x});
  // 0.5 * (2, 0, -2)
  EXPECT_NEAR(r[0], 1.0, kTol);
  EXPECT_NEAR(r[1], 0.0, kTol);
  EXPECT_NEAR(r[2], -1.0, kTol);
  ExpectGradientsMatch(cost.get(), {x});
}

TEST(SmoothingSpreadResidual, HandComputedValueAndGradient) {
  // Centroid 0, C = 8, rho = 2, shift = 0.5; points (2,0,0) and (0,0,3):
  // sum |x - P_m|^2 = 13, r = sqrt(2 * 8) * ((13 - 8)/8 + 0.5) = 4 * 1.125.
  std::unique_ptr<ceres::CostFunction> cost(
      SmoothingSpreadResidual::Create(2, Eigen::Vector3d::Zero(), 8.0, 2.0, 0.5));
  double a[3] = {2, 0, 0}, b[3] = {0, 0, 3};
  EXPECT_NEAR(Evaluate(cost.get(), {a, b})[0], 4.5, kTol);
  ExpectGradientsMatch(cost.get(), {a, b});
  // Feasible points with no shift: zero residual; the gradient still exists.
  std::unique_ptr<ceres::CostFunction> feasible(
      SmoothingSpreadResidual::Create(2, Eigen::Vector3d::Zero(), 13.0, 1.0, 0.0));
  EXPECT_NEAR(Evaluate(feasible.get(), {a, b})[0], 0.0, kTol);
  ExpectGradientsMatch(feasible.get(), {a, b});
}

TEST(SmoothingSpreadResidual, GradientCheckWithManyBlocks) {
  // More blocks than the dynamic autodiff stride (12 parameters).
  constexpr int kPoints = 9;
  std::vector<std::array<double, 3>> pts(kPoints);
  std::vector<double*> params;
  for (int i = 0; i < kPoints; ++i) {
    pts[i] = {0.3 * i, std::sin(i), 0.1 * i * i};
    params.push_back(pts[i].data());
  }
  std::unique_ptr<ceres::CostFunction> cost(
      SmoothingSpreadResidual::Create(kPoints, Eigen::Vector3d(1, 0, 2), 20.0, 3.0, -0.1));
  ExpectGradientsMatch(cost.get(), params);
}

}  // namespace
}  // namespace tpfit
