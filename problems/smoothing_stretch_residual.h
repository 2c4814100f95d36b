#pragma once
// Point smoothing (paper eq. 3), stretch term of one polyline segment:
//   r = sqrt_weight * (x_{i+1} - x_i)            (3 residuals, mm)
// Ceres squares it, so the cost is weight * |x_{i+1} - x_i|^2 / 2; the sum
// over segments is half the stretch energy of the new polyline. The weight
// is (1 - mu) * stretch_weight in the convex form, stretch_weight in the
// literal printed form (solvers/smoothing_options.h).

#include <ceres/ceres.h>

#include <Eigen/Core>
#include <cmath>

namespace tpfit {

struct SmoothingStretchResidual {
  explicit SmoothingStretchResidual(double weight) : sqrt_weight_(std::sqrt(weight)) {}

  template <typename T>
  bool operator()(const T* x_i, const T* x_ip1, T* residual) const {
    Eigen::Map<const Eigen::Matrix<T, 3, 1>> a(x_i);
    Eigen::Map<const Eigen::Matrix<T, 3, 1>> b(x_ip1);
    Eigen::Map<Eigen::Matrix<T, 3, 1>> r(residual);
    r = T(sqrt_weight_) * (b - a);
    return true;
  }

  // weight >= 0 (mm^-2 * energy units; dimensionless in practice).
  static ceres::CostFunction* Create(double weight) {
    return new ceres::AutoDiffCostFunction<SmoothingStretchResidual, 3, 3, 3>(
        new SmoothingStretchResidual(weight));
  }

  const double sqrt_weight_;
};

}  // namespace tpfit
