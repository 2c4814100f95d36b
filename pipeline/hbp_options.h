#pragma once
// Thresholds of Hard Break Point identification (paper section 2.2). The
// paper leaves every one of them to "engineering experience"; the defaults
// below were chosen by measurement (see the preprocessing section of the
// README and tests/pipeline/hbp_identification_test.cc).

#include <string>

namespace tpfit {

struct HbpOptions {
  // Step 1.1, point reduction: a point closer than this to the last kept
  // point is merged into it (mm). 1 um: below every corpus file's printed
  // resolution (1e-4 in / 1e-3 mm), so only true duplicates merge.
  double merge_distance_mm = 1e-3;
  // Step 1.2, polyline simplification (Douglas-Peucker): points within this
  // distance of a chord count as collinear with it (mm).
  double collinear_tolerance_mm = 1e-3;
  // isLongDis: a simplified chord at least this long is a "long line" whose
  // points are kept as hard breaks (mm).
  double long_line_mm = 5.0;
  // isAbsHBP: polyline turning angle theta_i above this is a corner (rad).
  // 0.6 rad (34 deg).
  double abs_angle_rad = 0.6;
  // isParallel: polyline turning angle below this: successive segments are
  // nearly parallel (rad). 0.035 rad (2 deg). Also the least refined
  // (three-point-arc) angle a candidate needs to become a break, so that a
  // uniformly sampled circle, whose refined angles are ~0, has none.
  double parallel_angle_rad = 0.035;
  // isUneven: max(d_i/d_{i+1}, d_{i+1}/d_i) at or above this ratio
  // (dimensionless); 2 is the ratio eq. (1) uses for its factor 2^B.
  double uneven_ratio = 2.0;
  // A triple counts as collinear for the three-point arc when the sine of
  // its angle at the middle point is below this (dimensionless); the arc
  // tangent then falls back to the chord direction.
  double collinear_sine = 1e-9;

  bool IsValid(std::string* why) const;
};

}  // namespace tpfit
