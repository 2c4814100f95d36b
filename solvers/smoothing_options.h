#pragma once
// Options of point smoothing (paper section 2.4, eq. 3) and the per-solve
// report every smoothing solver returns.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "solvers/penalty_outer_loop.h"

namespace tpfit {

enum class SmoothingMethod {
  kPenalty,              // quadratic penalty, growing weight (Ceres)
  kAugmentedLagrangian,  // multiplier updates around Ceres inner solves
  kExact,                // secular equation of the Lagrange conditions
};
enum class SmoothingForm {
  // (1 - mu) * stretch + mu * shape: mu = 1 returns the input, mu -> 0 is
  // pure stretch. The default (READING_NOTES.md point 1).
  kConvex,
  // stretch + mu * shape, as eq. (3) is printed; it equals the convex form
  // with mu' = mu / (1 + mu), so mu = 1 does NOT return the input.
  kLiteral,
};
const char* SmoothingMethodName(SmoothingMethod method);
const char* SmoothingFormName(SmoothingForm form);
// Parses "penalty" / "augmented_lagrangian" / "exact" and "convex" /
// "literal"; false on anything else.
bool ParseSmoothingMethod(const std::string& text, SmoothingMethod* method);
bool ParseSmoothingForm(const std::string& text, SmoothingForm* form);

struct SmoothingOptions {
  bool enabled = true;  // false: subsections keep their reduced points
  // Exact is the default: it is the fastest and meets the constraint to
  // rounding; AL and penalty give the same points to ~1e-8 (measured).
  SmoothingMethod method = SmoothingMethod::kExact;
  SmoothingForm form = SmoothingForm::kConvex;
  double mu = 0.8;               // shape vs stretch, in [0, 1] (dimensionless)
  double stretch_weight = 1.0;   // multiplies the stretch term (dimensionless)
  double shape_weight = 1.0;     // multiplies the shape term (dimensionless)
  bool constrain_spread = true;  // impose sum |x_i - P_m|^2 = C
  // Both Ceres methods: stop when |g(X)| / C is at most this (dimensionless).
  double constraint_tolerance = 1e-10;
  // AL: also require |f_k - f_{k-1}| <= objective_tolerance * |f_k|.
  double objective_tolerance = 1e-12;
  // Penalty / AL outer loop: the weight rho of the spread constraint
  // (dimensionless, see the residual), its growth and cap, 40 outer loops.
  PenaltySchedule schedule{10.0, 10.0, 1e14, 0.25, 40};
  int max_inner_iterations = 200; // Ceres iterations per inner solve

  bool IsValid(std::string* why) const;
  // Weights of the stretch and shape sums for the chosen form.
  double StretchWeight() const;
  double ShapeWeight() const;
};

struct SmoothingReport {
  bool usable = false;      // converged within the tolerances
  int iterations = 0;       // outer loops (penalty/AL) or root-finding steps (exact)
  int inner_iterations = 0; // Ceres iterations summed over inner solves
  double constraint_violation = 0.0;  // |g(X)| / C (0 when unconstrained or C = 0)
  double objective = 0.0;   // StretchWeight sum |dx|^2 + ShapeWeight sum |x - P|^2 (mm^2)
  double multiplier = 0.0;  // Lagrange multiplier of the constraint (see each solver)
  double time_s = 0.0;      // wall time of the solve (s)
};

struct SmoothingResult {
  std::vector<Eigen::Vector3d> points;  // same count as the input, ends unchanged
  SmoothingReport report;
};

}  // namespace tpfit
