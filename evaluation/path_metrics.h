#pragma once
// Summary metrics of a sampled path (one G1 run, or a whole program).

#include <cstddef>
#include <cstdint>
#include <vector>

#include "evaluation/differential_samples.h"
#include "evaluation/evaluation_options.h"

namespace tpfit {

struct PathMetrics {
  std::size_t num_points = 0;  // stations evaluated (after point reduction)
  double length_mm = 0.0;
  double max_curvature_per_mm = 0.0;
  // Arc-length weighted: (trapezoid integral of k ds) / (length over which k is defined).
  double mean_curvature_per_mm = 0.0;
  // Kunzli 2010: trapezoid integral of |dk/ds| ds (1/mm), and the number of
  // sign changes of dk/ds (values with |dk/ds| <= dkds_sign_epsilon skipped).
  double integral_abs_dkds_per_mm = 0.0;
  std::size_t dkds_sign_changes = 0;
  double max_jerk_per_mm2 = 0.0;
  double max_abs_torsion_per_mm = 0.0;
  std::size_t num_corners = 0;  // turning-angle corners and passed-in hard breaks
  std::size_t num_hard_breaks = 0;  // of those, the stations passed in as hard breaks
  std::size_t num_c2_discontinuities = 0;
  // The same rule with each run's own candidate bar (the paper's rule on
  // this path alone); equal to num_c2_discontinuities unless a run was
  // given another bar (EvaluatedRun::c2_candidate_bar_per_mm2).
  std::size_t num_c2_discontinuities_own_bar = 0;
  std::size_t num_inflexions_math = 0;
  std::size_t num_inflexions_engineering = 0;
  // Splines only: knots/joins whose curvature vector jumps by more than
  // knot_curvature_jump_per_mm, and the largest jump (1/mm).
  std::size_t num_knot_c2_breaks = 0;
  double max_knot_curvature_jump_per_mm = 0.0;
  double cycle_time_s = 0.0;
  // Weight of the mean: length over which k is defined (mm).
  double curvature_defined_length_mm = 0.0;

  // Integral of k ds over that length (rad): the total turning.
  double IntegralCurvature() const { return mean_curvature_per_mm * curvature_defined_length_mm; }
};

// The differential part of the metrics (counts of features, knot jumps and
// cycle time are filled by the caller from the feature flags).
PathMetrics ComputeDifferentialMetrics(const DifferentialSamples& samples,
                                       const EvaluationOptions& options);

// Counts of the flags (FeatureFlag bits). Inflexion counts are then
// replaced by the caller from the inflexion list (see features.h).
void CountFeatures(const std::vector<std::uint8_t>& flags, PathMetrics* metrics);

// Combines per-run metrics: sums, maxima, length-weighted mean curvature.
PathMetrics CombineMetrics(const std::vector<PathMetrics>& runs);

}  // namespace tpfit
