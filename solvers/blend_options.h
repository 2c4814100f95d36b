#pragma once
// Options of the G2 blending spline across a soft break (paper section 3.4,
// with READING_NOTES point 8: true G2, i.e. matching curvature vectors k N).
// Every tunable of solvers/blend_joint.h and solvers/blend_spline_solver.h.

#include <string>

#include "solvers/penalty_outer_loop.h"

namespace tpfit {

enum class BlendConstraintMethod {
  // Quadratic penalty on the curvature-vector mismatch, weight multiplied by
  // schedule.growth after every outer iteration.
  kPenalty,
  // Augmented Lagrangian: the same quadratic term shifted by a multiplier
  // estimate, updated after every outer iteration (lambda += w c); the
  // weight grows only when the violation did not shrink by
  // schedule.required_decrease.
  kAugmentedLagrangian,
};

const char* BlendConstraintMethodName(BlendConstraintMethod method);

struct BlendOptions {
  // Knot spans of the blending cubic (control points = spans + 3). At least 2
  // (one free interior control point).
  int num_spans = 4;

  // Data weights (dimensionless; a point off by the tolerance costs weight/2).
  double joint_weight = 10.0;  // the joint point P_i
  double data_weight = 1.0;    // other original points inside the blend

  // Bend (fairing) energy weight: adds bend_weight / tolerance^2 *
  // integral |C''(u)|^2 du over u in [0, 1] (dimensionless cost).
  double bend_weight = 1e-6;

  BlendConstraintMethod constraint_method = BlendConstraintMethod::kAugmentedLagrangian;
  // The outer loop: the weight w on |L (kN_blend - kN_target)|^2, L = blend
  // chord in mm (dimensionless), from 1e2, x10 when it grows, capped at
  // 1e14; 8 outer iterations (Ceres solves) per blend attempt.
  PenaltySchedule schedule{1e2, 10.0, 1e14, 0.25, 8};
  // Stop the outer loop when the relative curvature-vector difference at both
  // ends is below this (dimensionless, see curvature_floor_per_mm).
  double curvature_relative_tolerance = 1e-7;
  // Relative curvature differences divide by max(|k N|, this) (1/mm), so a
  // straight neighbour (k = 0) gives a finite, absolute-like measure.
  double curvature_floor_per_mm = 1e-3;
  // Levenberg-Marquardt iterations per Ceres solve.
  int max_inner_iterations = 30;

  // Lower bound of the end tangent lengths a, b (|Q_1 - Q_0|), as a fraction
  // of the blend chord (> 0: keeps C' away from 0).
  double min_tangent_length_fraction = 0.02;

  // Step 1: curvature samples per trimmed piece when looking for inflexions.
  int inflexion_samples = 24;
  // Step 3: the half-length d (mm of arc on each side of P_i) is multiplied by
  // this after a failed tolerance check (0 < factor < 1).
  double shrink_factor = 0.6;
  // Step 3: tolerance checks before giving up (>= 1).
  int max_attempts = 6;

  bool IsValid(std::string* why) const;
};

}  // namespace tpfit
