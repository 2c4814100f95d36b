#include "solvers/smoothing_options.h"

namespace tpfit {

const char* SmoothingMethodName(SmoothingMethod method) {
  switch (method) {
    case SmoothingMethod::kPenalty: return "penalty";
    case SmoothingMethod::kAugmentedLagrangian: return "augmented_lagrangian";
    case SmoothingMethod::kExact: return "exact";
  }
  return "unknown";
}

const char* SmoothingFormName(SmoothingForm form) {
  return form == SmoothingForm::kConvex ? "convex" : "literal";
}

bool ParseSmoothingMethod(const std::string& text, SmoothingMethod* method) {
  for (SmoothingMethod m : {SmoothingMethod::kPenalty, SmoothingMethod::kAugmentedLagrangian,
                            SmoothingMethod::kExact}) {
    if (text == SmoothingMethodName(m)) {
      *method = m;
      return true;
    }
  }
  return false;
}

bool ParseSmoothingForm(const std::string& text, SmoothingForm* form) {
  if (text == "convex") *form = SmoothingForm::kConvex;
  else if (text == "literal") *form = SmoothingForm::kLiteral;
  else return false;
  return true;
}

bool SmoothingOptions::IsValid(std::string* why) const {
  auto fail = [why](const char* what) {
    if (why != nullptr) *why = what;
    return false;
  };
  if (!(mu >= 0.0 && mu <= 1.0)) return fail("mu must lie in [0, 1]");
  if (!(stretch_weight >= 0.0) || !(shape_weight >= 0.0)) return fail("weights must be >= 0");
  if (!(StretchWeight() + ShapeWeight() > 0.0)) return fail("objective weights are all 0");
  if (!(constraint_tolerance > 0.0)) return fail("constraint_tolerance must be > 0");
  if (!(objective_tolerance > 0.0)) return fail("objective_tolerance must be > 0");
  if (max_inner_iterations < 1) return fail("max_inner_iterations must be >= 1");
  std::string schedule_why;
  if (!schedule.IsValid(&schedule_why)) {
    if (why != nullptr) *why = "schedule." + schedule_why;
    return false;
  }
  return true;
}

double SmoothingOptions::StretchWeight() const {
  return stretch_weight * (form == SmoothingForm::kConvex ? 1.0 - mu : 1.0);
}

double SmoothingOptions::ShapeWeight() const { return shape_weight * mu; }

}  // namespace tpfit
