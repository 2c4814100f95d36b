#pragma once
// Helpers shared by the residual tests: evaluate a cost function with and
// without Jacobians, and probe it with ceres::GradientChecker.

#include <ceres/ceres.h>
#include <ceres/gradient_checker.h>
#include <gtest/gtest.h>

#include <vector>

namespace tpfit {

inline std::vector<double> EvaluateResiduals(const ceres::CostFunction& cost,
                                             const std::vector<const double*>& params,
                                             bool with_jacobians) {
  std::vector<double> residuals(cost.num_residuals());
  std::vector<std::vector<double>> jac_storage;
  std::vector<double*> jacobians;
  for (int size : cost.parameter_block_sizes()) {
    jac_storage.emplace_back(static_cast<std::size_t>(size) * cost.num_residuals());
    jacobians.push_back(jac_storage.back().data());
  }
  EXPECT_TRUE(cost.Evaluate(params.data(), residuals.data(),
                            with_jacobians ? jacobians.data() : nullptr));
  return residuals;
}

// True when the analytic/autodiff Jacobians match central finite differences
// to `relative_precision`.
inline bool JacobiansMatchFiniteDifferences(const ceres::CostFunction& cost,
                                            const std::vector<const double*>& params,
                                            double relative_precision) {
  ceres::NumericDiffOptions numeric;
  const std::vector<const ceres::Manifold*>* no_manifolds = nullptr;
  ceres::GradientChecker checker(&cost, no_manifolds, numeric);
  ceres::GradientChecker::ProbeResults results;
  const bool ok = checker.Probe(params.data(), relative_precision, &results);
  if (!ok) ADD_FAILURE() << results.error_log;
  return ok;
}

}  // namespace tpfit
