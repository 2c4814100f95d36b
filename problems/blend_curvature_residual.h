#pragma once
// Curvature-vector condition at one end of the G2 blending spline.
//
// At the start of a clamped cubic with knots U (degree p = 3),
//   C'  = alpha (Q_1 - Q_0),                       alpha = p / (U_{p+1} - U_1),
//   C'' = beta2 (Q_2 - Q_1) - beta1 (Q_1 - Q_0),   beta1 = (p-1)/(U_{p+1}-U_2) alpha,
//                                                  beta2 = (p-1)/(U_{p+1}-U_2) p/(U_{p+2}-U_2).
// With the layout of problems/blend_control_layout.h, Q_0 = S, Q_1 = S + a T
// (T unit, a > 0), Q_2 = X, so C' = alpha a T and the curvature vector
//   k N = (C' x C'') x C' / |C'|^4 = (C'' - (C''.T) T) / (alpha a)^2     (1/mm).
// The lower bound on a keeps |C'| away from 0, so no singular division.
// The end of the curve is the start of the reversed curve (k N does not
// change under reversal): T -> -T_e, Q_0 -> Q_{n-1}, Q_2 -> Q_{n-3}, and the
// coefficients come from the reversed knot vector (EndCurvatureCoefficients).
//
// Residual (3-vector, dimensionless): r = s * L * (k N - K), where K is the
// target curvature vector (the neighbour's, possibly shifted by an augmented
// Lagrangian multiplier, see solvers/blend_spline_solver.cc), L a length
// scale in mm (the blend chord) and s = sqrt(penalty weight). Ceres squares
// it. K and s are read through a pointer to a solver-owned
// BlendCurvatureCondition so the outer loop can change them between solves;
// it must outlive the cost function.
// Parameter blocks: S (3), a (1), X (3).

#include <ceres/ceres.h>

#include <Eigen/Core>
#include <vector>

namespace tpfit {

struct EndCurvatureCoefficients {
  double alpha = 0.0;
  double beta1 = 0.0;
  double beta2 = 0.0;
};

// Coefficients at the start of a clamped cubic knot vector.
inline EndCurvatureCoefficients StartCurvatureCoefficients(const std::vector<double>& u) {
  constexpr double p = 3.0;
  EndCurvatureCoefficients c;
  c.alpha = p / (u[4] - u[1]);
  const double second = (p - 1.0) / (u[4] - u[2]);
  c.beta1 = second * c.alpha;
  c.beta2 = second * p / (u[5] - u[2]);
  return c;
}

// Coefficients at the end: those of the start of the reversed knot vector.
inline EndCurvatureCoefficients EndCurvatureCoefficientsOf(const std::vector<double>& u) {
  std::vector<double> reversed(u.size());
  for (size_t k = 0; k < u.size(); ++k) reversed[k] = -u[u.size() - 1 - k];
  return StartCurvatureCoefficients(reversed);
}

// What the outer (penalty / augmented Lagrangian) loop changes between solves.
struct BlendCurvatureCondition {
  Eigen::Vector3d target_per_mm = Eigen::Vector3d::Zero();  // K, 1/mm
  double sqrt_weight = 1.0;                                  // s, dimensionless
};

class EndCurvatureResidual {
 public:
  EndCurvatureResidual(const EndCurvatureCoefficients& c, const Eigen::Vector3d& unit_tangent,
                       const BlendCurvatureCondition* condition, double length_scale_mm)
      : c_(c), tangent_(unit_tangent), condition_(condition), length_scale_mm_(length_scale_mm) {}

  template <typename T>
  bool operator()(const T* start, const T* length, const T* next, T* residual) const {
    using Vec3 = Eigen::Matrix<T, 3, 1>;
    Eigen::Map<const Vec3> s(start);
    Eigen::Map<const Vec3> x(next);
    const Vec3 t = tangent_.template cast<T>();
    const T a = length[0];
    const Vec3 q1 = s + a * t;
    const Vec3 d2 = T(c_.beta2) * (x - q1) - T(c_.beta1) * a * t;
    const T speed = T(c_.alpha) * a;
    const Vec3 kn = (d2 - d2.dot(t) * t) / (speed * speed);
    Eigen::Map<Vec3> r(residual);
    r = T(condition_->sqrt_weight * length_scale_mm_) *
        (kn - condition_->target_per_mm.template cast<T>());
    return true;
  }

  static ceres::CostFunction* Create(const EndCurvatureCoefficients& c,
                                     const Eigen::Vector3d& unit_tangent,
                                     const BlendCurvatureCondition* condition,
                                     double length_scale_mm) {
    return new ceres::AutoDiffCostFunction<EndCurvatureResidual, 3, 3, 1, 3>(
        new EndCurvatureResidual(c, unit_tangent, condition, length_scale_mm));
  }

 private:
  const EndCurvatureCoefficients c_;
  const Eigen::Vector3d tangent_;
  const BlendCurvatureCondition* const condition_;
  const double length_scale_mm_;
};

}  // namespace tpfit
