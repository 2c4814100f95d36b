#pragma once
// Shared machinery of the stretch, bend and jerk/torsion-proxy energies: a
// squared derivative integrated over one span of a cubic B-spline,
//   E_s = w * integral_{U_s}^{U_{s+1}} |C^(k)(u)|^2 du,
// discretised by 3-point Gauss-Legendre quadrature on the span,
//   E_s ~= w * sum_g gl_weight_g * h * |C^(k)(u_g)|^2,   h = U_{s+1} - U_s,
// with gl_weight_g normalised to sum to 1 on the span. For a cubic, |C^(k)|^2
// is a polynomial of degree <= 4, so 3 points integrate it exactly.
//
// Residual: the 9-vector stacking r_g = sqrt(w * gl_weight_g * h) C^(k)(u_g),
// g = 0..2; Ceres squares it (so the cost is E_s / 2). Units: C^(k) is in
// mm / (unit of u)^k; the energies use u in [0, 1] (chord-length
// parameterisation normalised to the unit interval), so E is in mm^2 per
// unit weight. Parameter blocks: the four 3-D control points P_{s-3..s}.
// C^(k)(u) is linear in them, so the Jacobian is written analytically.

#include <ceres/ceres.h>

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <vector>

#include "geometry/bspline_kernel.h"
#include "geometry/gauss_legendre.h"
#include "problems/data_residual.h"

namespace tpfit {

constexpr int kEnergyQuadraturePoints = 3;

template <int kOrder>
class SpanDerivativeEnergyResidual final
    : public ceres::SizedCostFunction<3 * kEnergyQuadraturePoints, 3, 3, 3, 3> {
 public:
  static_assert(kOrder >= 1 && kOrder <= kCubicDegree, "derivative order 1..3");

  // `span` must be a non-empty span of the cubic clamped `knots`; weight >= 0.
  SpanDerivativeEnergyResidual(const std::vector<double>& knots, int span, double weight) {
    const double lo = knots[span];
    const double h = knots[span + 1] - lo;
    std::array<double, (kOrder + 1) * kCubicOrder> ders;
    const GaussLegendreRule& rule = GaussLegendreUnit(kEnergyQuadraturePoints);
    for (int g = 0; g < kEnergyQuadraturePoints; ++g) {
      const double u = lo + h * rule.nodes[g];
      BasisFunctionDerivatives(knots, kCubicDegree, span, u, kOrder, ders.data());
      const double scale = std::sqrt(weight * rule.weights[g] * h);
      for (int j = 0; j < kCubicOrder; ++j) {
        coefficients_[g][j] = scale * ders[kOrder * kCubicOrder + j];
      }
    }
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    for (int g = 0; g < kEnergyQuadraturePoints; ++g) {
      Eigen::Map<Eigen::Vector3d> r(residuals + 3 * g);
      r.setZero();
      for (int j = 0; j < kCubicOrder; ++j) {
        r += coefficients_[g][j] * Eigen::Map<const Eigen::Vector3d>(parameters[j]);
      }
    }
    if (jacobians == nullptr) return true;
    for (int j = 0; j < kCubicOrder; ++j) {
      if (jacobians[j] == nullptr) continue;
      Eigen::Map<Eigen::Matrix<double, 3 * kEnergyQuadraturePoints, 3, Eigen::RowMajor>> jac(
          jacobians[j]);
      for (int g = 0; g < kEnergyQuadraturePoints; ++g) {
        jac.template block<3, 3>(3 * g, 0) = coefficients_[g][j] * Eigen::Matrix3d::Identity();
      }
    }
    return true;
  }

 private:
  // sqrt(w * gl_weight_g * h) * d^k N_{s-3+j}/du^k (u_g)
  std::array<std::array<double, kCubicOrder>, kEnergyQuadraturePoints> coefficients_;
};

}  // namespace tpfit
