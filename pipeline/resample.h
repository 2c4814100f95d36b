#pragma once
// Re-sampling on the pre-fit B-Spline0 (paper section 3.3) by the area of
// chord deviation: more samples where the curve bends, fewer where it is
// flat (see ResampleOptions for the rule).

#include <Eigen/Core>
#include <vector>

#include "geometry/bspline_curve.h"
#include "pipeline/fit_pipeline_options.h"

namespace tpfit {

// `count` (>= 2) samples on `curve`, the first and last at its ends,
// spaced so that every interval holds the same integral of
// (k(s) + k0)^(1/3) ds.
std::vector<Eigen::Vector3d> ResampleByChordDeviation(const BSplineCurve& curve, int count,
                                                      const ResampleOptions& options);

// The sample count for a subsection of `num_points` data points.
int ResampleCount(int num_points, const ResampleOptions& options);

}  // namespace tpfit
