#pragma once
// The outer loop shared by the constrained solvers (point smoothing's
// spread constraint, the blend's curvature-vector conditions): a quadratic
// penalty of weight w, or an augmented Lagrangian that also moves multiplier
// estimates, around an inner Ceres solve.
//
//   penalty: w = w0, w0 g, w0 g^2, ... while w <= max_weight;
//   AL:      after each step the caller updates its multipliers
//            (lambda += w c); w = min(w g, max_weight) unless the violation
//            fell below required_decrease times the previous one.
// Both stop at the first converged step or after max_outer_iterations.

#include <functional>
#include <string>

namespace tpfit {

// One schedule type for every penalty/AL solver (dimensionless weights; what
// the weight multiplies is each solver's business).
struct PenaltySchedule {
  double initial_weight = 10.0;     // weight of the first outer iteration (> 0)
  double growth = 10.0;             // factor when the weight grows (> 1)
  double max_weight = 1e14;         // cap (>= initial_weight)
  double required_decrease = 0.25;  // AL: grow unless violation < this * previous, in (0, 1)
  int max_outer_iterations = 40;    // inner solves at most (>= 1)

  bool IsValid(std::string* why) const;
};

struct OuterStep {
  double violation = 0.0;  // the caller's constraint measure after the solve (>= 0)
  bool converged = false;  // the caller's stopping rule holds
};

struct OuterLoopResult {
  int iterations = 0;  // inner solves run
  bool converged = false;
  double final_weight = 0.0;  // weight of the last solve
};

// `solve(w)` runs the inner problem at weight w (with the caller's current
// multipliers in AL) and reports; `update_multipliers(w)` is called in AL
// after every step that did not converge, before the weight may grow.
OuterLoopResult RunPenaltyOuterLoop(bool augmented_lagrangian, const PenaltySchedule& schedule,
                                    const std::function<OuterStep(double weight)>& solve,
                                    const std::function<void(double weight)>& update_multipliers);

}  // namespace tpfit
