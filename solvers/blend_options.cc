#include "solvers/blend_options.h"

#include <cmath>
#include <sstream>

namespace tpfit {

const char* BlendConstraintMethodName(BlendConstraintMethod method) {
  switch (method) {
    case BlendConstraintMethod::kPenalty:
      return "penalty";
    case BlendConstraintMethod::kAugmentedLagrangian:
      return "augmented_lagrangian";
  }
  return "unknown";
}

bool BlendOptions::IsValid(std::string* why) const {
  std::ostringstream out;
  auto positive = [](double x) { return std::isfinite(x) && x > 0.0; };
  auto non_negative = [](double x) { return std::isfinite(x) && x >= 0.0; };
  if (num_spans < 2) out << "num_spans must be >= 2, got " << num_spans << "; ";
  if (!non_negative(joint_weight)) out << "joint_weight must be >= 0; ";
  if (!non_negative(data_weight)) out << "data_weight must be >= 0; ";
  if (!non_negative(bend_weight)) out << "bend_weight must be >= 0; ";
  if (std::string w; !schedule.IsValid(&w)) out << "schedule." << w << "; ";
  if (!positive(curvature_relative_tolerance)) out << "curvature_relative_tolerance must be > 0; ";
  if (!positive(curvature_floor_per_mm)) out << "curvature_floor_per_mm must be > 0; ";
  if (max_inner_iterations < 1) out << "max_inner_iterations must be >= 1; ";
  if (!(min_tangent_length_fraction > 0.0 && min_tangent_length_fraction < 1.0)) {
    out << "min_tangent_length_fraction must be in (0, 1); ";
  }
  if (inflexion_samples < 2) out << "inflexion_samples must be >= 2; ";
  if (!(shrink_factor > 0.0 && shrink_factor < 1.0)) out << "shrink_factor must be in (0, 1); ";
  if (max_attempts < 1) out << "max_attempts must be >= 1; ";
  const std::string message = out.str();
  if (why != nullptr) *why = message;
  return message.empty();
}

}  // namespace tpfit
