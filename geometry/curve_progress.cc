#include "geometry/curve_progress.h"

#include <glog/logging.h>

#include <vector>

namespace tpfit {

std::optional<double> FirstBackwardParameter(const BSplineCurve& curve,
                                             const PolylineDistanceField& field, double band_mm,
                                             int samples_per_span) {
  CHECK_GE(samples_per_span, 1);
  if (field.NumPoints() < 2) return std::nullopt;
  const double radius_mm = band_mm * (1.0 + 1e-9) + 1e-12;
  const std::vector<double> breaks = curve.Breakpoints();
  Eigen::Vector3d d[2];
  for (std::size_t s = 0; s + 1 < breaks.size(); ++s) {
    for (int j = 0; j <= samples_per_span; ++j) {
      const double u = breaks[s] + (breaks[s + 1] - breaks[s]) * j / samples_per_span;
      curve.EvaluateDerivatives(u, 1, d);
      if (!(d[1].norm() > 0.0)) continue;
      if (!field.HasSegmentAlong(d[0], d[1], radius_mm)) return u;
    }
  }
  return std::nullopt;
}

}  // namespace tpfit
