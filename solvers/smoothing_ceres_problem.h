#pragma once
// The Ceres inner problem shared by the penalty and augmented-Lagrangian
// smoothing solvers: every point a 3-vector parameter block, the two end
// blocks constant (SetParameterBlockConstant: subsections must join), stretch
// residuals per segment, shape residuals per interior point, and, when
// rho > 0, the spread residual sqrt(rho C) (g/C + shift)
// (problems/smoothing_spread_residual.h).

#include <ceres/ceres.h>

#include "solvers/smoothing_problem.h"

namespace tpfit {

struct SmoothingInnerSolve {
  int iterations = 0;
  bool usable = false;
};

// Minimises from `x` (in place, x.size() == original.size() >= 3).
SmoothingInnerSolve SolveSmoothingInner(const SmoothingPoints& original,
                                        const SmoothingOptions& options, double rho,
                                        double shift, SmoothingPoints* x);

}  // namespace tpfit
