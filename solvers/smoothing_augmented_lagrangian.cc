// Augmented-Lagrangian smoothing. Outer loop k: minimise (Ceres)
//   F(X) + lambda C (g/C) + (rho/2) C (g/C)^2
// through the shifted residual sqrt(rho C) (g/C + lambda/rho), then
//   lambda += rho * g/C;
//   rho *= rho_growth when |g|/C did not drop below
//          required_violation_decrease times its previous value.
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
  CHECK(options.IsValid(&why)) << why;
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
      double rho = options.initial_rho;
      double previous_violation = std::numeric_limits<double>::infinity();
      double previous_objective = std::numeric_limits<double>::infinity();
      rep.usable = false;
      while (c > 0.0 && rep.iterations < options.max_outer_iterations) {
        const SmoothingInnerSolve s =
            SolveSmoothingInner(original, options, rho, lambda / rho, &result.points);
        ++rep.iterations;
        rep.inner_iterations += s.iterations;
        const double h = (SpreadAbout(result.points, pm) - c) / c;
        const double f = SmoothingObjective(result.points, original, ws, wp);
        const double violation = std::abs(h);
        if (s.usable && violation <= options.constraint_tolerance &&
            std::abs(f - previous_objective) <= options.objective_tolerance * std::abs(f)) {
          rep.usable = true;
          break;
        }
        lambda += rho * h;
        if (violation > options.required_violation_decrease * previous_violation) {
          rho = std::min(rho * options.rho_growth, options.max_rho);
        }
        previous_violation = violation;
        previous_objective = f;
      }
      if (c == 0.0) rep.usable = true;
      rep.multiplier = lambda;
      rep.constraint_violation = RelativeSpreadViolation(result.points, original);
    }
  }
  rep.objective = SmoothingObjective(result.points, original, ws, wp);
  rep.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace tpfit
