#pragma once
// Point smoothing (paper eq. 3), shape-preservation term of one point:
//   r = sqrt_weight * (x_i - P_i)                (3 residuals, mm)
// P_i is the original point. Ceres squares it: cost weight * |x_i - P_i|^2 / 2.
// The weight is mu * shape_weight in both objective forms.

#include <ceres/ceres.h>

#include <Eigen/Core>
#include <cmath>

namespace tpfit {

struct SmoothingShapeResidual {
  SmoothingShapeResidual(const Eigen::Vector3d& original, double weight)
      : original_(original), sqrt_weight_(std::sqrt(weight)) {}

  template <typename T>
  bool operator()(const T* x_i, T* residual) const {
    Eigen::Map<const Eigen::Matrix<T, 3, 1>> x(x_i);
    Eigen::Map<Eigen::Matrix<T, 3, 1>> r(residual);
    r = T(sqrt_weight_) * (x - original_.template cast<T>());
    return true;
  }

  static ceres::CostFunction* Create(const Eigen::Vector3d& original, double weight) {
    return new ceres::AutoDiffCostFunction<SmoothingShapeResidual, 3, 3>(
        new SmoothingShapeResidual(original, weight));
  }

  const Eigen::Vector3d original_;
  const double sqrt_weight_;
};

}  // namespace tpfit
