#pragma once
// The preprocessing entry point the fitting pipeline calls once per G1 run:
// hard breaks (pipeline/hbp_identification.h), subsections
// (pipeline/subsection_division.h) and per-subsection point smoothing
// (solvers/smoothing_problem.h), paper section 2.

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "pipeline/hbp_identification.h"
#include "pipeline/preprocess_options.h"
#include "pipeline/subsection_division.h"
#include "solvers/smoothing_options.h"
#include "toolpath/toolpath.h"

namespace tpfit {

struct PreprocessStats {
  std::size_t num_original_points = 0;
  std::size_t num_reduced_points = 0;
  std::size_t num_simplified_points = 0;
  std::size_t num_hbps = 0;
  std::size_t num_subsections = 0;
  std::size_t num_smoothed_subsections = 0;  // with >= 3 points
  std::size_t num_unusable_smoothings = 0;   // solver reported not converged
  double max_constraint_violation = 0.0;     // max |g|/C over subsections
  double hbp_time_s = 0.0;
  double subsection_time_s = 0.0;
  double smoothing_time_s = 0.0;
};

struct PreprocessedRun {
  HbpResult hbp;  // reduced_indices, hbp_indices/positions, tags, P_c, P_th
  // Positions into hbp.reduced_indices; adjacent subsections share a point.
  std::vector<Subsection> subsections;
  // smoothed[s][k] replaces reduced point subsections[s].first + k; its end
  // points equal the reduced points exactly.
  std::vector<std::vector<Eigen::Vector3d>> smoothed;
  std::vector<SmoothingReport> smoothing_reports;  // one per subsection
  PreprocessStats stats;

  // The reduced points (mm), gathered from the run.
  std::vector<Eigen::Vector3d> reduced_points;
};

// Adds the counts and times of `part` to `total` (max of the violations).
void AccumulatePreprocessStats(const PreprocessStats& part, PreprocessStats* total);

// CHECK-fails on invalid options (validate them at the boundary).
PreprocessedRun PreprocessRun(const G1Run& run, const PreprocessOptions& options);

}  // namespace tpfit
