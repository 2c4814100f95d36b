#pragma once
// A clamped B-spline curve in 3-D: the project's one curve type. Every fitter
// (Ceres or OpenCASCADE) returns one, and the evaluation and the tolerance
// check read only this type.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace tpfit {

struct BSplineCurve {
  int degree = 3;
  // Non-decreasing, size NumControlPoints() + degree + 1. Clamped: the first
  // and last degree+1 knots are equal, so the curve interpolates its end
  // control points.
  std::vector<double> knots;
  std::vector<Eigen::Vector3d> control_points;  // mm

  int NumControlPoints() const { return static_cast<int>(control_points.size()); }
  double StartParameter() const { return knots[degree]; }
  double EndParameter() const { return knots[knots.size() - degree - 1]; }

  // Clamped, sizes consistent, knots non-decreasing and finite, degree in
  // 1..kMaxBSplineDegree, control points finite.
  bool IsValid(std::string* why) const;

  Eigen::Vector3d Evaluate(double u) const;
  // derivatives[k] = d^k C/du^k at u, k = 0..order.
  void EvaluateDerivatives(double u, int order, Eigen::Vector3d* derivatives) const;

  // Distinct knot values in [StartParameter, EndParameter], ascending: the
  // span boundaries.
  std::vector<double> Breakpoints() const;
};

// A clamped uniform knot vector for `num_control_points` control points on
// [0, 1].
std::vector<double> ClampedUniformKnots(int num_control_points, int degree);

}  // namespace tpfit
