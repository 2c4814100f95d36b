#include "solvers/control_point_fit.h"

#include <cmath>

namespace tpfit {

bool ControlPointFitOptions::IsValid(std::string* why) const {
  auto fail = [why](const std::string& w) {
    if (why != nullptr) *why = w;
    return false;
  };
  auto weight_ok = [](double w) { return std::isfinite(w) && w >= 0.0; };
  if (!weight_ok(stretch_weight)) return fail("stretch_weight must be finite and >= 0");
  if (!weight_ok(bend_weight)) return fail("bend_weight must be finite and >= 0");
  if (!weight_ok(torsion_weight)) return fail("torsion_weight must be finite and >= 0");
  if (foot_point_rounds < 0) return fail("foot_point_rounds < 0");
  if (!(tangential_weight >= 0.0 && tangential_weight <= 1.0)) {
    return fail("tangential_weight must be in [0, 1]");
  }
  if (!(target_residual_mm >= 0.0) || !std::isfinite(target_residual_mm)) {
    return fail("target_residual_mm must be finite and >= 0");
  }
  if (!(min_round_improvement >= 0.0 && min_round_improvement < 1.0)) {
    return fail("min_round_improvement must be in [0, 1)");
  }
  std::string projection_why;
  if (!projection.IsValid(&projection_why)) return fail("projection." + projection_why);
  if (auto_dense_max_control_points < 4) return fail("auto_dense_max_control_points < 4");
  if (fixed_parameter_max_iterations < 1) return fail("fixed_parameter_max_iterations < 1");
  if (free_parameter_max_iterations < 1) return fail("free_parameter_max_iterations < 1");
  if (!(function_tolerance > 0.0) || !(free_parameter_function_tolerance > 0.0) || !(gradient_tolerance > 0.0) ||
      !(parameter_tolerance > 0.0)) {
    return fail("Ceres tolerances must be > 0");
  }
  if (!(min_tangent_handle_mm >= 0.0)) return fail("min_tangent_handle_mm < 0");
  return true;
}

ceres::LinearSolverType ResolveLinearSolver(const ControlPointFitOptions& options,
                                            int num_control_points, bool free_parameters) {
  switch (options.linear_solver) {
    case LinearSolverChoice::kDenseQr:
      return ceres::DENSE_QR;
    case LinearSolverChoice::kDenseNormalCholesky:
      return ceres::DENSE_NORMAL_CHOLESKY;
    case LinearSolverChoice::kSparseNormalCholesky:
      return ceres::SPARSE_NORMAL_CHOLESKY;
    case LinearSolverChoice::kAuto:
      break;
  }
  const bool large = free_parameters || num_control_points > options.auto_dense_max_control_points;
  if (!large) return ceres::DENSE_NORMAL_CHOLESKY;
  return ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::SUITE_SPARSE)
             ? ceres::SPARSE_NORMAL_CHOLESKY
             : ceres::DENSE_QR;
}

}  // namespace tpfit
