#pragma once
// Point smoothing (paper eq. 3), the centroid-spread constraint
//   g(X) = sum_i |x_i - P_m|^2 - C = 0,   C = sum_i |P_i - P_m|^2,
// P_m the centroid of the ORIGINAL points (a constant), as one residual for
// the penalty and augmented-Lagrangian solvers:
//   r = sqrt(rho * C) * (g(X) / C + shift)       (1 residual, mm)
// shift = 0 gives the quadratic penalty (rho/2) C (g/C)^2 once Ceres squares
// it; shift = lambda / rho gives the augmented Lagrangian
//   lambda C (g/C) + (rho/2) C (g/C)^2 + const.
// The scaling by C makes rho and lambda dimensionless. Every point of the
// subsection is a parameter block (the fixed end points as constant blocks,
// since they count in the sum). No sqrt of g: the residual is polynomial.

#include <ceres/ceres.h>
#include <ceres/dynamic_autodiff_cost_function.h>

#include <Eigen/Core>
#include <cmath>

namespace tpfit {

struct SmoothingSpreadResidual {
  SmoothingSpreadResidual(int num_points, const Eigen::Vector3d& centroid, double spread_mm2,
                          double rho, double shift)
      : num_points_(num_points),
        centroid_(centroid),
        spread_mm2_(spread_mm2),
        scale_(std::sqrt(rho * spread_mm2)),
        shift_(shift) {}

  template <typename T>
  bool operator()(T const* const* x, T* residual) const {
    T sum(0.0);
    const Eigen::Matrix<T, 3, 1> pm = centroid_.template cast<T>();
    for (int i = 0; i < num_points_; ++i) {
      Eigen::Map<const Eigen::Matrix<T, 3, 1>> xi(x[i]);
      sum += (xi - pm).squaredNorm();
    }
    residual[0] = T(scale_) * ((sum - T(spread_mm2_)) / T(spread_mm2_) + T(shift_));
    return true;
  }

  // spread_mm2 = C > 0, rho > 0. The caller adds num_points blocks of size 3.
  static ceres::CostFunction* Create(int num_points, const Eigen::Vector3d& centroid,
                                     double spread_mm2, double rho, double shift) {
    auto* cost = new ceres::DynamicAutoDiffCostFunction<SmoothingSpreadResidual, 12>(
        new SmoothingSpreadResidual(num_points, centroid, spread_mm2, rho, shift));
    for (int i = 0; i < num_points; ++i) cost->AddParameterBlock(3);
    cost->SetNumResiduals(1);
    return cost;
  }

  const int num_points_;
  const Eigen::Vector3d centroid_;
  const double spread_mm2_;
  const double scale_;
  const double shift_;
};

}  // namespace tpfit
