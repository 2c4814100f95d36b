#include "pipeline/corner_breaks.h"

#include <algorithm>
#include <Eigen/Geometry>
#include <cmath>

namespace tpfit {
namespace {

double Angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const double na = a.norm(), nb = b.norm();
  if (!(na > 0.0) || !(nb > 0.0)) return 0.0;
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

}  // namespace

bool CornerBreakOptions::IsValid(std::string* why) const {
  const auto fail = [why](const char* w) {
    if (why != nullptr) *why = w;
    return false;
  };
  if (!(abs_angle_rad > 0.0 && abs_angle_rad < M_PI)) {
    return fail("corners.abs_angle_rad must be in (0, pi)");
  }
  if (!(baseline_tolerances >= 0.0) || !std::isfinite(baseline_tolerances)) {
    return fail("corners.baseline_tolerances must be >= 0");
  }
  if (!(wide_angle_fraction > 0.0 && wide_angle_fraction <= 1.0)) {
    return fail("corners.wide_angle_fraction must be in (0, 1]");
  }
  return true;
}

std::vector<std::size_t> IdentifyCornerBreaks(const std::vector<Eigen::Vector3d>& points,
                                              const std::vector<std::size_t>& forced,
                                              double tolerance_mm,
                                              const CornerBreakOptions& options) {
  const std::size_t n = points.size();
  std::vector<std::size_t> breaks;
  if (n == 0) return breaks;
  // Run ends and feed changes bound the wide chords; corners found on the
  // way do not: a chord cut short at a noise-made break is rotated more by
  // the next point's noise, and the breaks cascade (stellabee's Z-noisy
  // raster rows at 2 eps fell apart at every other point this way).
  std::vector<char> fixed(n, 0);
  fixed[0] = fixed[n - 1] = 1;
  for (std::size_t f : forced) {
    if (f < n) fixed[f] = 1;
  }
  std::vector<char> is_break = fixed;
  const double baseline = options.baseline_tolerances * tolerance_mm;
  const double wide_min = options.wide_angle_fraction * options.abs_angle_rad;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    if (Angle(points[i] - points[i - 1], points[i + 1] - points[i]) <= options.abs_angle_rad) {
      continue;
    }
    // The nearest vertices at least `baseline` away on either side (at
    // least the neighbours), not beyond a run end or feed change.
    std::size_t a = i - 1;
    while (a > 0 && !fixed[a] && (points[i] - points[a]).norm() < baseline) --a;
    std::size_t b = i + 1;
    while (b + 1 < n && !fixed[b] && (points[b] - points[i]).norm() < baseline) ++b;
    // Noise of the tolerance's size d at a chord's two ends turns it by up
    // to asin(2 d / w), each side (any way at all once w <= 2 d): the corner
    // must beat that too, which matters where a run end cuts a chord short.
    const auto turn = [&](double w) {
      const double r = 2.0 * tolerance_mm / w;
      return w > 0.0 && r < 1.0 ? std::asin(r) : M_PI;
    };
    const double noise =
        turn((points[i] - points[a]).norm()) + turn((points[b] - points[i]).norm());
    if (Angle(points[i] - points[a], points[b] - points[i]) >= std::max(wide_min, noise)) {
      is_break[i] = 1;
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (is_break[i]) breaks.push_back(i);
  }
  return breaks;
}

}  // namespace tpfit
