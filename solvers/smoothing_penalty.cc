// Quadratic-penalty smoothing: minimise F + (rho/2) C (g/C)^2 for
// rho = initial_rho, initial_rho * rho_growth, ... (warm-started), until
// |g|/C <= constraint_tolerance or rho exceeds max_rho. The penalty
// minimiser violates the constraint by O(1/rho), so this needs large rho;
// report.multiplier is the implied multiplier rho * g / C of the last solve.

#include <glog/logging.h>

#include <chrono>
#include <string>

#include "solvers/smoothing_ceres_problem.h"
#include "solvers/smoothing_problem.h"

namespace tpfit {

SmoothingResult SmoothPointsPenalty(const SmoothingPoints& original,
                                    const SmoothingOptions& options) {
  std::string why;
  CHECK(options.IsValid(&why)) << why;
  const auto start = std::chrono::steady_clock::now();
  SmoothingResult result;
  result.points = original;
  SmoothingReport& rep = result.report;
  rep.usable = true;
  if (original.size() >= 3) {
    if (!options.constrain_spread) {
      const SmoothingInnerSolve s = SolveSmoothingInner(original, options, 0.0, 0.0, &result.points);
      rep.iterations = 1;
      rep.inner_iterations = s.iterations;
      rep.usable = s.usable;
    } else {
      rep.usable = false;
      for (double rho = options.initial_rho; rho <= options.max_rho && rep.iterations <
           options.max_outer_iterations; rho *= options.rho_growth) {
        const SmoothingInnerSolve s =
            SolveSmoothingInner(original, options, rho, 0.0, &result.points);
        ++rep.iterations;
        rep.inner_iterations += s.iterations;
        rep.constraint_violation = RelativeSpreadViolation(result.points, original);
        rep.multiplier = rho * rep.constraint_violation;
        if (s.usable && rep.constraint_violation <= options.constraint_tolerance) {
          rep.usable = true;
          break;
        }
      }
    }
  }
  rep.objective = SmoothingObjective(result.points, original, options.StretchWeight(),
                                     options.ShapeWeight());
  rep.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace tpfit
