#include "pipeline/path_tangent.h"

#include <Eigen/Dense>
#include <algorithm>

namespace tpfit {

Eigen::Vector3d LeastSquaresTangent(const std::vector<Eigen::Vector3d>& points, std::size_t at,
                                    int half_window) {
  const std::size_t lo = at >= static_cast<std::size_t>(half_window) ? at - half_window : 0;
  const std::size_t hi = std::min(points.size() - 1, at + half_window);
  const int n = static_cast<int>(hi - lo + 1);
  Eigen::MatrixXd a(n, 3);
  Eigen::MatrixXd b(n, 3);
  double s = 0.0;
  std::vector<double> param(n);
  for (std::size_t i = lo; i <= hi; ++i) {
    if (i > lo) s += (points[i] - points[i - 1]).norm();
    param[i - lo] = s;
  }
  const double s0 = param[at - lo];
  const double scale = std::max(param.back(), 1e-12);
  for (int k = 0; k < n; ++k) {
    const double t = (param[k] - s0) / scale;
    a.row(k) << 1.0, t, t * t;
    b.row(k) = points[lo + k].transpose();
  }
  const Eigen::MatrixXd coeff = a.colPivHouseholderQr().solve(b);
  const Eigen::Vector3d d = coeff.row(1).transpose();
  return d.norm() > 0.0 ? d.normalized() : Eigen::Vector3d::Zero();
}

}  // namespace tpfit
