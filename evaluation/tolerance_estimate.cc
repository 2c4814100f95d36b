#include "evaluation/tolerance_estimate.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <vector>

namespace tpfit {

ToleranceEstimate EstimateToleranceFromG01(const ToolPath& path,
                                           const ToleranceEstimateOptions& options) {
  std::vector<double> sagittas;
  for (const G1Run& run : path.runs) {
    const std::vector<Eigen::Vector3d>& p = run.points_mm;
    for (std::size_t i = 1; i + 1 < p.size(); ++i) {
      const Eigen::Vector3d a = p[i] - p[i - 1];
      const Eigen::Vector3d b = p[i + 1] - p[i];
      const double da = a.norm(), db = b.norm();
      if (da < options.min_segment_mm || db < options.min_segment_mm) continue;
      const double sin_turn = a.cross(b).norm() / (da * db);
      const double turn = std::atan2(sin_turn, a.dot(b) / (da * db));
      if (turn > options.max_turn_angle_rad) continue;
      const double k = 2.0 * sin_turn / (p[i + 1] - p[i - 1]).norm();
      const double d = std::max(da, db);
      sagittas.push_back(k * d * d / 8.0);
    }
  }
  ToleranceEstimate e;
  e.vertices_used = sagittas.size();
  if (sagittas.empty()) return e;
  const std::size_t k = std::min(
      sagittas.size() - 1,
      static_cast<std::size_t>(std::ceil(options.percentile * sagittas.size())) - 1);
  std::nth_element(sagittas.begin(), sagittas.begin() + k, sagittas.end());
  e.estimated_tolerance_mm = sagittas[k];
  e.suggested_fit_tolerance_mm = options.suggested_factor * e.estimated_tolerance_mm;
  return e;
}

}  // namespace tpfit
