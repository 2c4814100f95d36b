#include "solvers/smoothing_ceres_problem.h"

#include <glog/logging.h>

#include "problems/smoothing_shape_residual.h"
#include "problems/smoothing_spread_residual.h"
#include "problems/smoothing_stretch_residual.h"

namespace tpfit {

SmoothingInnerSolve SolveSmoothingInner(const SmoothingPoints& original,
                                        const SmoothingOptions& options, double rho,
                                        double shift, SmoothingPoints* x) {
  const int n = static_cast<int>(original.size());
  CHECK_GE(n, 3);
  CHECK_EQ(static_cast<int>(x->size()), n);
  ceres::Problem problem;
  std::vector<double*> blocks(n);
  for (int i = 0; i < n; ++i) {
    blocks[i] = (*x)[i].data();
    problem.AddParameterBlock(blocks[i], 3);
  }
  // Fixed ends: they still appear in the stretch and spread residuals.
  problem.SetParameterBlockConstant(blocks[0]);
  problem.SetParameterBlockConstant(blocks[n - 1]);
  const double ws = options.StretchWeight();
  const double wp = options.ShapeWeight();
  if (ws > 0.0) {
    for (int i = 0; i + 1 < n; ++i) {
      problem.AddResidualBlock(SmoothingStretchResidual::Create(ws), nullptr, blocks[i],
                               blocks[i + 1]);
    }
  }
  if (wp > 0.0) {
    for (int i = 1; i + 1 < n; ++i) {
      problem.AddResidualBlock(SmoothingShapeResidual::Create(original[i], wp), nullptr,
                               blocks[i]);
    }
  }
  const Eigen::Vector3d pm = Centroid(original);
  const double c = SpreadAbout(original, pm);
  if (rho > 0.0 && c > 0.0) {
    problem.AddResidualBlock(SmoothingSpreadResidual::Create(n, pm, c, rho, shift), nullptr,
                             blocks);
  }
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = options.max_inner_iterations;
  so.function_tolerance = 1e-16;
  so.gradient_tolerance = 1e-16;
  so.parameter_tolerance = 1e-14;
  so.num_threads = 1;
  so.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  VLOG(2) << summary.FullReport();
  return {static_cast<int>(summary.iterations.size()), summary.IsSolutionUsable()};
}

}  // namespace tpfit
