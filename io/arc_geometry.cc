#include "io/arc_geometry.h"

#include <cstdio>

namespace tpfit {

PlaneAxes AxesOf(Plane plane) {
  switch (plane) {
    case Plane::kXY:
      return {0, 1, 2};
    case Plane::kZX:
      return {2, 0, 1};
    case Plane::kYZ:
      return {1, 2, 0};
  }
  return {0, 1, 2};
}

std::optional<std::string> CheckArcRadii(const Eigen::Vector2d& start, const Eigen::Vector2d& end,
                                         const Eigen::Vector2d& center, double tolerance_mm) {
  const double r_start = (start - center).norm();
  const double r_end = (end - center).norm();
  const double difference = std::abs(r_end - r_start);
  const bool hard = difference > kArcRadiusHardLimitFactor * tolerance_mm;
  const bool relative = difference > tolerance_mm &&
                        difference > kArcRadiusRelativeLimit * r_start;
  if (!hard && !relative) return std::nullopt;
  char text[256];
  std::snprintf(text, sizeof(text),
                "arc start and end radii differ: r_start=%.4f mm r_end=%.4f mm, difference "
                "%.4f mm exceeds the tolerance (%.6f mm, and 0.1%% of the radius)",
                r_start, r_end, difference, tolerance_mm);
  return std::string(text);
}

bool TryArcCenterFromRadius(const Eigen::Vector2d& start, const Eigen::Vector2d& end,
                            double radius_mm, bool clockwise, Eigen::Vector2d* center,
                            std::string* why) {
  const Eigen::Vector2d chord = end - start;
  const double half_length = 0.5 * chord.norm();
  const double abs_radius = std::abs(radius_mm);
  if (half_length == 0.0) {
    *why = "an R-form arc cannot be a full circle (its end equals its start)";
    return false;
  }
  if (abs_radius == 0.0 || half_length / abs_radius > 1.0 + kArcRadiusReachRelativeSlack) {
    char text[160];
    std::snprintf(text, sizeof(text),
                  "arc radius %.4f mm too small to reach the end point (half chord %.4f mm)",
                  abs_radius, half_length);
    *why = text;
    return false;
  }
  const double h = std::sqrt(std::max(0.0, abs_radius * abs_radius - half_length * half_length));
  const Eigen::Vector2d left(-chord.y() / chord.norm(), chord.x() / chord.norm());
  // Counter-clockwise the short way keeps the centre on the left of the
  // chord; clockwise on the right; a negative R (long way) swaps the side.
  double side = clockwise ? -1.0 : 1.0;
  if (radius_mm < 0.0) side = -side;
  *center = 0.5 * (start + end) + side * h * left;
  return true;
}

}  // namespace tpfit
