#include "pipeline/hbp_options.h"

#include <cmath>

namespace tpfit {

bool HbpOptions::IsValid(std::string* why) const {
  auto fail = [why](const char* what) {
    if (why != nullptr) *why = what;
    return false;
  };
  if (!(merge_distance_mm >= 0.0)) return fail("merge_distance_mm must be >= 0");
  if (!(collinear_tolerance_mm >= 0.0)) return fail("collinear_tolerance_mm must be >= 0");
  if (!(long_line_mm > 0.0)) return fail("long_line_mm must be > 0");
  if (!(parallel_angle_rad >= 0.0)) return fail("parallel_angle_rad must be >= 0");
  if (!(abs_angle_rad > parallel_angle_rad && abs_angle_rad <= M_PI)) {
    return fail("abs_angle_rad must lie in (parallel_angle_rad, pi]");
  }
  if (!(uneven_ratio > 1.0)) return fail("uneven_ratio must be > 1");
  if (!(collinear_sine >= 0.0 && collinear_sine < 1.0)) {
    return fail("collinear_sine must lie in [0, 1)");
  }
  return true;
}

}  // namespace tpfit
