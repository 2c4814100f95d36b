#pragma once
// Data term of the control-point fit of a cubic B-spline.
//
// For data point x_i (mm) with foot-point parameter u_i in span s, the
// residual is the 3-vector
//   r_i = sqrt(w_i) * (C(u_i) - x_i),   C(u) = sum_{j=0..3} N_{s-3+j,3}(u) P_{s-3+j},
// in mm * sqrt(weight). Ceres squares it, so the data cost is
//   1/2 * sum_i w_i |C(u_i) - x_i|^2.
// Only the four control points P_{s-3..s} act on span s; they are the four
// 3-D parameter blocks, in that order.
//
// Two versions:
//  * FixedParameterDataResidual: u_i is fixed, so the residual is linear in
//    the control points. The four basis values are precomputed and the
//    Jacobian (sqrt(w_i) N_j I_3 per block) is written analytically.
//    With a unit tangent t_i (the previous curve's at its foot point) and a
//    tangential weight a in [0, 1], the residual is instead
//      r_i = sqrt(w_i) * (I - (1 - a) t_i t_i^T) (C(u_i) - x_i),
//    still linear: a = 0 is the tangent-distance fit (the distance to the
//    curve's tangent line at the foot point, a Gauss-Newton step of the
//    true point-to-curve distance), a = 1 the point-distance one above. The
//    point-distance fit also pays for the foot point sliding along the
//    curve, which re-projection then undoes a little a round: it converges
//    slowly, and a knot vector looks worse than it is.
//  * FreeParameterDataResidual: u_i is a fifth, scalar parameter block (the
//    caller bounds it inside [U_s, U_{s+1}] so the span stays valid). The
//    curve point comes from geometry/bspline_kernel.h EvaluateSpanDerivatives,
//    templated so Jets flow through both the control points and u_i. At the
//    optimum the residual is orthogonal to C'(u_i): the fit then minimises the
//    true point-to-curve distance rather than the distance to a fixed
//    parameter.

#include <ceres/ceres.h>

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <vector>

#include "geometry/bspline_kernel.h"
#include "geometry/cubic_degree.h"

namespace tpfit {

class FixedParameterDataResidual final : public ceres::SizedCostFunction<3, 3, 3, 3, 3> {
 public:
  // `basis[j]` = N_{s-3+j,3}(u_i), j = 0..3; `weight` >= 0 (dimensionless).
  FixedParameterDataResidual(const std::array<double, kCubicOrder>& basis,
                             const Eigen::Vector3d& point_mm, double weight)
      : point_mm_(point_mm), sqrt_weight_(std::sqrt(weight)) {
    for (int j = 0; j < kCubicOrder; ++j) scaled_basis_[j] = sqrt_weight_ * basis[j];
  }
  // The tangent-distance form: `unit_tangent` of norm 1, `tangential_weight`
  // in [0, 1].
  FixedParameterDataResidual(const std::array<double, kCubicOrder>& basis,
                             const Eigen::Vector3d& point_mm, double weight,
                             const Eigen::Vector3d& unit_tangent, double tangential_weight)
      : FixedParameterDataResidual(basis, point_mm, weight) {
    projector_ = Eigen::Matrix3d::Identity() -
                 (1.0 - tangential_weight) * unit_tangent * unit_tangent.transpose();
    projected_ = true;
  }

  // Looks the span and basis values up for u in `knots` (cubic, clamped).
  static ceres::CostFunction* Create(const std::vector<double>& knots, double u,
                                     const Eigen::Vector3d& point_mm, double weight) {
    return new FixedParameterDataResidual(Basis(knots, u), point_mm, weight);
  }
  static ceres::CostFunction* CreateTangentDistance(const std::vector<double>& knots, double u,
                                                    const Eigen::Vector3d& point_mm,
                                                    double weight,
                                                    const Eigen::Vector3d& unit_tangent,
                                                    double tangential_weight) {
    return new FixedParameterDataResidual(Basis(knots, u), point_mm, weight, unit_tangent,
                                          tangential_weight);
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    Eigen::Vector3d d = -sqrt_weight_ * point_mm_;
    for (int j = 0; j < kCubicOrder; ++j) {
      d += scaled_basis_[j] * Eigen::Map<const Eigen::Vector3d>(parameters[j]);
    }
    // The point-distance form (the default fit's hot path) skips the
    // identity product.
    Eigen::Map<Eigen::Vector3d> r(residuals);
    if (projected_) {
      r = projector_ * d;
    } else {
      r = d;
    }
    if (jacobians == nullptr) return true;
    for (int j = 0; j < kCubicOrder; ++j) {
      if (jacobians[j] == nullptr) continue;
      Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> jac(jacobians[j]);
      if (projected_) {
        jac = scaled_basis_[j] * projector_;
      } else {
        jac = scaled_basis_[j] * Eigen::Matrix3d::Identity();
      }
    }
    return true;
  }

 private:
  static std::array<double, kCubicOrder> Basis(const std::vector<double>& knots, double u) {
    const int span = FindSpan(knots, kCubicDegree, u);
    std::array<double, kCubicOrder> basis;
    BasisFunctionDerivatives(knots, kCubicDegree, span, u, 0, basis.data());
    return basis;
  }

  const Eigen::Vector3d point_mm_;
  const double sqrt_weight_;
  std::array<double, kCubicOrder> scaled_basis_;  // sqrt(w) N_j(u_i)
  Eigen::Matrix3d projector_ = Eigen::Matrix3d::Identity();
  bool projected_ = false;  // projector_ set (tangent-distance form)
};

class FreeParameterDataResidual {
 public:
  // `span` is the span of the initial u_i in `knots`; the caller keeps u_i
  // inside [knots[span], knots[span+1]] with parameter bounds.
  FreeParameterDataResidual(const std::vector<double>& knots, int span,
                            const Eigen::Vector3d& point_mm, double weight)
      : point_mm_(point_mm), sqrt_weight_(std::sqrt(weight)) {
    // The kernel reads knots[s-p+1 .. s+p] relative to s-p; copy s-p..s+p+1 so
    // that the local span index is p.
    for (int k = 0; k < kLocalKnots; ++k) local_knots_[k] = knots[span - kCubicDegree + k];
  }

  template <typename T>
  bool operator()(const T* p0, const T* p1, const T* p2, const T* p3, const T* u,
                  T* residuals) const {
    using Vec3 = Eigen::Matrix<T, 3, 1>;
    const Vec3 local[kCubicOrder] = {Eigen::Map<const Vec3>(p0), Eigen::Map<const Vec3>(p1),
                                     Eigen::Map<const Vec3>(p2), Eigen::Map<const Vec3>(p3)};
    Vec3 value[1];
    EvaluateSpanDerivatives<T, Vec3>(local_knots_.data(), kCubicDegree, kCubicDegree, u[0], local,
                                     0, value);
    Eigen::Map<Vec3> r(residuals);
    r = (value[0] - point_mm_.template cast<T>()) * T(sqrt_weight_);
    return true;
  }

  static ceres::CostFunction* Create(const std::vector<double>& knots, int span,
                                     const Eigen::Vector3d& point_mm, double weight) {
    return new ceres::AutoDiffCostFunction<FreeParameterDataResidual, 3, 3, 3, 3, 3, 1>(
        new FreeParameterDataResidual(knots, span, point_mm, weight));
  }

 private:
  static constexpr int kLocalKnots = 2 * kCubicDegree + 2;
  std::array<double, kLocalKnots> local_knots_;
  const Eigen::Vector3d point_mm_;
  const double sqrt_weight_;
};

}  // namespace tpfit
