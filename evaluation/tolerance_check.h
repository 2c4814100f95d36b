#pragma once
// The tolerance certificate, both ways, independent of whichever fitter made
// the output:
//  (a) every input point's exact distance to the output geometry
//      (geometry/curve_distance_query.h). Each reported distance is
//      |C(u) - p| at a real point of an output curve, never smaller than the
//      true distance;
//  (b) every point of the output geometry, the whole curves and not samples
//      of them, within the tolerance of the input polyline: a proven upper
//      bound by Bezier subdivision (geometry/curve_polyline_bound.h).
// A passing check therefore cannot hide a violation in either direction.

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
  // Direction (b): output path to input polyline.
  std::size_t curves_checked = 0;
  // Output curves with a part possibly outside the band (their proven bound
  // exceeds the tolerance; refined until within 1e-6 mm of the true value).
  std::size_t path_violations = 0;
  double path_max_deviation_mm = 0.0;  // upper bound of max distance, over all curves
  std::size_t worst_curve = 0;         // index into the checked curves
  // Output curves that somewhere run backwards against the input polyline
  // (geometry/curve_progress.h, 16 tangent samples a knot span): a loop
  // inside the band that re-cuts a stretch the program crossed once. Reported
  // beside the band, not part of passed(): the band itself holds there.
  std::size_t backward_curves = 0;
  bool passed() const { return violations == 0 && path_violations == 0; }
};

// `curves` is the output path in order (contiguous pieces) and `points` the
// input points in path order, whose polyline is the programmed path. Each point is measured against the pieces
// near the previous point's nearest piece; a point that looks out of
// tolerance there is measured against every piece before it counts as a
// violation.
ToleranceCheck CheckTolerance(const std::vector<BSplineCurve>& curves,
                              const std::vector<Eigen::Vector3d>& points, double tolerance_mm,
                              std::vector<double>* deviations = nullptr);

// Direction (b) alone: fills the path_* fields and backward_curves of `check`.
void CheckPathInsideBand(const std::vector<BSplineCurve>& curves,
                         const std::vector<Eigen::Vector3d>& points, double tolerance_mm,
                         ToleranceCheck* check);

// Combines the checks of several runs (max of maxima, weighted mean).
void MergeToleranceCheck(const ToleranceCheck& part, ToleranceCheck* total);

}  // namespace tpfit
