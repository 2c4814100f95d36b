// Augmented-Lagrangian smoothing. Outer loop k: minimise (Ceres)
//   F(X) + lambda C (g/C) + (rho/2) C (g/C)^2
// through the shifted residual sqrt(rho C) (g/C + lambda/rho), then
//   lambda += rho * g/C;
//   rho grows on options.schedule (solvers/penalty_outer_loop.h) when |g|/C
//          did not drop below schedule.required_decrease times its previous value.
// Stops when |g|/C <= constraint_tolerance and the objective changed by at
// most objective_tolerance (relative) since the previous outer iteration.
// F is Ceres' cost, half of f; report.multiplier is lambda for F and g/C.

#include <glog/logging.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include "solvers/smoothing_ceres_problem.h"
#include "solvers/smoothing_problem.h"

namespace tpfit {

SmoothingResult SmoothPointsAugmentedLagrangian(const SmoothingPoints& original,
                                                const SmoothingOptions& options) {
  std::string why;
  DCHECK(options.IsValid(&why)) << why;  // validated at the boundary
  const auto start = std::chrono::steady_clock::now();
  SmoothingResult result;
  result.points = original;
  SmoothingReport& rep = result.report;
  rep.usable = true;
  const double ws = options.StretchWeight();
  const double wp = options.ShapeWeight();
  if (original.size() >= 3) {
    if (!options.constrain_spread) {
      const SmoothingInnerSolve s = SolveSmoothingInner(original, options, 0.0, 0.0, &result.points);
      rep.iterations = 1;
      rep.inner_iterations = s.iterations;
      rep.usable = s.usable;
    } else {
      const Eigen::Vector3d pm = Centroid(original);
      const double c = SpreadAbout(original, pm);
      double lambda = 0.0;
      double h = 0.0;  // g/C of the last solve
      double previous_objective = std::numeric_limits<double>::infinity();
      rep.usable = c == 0.0;  // nothing to constrain
      if (c > 0.0) {
        const OuterLoopResult loop = RunPenaltyOuterLoop(
            /*augmented_lagrangian=*/true, options.schedule,
            [&](double rho) {
              const SmoothingInnerSolve s =
                  SolveSmoothingInner(original, options, rho, lambda / rho, &result.points);
              rep.inner_iterations += s.iterations;
              h = (SpreadAbout(result.points, pm) - c) / c;
              const double f = SmoothingObjective(result.points, original, ws, wp);
              const bool converged =
                  s.usable && std::abs(h) <= options.constraint_tolerance &&
                  std::abs(f - previous_objective) <= options.objective_tolerance * std::abs(f);
              previous_objective = f;
              return OuterStep{std::abs(h), converged};
            },
            [&](double rho) { lambda += rho * h; });
        rep.iterations = loop.iterations;
        rep.usable = loop.converged;
      }
      rep.multiplier = lambda;
      rep.constraint_violation = RelativeSpreadViolation(result.points, original);
    }
  }
  rep.objective = SmoothingObjective(result.points, original, ws, wp);
  rep.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace tpfit
