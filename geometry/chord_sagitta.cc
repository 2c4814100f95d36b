#include "geometry/chord_sagitta.h"

#include <glog/logging.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace tpfit {

void AppendVertexSagittas(const std::vector<Eigen::Vector3d>& points,
                          const ChordSagittaOptions& options, std::vector<double>* sagittas) {
  for (std::size_t i = 1; i + 1 < points.size(); ++i) {
    const Eigen::Vector3d a = points[i] - points[i - 1];
    const Eigen::Vector3d b = points[i + 1] - points[i];
    const double da = a.norm(), db = b.norm();
    if (da < options.min_segment_mm || db < options.min_segment_mm) continue;
    const double sin_turn = a.cross(b).norm() / (da * db);
    const double turn = std::atan2(sin_turn, a.dot(b) / (da * db));
    if (turn > options.max_turn_angle_rad || turn < options.min_turn_angle_rad) continue;
    const double k = 2.0 * sin_turn / (points[i + 1] - points[i - 1]).norm();
    const double d = std::max(da, db);
    sagittas->push_back(k * d * d / 8.0);
  }
}

double PercentileInPlace(std::vector<double>* values, double q) {
  CHECK(q > 0.0 && q <= 1.0) << "percentile " << q << " outside (0, 1]";
  if (values->empty()) return 0.0;
  const std::size_t k =
      std::min(values->size() - 1, static_cast<std::size_t>(std::ceil(q * values->size())) - 1);
  std::nth_element(values->begin(), values->begin() + k, values->end());
  return (*values)[k];
}

}  // namespace tpfit
