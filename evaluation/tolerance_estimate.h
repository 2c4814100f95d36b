#pragma once
// G01 files carry no tolerance (paper, summary). The CAM system chose its
// points so that each segment stays within its chordal tolerance of the
// surface curve; the estimate is a high percentile of the chord sagittas at
// the smooth vertices (geometry/chord_sagitta.h). The paper advises fitting
// with half of it, which fits a one-sided check only. Under the two-sided
// band the chords already sit up to the estimate inside the curve they
// approximate, and a smooth curve through the points bulges about as much
// off the chords, so a tolerance below the estimate leaves no room to
// smooth: twice it is suggested (ToleranceEstimateOptions::suggested_factor).

#include <cstddef>

#include "toolpath/toolpath.h"

namespace tpfit {

struct ToleranceEstimateOptions {
  // Vertices turning more than this are corners, not chord steps (rad).
  double max_turn_angle_rad = 0.17;  // ~10 degrees
  // Segments shorter than this are ignored (mm): duplicates and round-off.
  double min_segment_mm = 1e-4;
  // The percentile of the sagittas reported (in (0, 1]).
  double percentile = 0.95;
  // Suggested fit tolerance = this x the estimate (dimensionless, > 0).
  double suggested_factor = 2.0;
};

struct ToleranceEstimate {
  std::size_t vertices_used = 0;
  double estimated_tolerance_mm = 0.0;  // the percentile of the sagittas
  double suggested_fit_tolerance_mm = 0.0;  // suggested_factor x the estimate
};

ToleranceEstimate EstimateToleranceFromG01(const ToolPath& path,
                                           const ToleranceEstimateOptions& options = {});

}  // namespace tpfit
