#pragma once
// G01 files carry no tolerance (paper, summary). The CAM system chose its
// points so that each segment stays within its chordal tolerance of the
// surface curve; that deviation can be read back from the points: at a
// smooth vertex (small turning angle) the circle through P_{i-1}, P_i,
// P_{i+1} has curvature k = 2 sin(theta) / |P_{i+1} - P_{i-1}|, and a segment
// of length d leaves that circle by the sagitta k d^2 / 8. The estimate is a
// high percentile of those sagittas; the paper advises fitting with half of it.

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
};

struct ToleranceEstimate {
  std::size_t vertices_used = 0;
  double estimated_tolerance_mm = 0.0;  // the percentile of the sagittas
  double suggested_fit_tolerance_mm = 0.0;  // half of it, as the paper advises
};

ToleranceEstimate EstimateToleranceFromG01(const ToolPath& path,
                                           const ToleranceEstimateOptions& options = {});

}  // namespace tpfit
