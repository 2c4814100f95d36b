#include "solvers/occ/occ_parametrization.h"

#include <glog/logging.h>

#include <cmath>

namespace tpfit {

std::vector<double> InitialParameters(const std::vector<Eigen::Vector3d>& points,
                                      OccParametrization parametrization, double u0, double u1) {
  CHECK_GE(points.size(), 2u);
  std::vector<double> cumulative(points.size(), 0.0);
  for (std::size_t i = 1; i < points.size(); ++i) {
    const double chord = (points[i] - points[i - 1]).norm();
    double step = 1.0;
    if (parametrization == OccParametrization::kChordLength) step = chord;
    if (parametrization == OccParametrization::kCentripetal) step = std::sqrt(chord);
    cumulative[i] = cumulative[i - 1] + step;
  }
  const double total = cumulative.back();
  std::vector<double> out(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double t = total > 0.0 ? cumulative[i] / total
                                 : static_cast<double>(i) / (points.size() - 1);
    out[i] = u0 + (u1 - u0) * t;
  }
  return out;
}

}  // namespace tpfit
