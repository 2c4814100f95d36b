#pragma once
// The tolerance certificate: every input point's exact distance to the
// output geometry (geometry/point_curve_distance.h), independent of whichever
// fitter made it. Each reported distance is |C(u) - p| at a real point of an
// output curve, so it is never smaller than the true distance: a passing
// check cannot hide a violation.

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "geometry/bspline_curve.h"

namespace tpfit {

struct ToleranceCheck {
  double tolerance_mm = 0.0;
  std::size_t points_checked = 0;
  std::size_t violations = 0;      // points farther than the tolerance
  double max_deviation_mm = 0.0;
  double mean_deviation_mm = 0.0;
  std::size_t worst_point = 0;     // index into the checked points
  bool passed() const { return violations == 0; }
};

// `curves` is the output path in order (contiguous pieces) and `points` the
// input points in path order. Each point is measured against the pieces
// near the previous point's nearest piece; a point that looks out of
// tolerance there is measured against every piece before it counts as a
// violation.
ToleranceCheck CheckTolerance(const std::vector<BSplineCurve>& curves,
                              const std::vector<Eigen::Vector3d>& points, double tolerance_mm,
                              std::vector<double>* deviations = nullptr);

// Combines the checks of several runs (max of maxima, weighted mean).
void MergeToleranceCheck(const ToleranceCheck& part, ToleranceCheck* total);

}  // namespace tpfit
