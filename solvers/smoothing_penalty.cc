// Quadratic-penalty smoothing: minimise F + (rho/2) C (g/C)^2 for rho on
// options.schedule (solvers/penalty_outer_loop.h; warm-started), until
// |g|/C <= constraint_tolerance or rho exceeds the schedule's cap. The penalty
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
  DCHECK(options.IsValid(&why)) << why;  // validated at the boundary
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
      const OuterLoopResult loop = RunPenaltyOuterLoop(
          /*augmented_lagrangian=*/false, options.schedule,
          [&](double rho) {
            const SmoothingInnerSolve s =
                SolveSmoothingInner(original, options, rho, 0.0, &result.points);
            rep.inner_iterations += s.iterations;
            rep.constraint_violation = RelativeSpreadViolation(result.points, original);
            rep.multiplier = rho * rep.constraint_violation;
            return OuterStep{rep.constraint_violation,
                             s.usable && rep.constraint_violation <= options.constraint_tolerance};
          },
          nullptr);
      rep.iterations = loop.iterations;
      rep.usable = loop.converged;
    }
  }
  rep.objective = SmoothingObjective(result.points, original, options.StretchWeight(),
                                     options.ShapeWeight());
  rep.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace tpfit
