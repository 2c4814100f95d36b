#include "evaluation/evaluation_options.h"

#include <algorithm>
#include <cmath>

namespace tpfit {
namespace {

bool Fail(std::string* why, const std::string& message) {
  if (why != nullptr) *why = message;
  return false;
}

bool PositiveFinite(double x) { return std::isfinite(x) && x > 0.0; }
bool NonNegativeFinite(double x) { return std::isfinite(x) && x >= 0.0; }

}  // namespace

bool EvaluationOptions::IsValid(std::string* why) const {
  if (!PositiveFinite(tolerance_mm)) return Fail(why, "tolerance_mm must be > 0");
  if (!PositiveFinite(merge_distance_mm)) return Fail(why, "merge_distance_mm must be > 0");
  if (!PositiveFinite(c2_factor)) return Fail(why, "c2_factor must be > 0");
  if (c2_half_window_points < 1) return Fail(why, "c2_half_window_points must be >= 1");
  if (threads < 0) return Fail(why, "threads must be >= 0");
  if (!NonNegativeFinite(c2_min_dkds_per_mm2)) return Fail(why, "c2_min_dkds_per_mm2 must be >= 0");
  if (!NonNegativeFinite(min_curvature_per_mm)) return Fail(why, "min_curvature_per_mm must be >= 0");
  if (!NonNegativeFinite(inflexion_window_mm)) return Fail(why, "inflexion_window_mm must be >= 0");
  if (!NonNegativeFinite(inflexion_curvature_per_mm)) {
    return Fail(why, "inflexion_curvature_per_mm must be >= 0");
  }
  if (!(corner_angle_rad > 0.0 && corner_angle_rad < M_PI)) {
    return Fail(why, "corner_angle_rad must be in (0, pi)");
  }
  if (!NonNegativeFinite(dkds_sign_epsilon_per_mm2)) {
    return Fail(why, "dkds_sign_epsilon_per_mm2 must be >= 0");
  }
  if (!NonNegativeFinite(station_spacing_mm)) return Fail(why, "station_spacing_mm must be >= 0");
  if (!NonNegativeFinite(station_chordal_tolerance_mm)) {
    return Fail(why, "station_chordal_tolerance_mm must be >= 0");
  }
  if (!PositiveFinite(default_spline_spacing_mm)) {
    return Fail(why, "default_spline_spacing_mm must be > 0");
  }
  if (!(std::isfinite(long_segment_factor) && long_segment_factor > 1.0)) {
    return Fail(why, "long_segment_factor must be > 1");
  }
  if (!NonNegativeFinite(knot_curvature_jump_per_mm)) {
    return Fail(why, "knot_curvature_jump_per_mm must be >= 0");
  }
  return true;
}

InflexionThresholds DeriveInflexionThresholds(const EvaluationOptions& options,
                                              double bounding_box_diagonal_mm) {
  InflexionThresholds t;
  const double diagonal_mm = std::max(bounding_box_diagonal_mm, options.tolerance_mm);
  t.window_mm = options.inflexion_window_mm > 0.0
                    ? options.inflexion_window_mm
                    : std::max(20.0 * options.tolerance_mm, 0.01 * diagonal_mm);
  t.curvature_per_mm = options.inflexion_curvature_per_mm > 0.0
                           ? options.inflexion_curvature_per_mm
                           : 8.0 * options.tolerance_mm / (diagonal_mm * diagonal_mm);
  return t;
}

}  // namespace tpfit
