#pragma once
// End-tangent condition of a clamped cubic B-spline. C'(start) is parallel to
// P1 - P0 (and C'(end) to P_{n-1} - P_{n-2}), so imposing the tangent
// direction t at a FIXED end point P0 means keeping P1 on the ray
//   P1 = P0 + a t,  a > 0.
// With P0 constant this is a 1-D manifold of the 3-D block P1: Plus(x, delta)
// = x + delta t. Starting from a point on the line, every step stays on it
// (to rounding), so the tangent holds to ~1e-16 rad whatever the other
// residuals want. The sign condition a > 0 is not a manifold property: the
// fitter checks it after solving and reports a reversed tangent as unusable
// rather than clamping silently. (A free P0 would need P1 re-parametrised
// through P0 in every residual; the fitter instead requires the end point to
// be fixed whenever a tangent is imposed, as for joining subsections.)

#include <ceres/manifold.h>

#include <Eigen/Core>

namespace tpfit {

class FixedDirectionManifold final : public ceres::Manifold {
 public:
  explicit FixedDirectionManifold(const Eigen::Vector3d& unit_direction) : direction_(unit_direction) {}

  int AmbientSize() const override { return 3; }
  int TangentSize() const override { return 1; }

  bool Plus(const double* x, const double* delta, double* x_plus_delta) const override {
    Eigen::Map<Eigen::Vector3d> out(x_plus_delta);
    out = Eigen::Map<const Eigen::Vector3d>(x) + delta[0] * direction_;
    return true;
  }
  bool PlusJacobian(const double* /*x*/, double* jacobian) const override {
    Eigen::Map<Eigen::Vector3d> out(jacobian);  // 3x1
    out = direction_;
    return true;
  }
  bool Minus(const double* y, const double* x, double* y_minus_x) const override {
    y_minus_x[0] =
        direction_.dot(Eigen::Map<const Eigen::Vector3d>(y) - Eigen::Map<const Eigen::Vector3d>(x));
    return true;
  }
  bool MinusJacobian(const double* /*x*/, double* jacobian) const override {
    Eigen::Map<Eigen::Vector3d> out(jacobian);  // 1x3, row-major
    out = direction_;
    return true;
  }

 private:
  const Eigen::Vector3d direction_;
};

}  // namespace tpfit
