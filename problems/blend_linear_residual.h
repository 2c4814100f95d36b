#pragma once
// Linear residuals of the G2 blending spline: a data point and the bend
// (fairing) energy at one quadrature point. Both are
//   r = s * (sum_j c_j Q_j - target),  a 3-vector,
// with c_j a basis value (data: N_j(u), bend: N_j''(u)) and Q_j the blend
// control points, which are linear in the blocks of problems/blend_control_layout.h.
// So r = s * (sum_b M_b x_b - target), and the Jacobian for block b is s M_b,
// written analytically. Ceres squares r, so the cost is s^2/2 |...|^2.
//
// Scaling used by the blend solver (solvers/blend_spline_solver.cc):
//  * data point q at parameter u: s = sqrt(w) / tolerance_mm, target q, so a
//    point off by the tolerance costs w/2 (dimensionless);
//  * bend at Gauss point u_g of a span of width h (u in [0, 1]):
//    s = sqrt(w_bend * gl_weight_g * h) / tolerance_mm, target 0, c_j =
//    N_j''(u_g): the sum over points is w_bend/tolerance^2 * integral |C''|^2 du
//    (3-point Gauss-Legendre is exact for the quartic |C''|^2 of a cubic).

#include <ceres/ceres.h>

#include <Eigen/Core>
#include <utility>
#include <vector>

#include "geometry/bspline_kernel.h"
#include "geometry/cubic_degree.h"
#include "problems/blend_control_layout.h"

namespace tpfit {

class BlendLinearResidual final : public ceres::CostFunction {
 public:
  // `terms` from BlendControlLayout::Terms; `scale` >= 0.
  BlendLinearResidual(std::vector<BlendBlockTerm> terms, const Eigen::Vector3d& target,
                      double scale)
      : terms_(std::move(terms)), target_(target), scale_(scale) {
    set_num_residuals(3);
    for (const BlendBlockTerm& t : terms_) mutable_parameter_block_sizes()->push_back(t.size);
  }

  // Curve derivative of order `derivative` (0: point, 2: second derivative) at
  // u in [0, 1] of the clamped cubic with `knots`, minus `target`, times scale.
  static BlendLinearResidual* Create(const BlendControlLayout& layout,
                                     const std::vector<double>& knots, double u, int derivative,
                                     const Eigen::Vector3d& target, double scale) {
    const int span = FindSpan(knots, kCubicDegree, u);
    double ders[(kCubicDegree + 1) * (kCubicDegree + 1)];
    BasisFunctionDerivatives(knots, kCubicDegree, span, u, derivative, ders);
    std::vector<double> weights(layout.NumControlPoints(), 0.0);
    for (int j = 0; j <= kCubicDegree; ++j) {
      weights[span - kCubicDegree + j] = ders[derivative * (kCubicDegree + 1) + j];
    }
    return new BlendLinearResidual(layout.Terms(weights, span - kCubicDegree, kCubicDegree + 1),
                                   target, scale);
  }

  // The blocks this residual reads, in order: pass to AddResidualBlock.
  std::vector<int> Blocks() const {
    std::vector<int> blocks;
    for (const BlendBlockTerm& t : terms_) blocks.push_back(t.block);
    return blocks;
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    Eigen::Map<Eigen::Vector3d> r(residuals);
    r = -target_;
    for (size_t b = 0; b < terms_.size(); ++b) {
      const BlendBlockTerm& t = terms_[b];
      if (t.size == 3) {
        r += t.matrix * Eigen::Map<const Eigen::Vector3d>(parameters[b]);
      } else {
        r += t.matrix.col(0) * parameters[b][0];
      }
    }
    r *= scale_;
    if (jacobians == nullptr) return true;
    for (size_t b = 0; b < terms_.size(); ++b) {
      if (jacobians[b] == nullptr) continue;
      const BlendBlockTerm& t = terms_[b];
      // Row-major 3 x size.
      for (int row = 0; row < 3; ++row) {
        for (int col = 0; col < t.size; ++col) {
          jacobians[b][row * t.size + col] = scale_ * t.matrix(row, col);
        }
      }
    }
    return true;
  }

 private:
  const std::vector<BlendBlockTerm> terms_;
  const Eigen::Vector3d target_;
  const double scale_;
};

}  // namespace tpfit
