#include "solvers/penalty_outer_loop.h"

#include <glog/logging.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace tpfit {

bool PenaltySchedule::IsValid(std::string* why) const {
  auto fail = [why](const char* what) {
    if (why != nullptr) *why = what;
    return false;
  };
  if (!(initial_weight > 0.0) || !std::isfinite(initial_weight)) {
    return fail("initial_weight must be a positive number");
  }
  if (!(growth > 1.0) || !std::isfinite(growth)) return fail("growth must be > 1");
  if (!(max_weight >= initial_weight) || !std::isfinite(max_weight)) {
    return fail("max_weight must be finite and >= initial_weight");
  }
  if (!(required_decrease > 0.0 && required_decrease < 1.0)) {
    return fail("required_decrease must lie in (0, 1)");
  }
  if (max_outer_iterations < 1) return fail("max_outer_iterations must be >= 1");
  return true;
}

OuterLoopResult RunPenaltyOuterLoop(bool augmented_lagrangian, const PenaltySchedule& schedule,
                                    const std::function<OuterStep(double weight)>& solve,
                                    const std::function<void(double weight)>& update_multipliers) {
  std::string why;
  DCHECK(schedule.IsValid(&why)) << why;  // validated at the boundary
  OuterLoopResult result;
  double weight = schedule.initial_weight;
  double previous_violation = std::numeric_limits<double>::infinity();
  while (result.iterations < schedule.max_outer_iterations && weight <= schedule.max_weight) {
    const OuterStep step = solve(weight);
    ++result.iterations;
    result.final_weight = weight;
    if (step.converged) {
      result.converged = true;
      break;
    }
    if (augmented_lagrangian) {
      update_multipliers(weight);
      if (step.violation > schedule.required_decrease * previous_violation) {
        weight = std::min(weight * schedule.growth, schedule.max_weight);
      }
    } else {
      weight *= schedule.growth;
    }
    previous_violation = step.violation;
  }
  return result;
}

}  // namespace tpfit
