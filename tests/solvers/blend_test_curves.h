#pragma once
// Joint configurations for the blending tests and benchmark: analytic curves
// approximated by clamped cubic B-splines whose end points are exact, so the
// two neighbours meet exactly at the joint P_i = origin.

#include <Eigen/Dense>

#include <cmath>
#include <functional>
#include <vector>

#include "geometry/bspline_curve.h"
#include "geometry/bspline_kernel.h"
#include "solvers/blend_joint.h"

namespace tpfit::blend_test {

using CurveFunction = std::function<Eigen::Vector3d(double)>;

// Least-squares cubic with `spans` uniform spans on u in [0, 1] approximating
// f(t0 + u (t1 - t0)) at 20 samples a span; end control points are f(t0), f(t1).
inline BSplineCurve ApproximateCurve(const CurveFunction& f, double t0, double t1, int spans) {
  const int n = spans + 3;
  BSplineCurve c;
  c.knots = ClampedUniformKnots(n, 3);
  c.control_points.assign(n, Eigen::Vector3d::Zero());
  c.control_points.front() = f(t0);
  c.control_points.back() = f(t1);
  const int m = 20 * spans + 1;
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(m, n - 2);
  Eigen::MatrixXd b(m, 3);
  for (int i = 0; i < m; ++i) {
    const double u = static_cast<double>(i) / (m - 1);
    const int span = FindSpan(c.knots, 3, u);
    double basis[4];
    BasisFunctionDerivatives(c.knots, 3, span, u, 0, basis);
    Eigen::Vector3d rhs = f(t0 + u * (t1 - t0));
    for (int j = 0; j < 4; ++j) {
      const int index = span - 3 + j;
      if (index == 0) {
        rhs -= basis[j] * c.control_points.front();
      } else if (index == n - 1) {
        rhs -= basis[j] * c.control_points.back();
      } else {
        a(i, index - 1) += basis[j];
      }
    }
    b.row(i) = rhs.transpose();
  }
  const Eigen::MatrixXd x = a.colPivHouseholderQr().solve(b);
  for (int j = 1; j < n - 1; ++j) c.control_points[j] = x.row(j - 1).transpose();
  return c;
}

// Planar arc (or line, curvature 0) through the origin at arc length 0 with
// heading angle `heading_rad` there and signed curvature `curvature_per_mm`.
inline CurveFunction PlanarArc(double heading_rad, double curvature_per_mm) {
  return [=](double s) -> Eigen::Vector3d {
    const double k = curvature_per_mm;
    if (std::abs(k) < 1e-12) return s * Eigen::Vector3d(std::cos(heading_rad), std::sin(heading_rad), 0);
    return Eigen::Vector3d((std::sin(heading_rad + k * s) - std::sin(heading_rad)) / k,
                           -(std::cos(heading_rad + k * s) - std::cos(heading_rad)) / k, 0.0);
  };
}

// A straight line through the origin along `direction` (arc length s).
inline CurveFunction Line(const Eigen::Vector3d& direction) {
  const Eigen::Vector3d unit = direction.normalized();
  return [=](double s) -> Eigen::Vector3d { return s * unit; };
}

// Helix of radius r and rise c per radian through the origin at t = 0.
inline CurveFunction Helix(double radius_mm, double rise_mm_per_rad) {
  return [=](double t) -> Eigen::Vector3d {
    return Eigen::Vector3d(radius_mm * std::sin(t), radius_mm * (1.0 - std::cos(t)),
                           rise_mm_per_rad * t);
  };
}

// Samples f at t0, t0 + step, ..., t1 (t1 included).
inline std::vector<Eigen::Vector3d> Samples(const CurveFunction& f, double t0, double t1,
                                            int count) {
  std::vector<Eigen::Vector3d> p;
  for (int i = 0; i < count; ++i) p.push_back(f(t0 + (t1 - t0) * i / (count - 1)));
  return p;
}

// A joint: left = f_left on [t_left, 0], right = f_right on [0, t_right],
// points every `spacing` parameter units.
inline BlendJointInput MakeJoint(const CurveFunction& left, double t_left,
                                 const CurveFunction& right, double t_right, double spacing,
                                 double tolerance_mm) {
  BlendJointInput in;
  in.left = ApproximateCurve(left, t_left, 0.0, 8);
  in.right = ApproximateCurve(right, 0.0, t_right, 8);
  in.left_points = Samples(left, t_left, 0.0, static_cast<int>(std::round(-t_left / spacing)) + 1);
  in.right_points = Samples(right, 0.0, t_right, static_cast<int>(std::round(t_right / spacing)) + 1);
  in.tolerance_mm = tolerance_mm;
  return in;
}

constexpr double kTestToleranceMm = 0.01;
constexpr double kDegToRad = M_PI / 180.0;

// Two arcs (radii 20 and 35 mm, bending opposite ways) with a 1 degree kink.
inline BlendJointInput TwoArcsWithKink() {
  return MakeJoint(PlanarArc(0.0, 1.0 / 20.0), -10.0, PlanarArc(1.0 * kDegToRad, -1.0 / 35.0),
                   10.0, 1.0, kTestToleranceMm);
}

// A line meeting a 15 mm arc with a 0.5 degree kink.
inline BlendJointInput LineMeetingArc() {
  return MakeJoint(PlanarArc(0.0, 0.0), -10.0, PlanarArc(0.5 * kDegToRad, 1.0 / 15.0), 10.0, 1.0,
                   kTestToleranceMm);
}

// An S-shaped joint: y = A sin(w (x - x_i)) - const ends at the origin with an
// inflexion at x_i = kSInflexionX, between P_{i-1} (x = -1) and P_i.
constexpr double kSInflexionX = -0.6;
inline CurveFunction SineWave() {
  return [](double x) -> Eigen::Vector3d {
    const double amplitude = 1.0, w = 0.5;
    return Eigen::Vector3d(x, amplitude * (std::sin(w * (x - kSInflexionX)) - std::sin(-w * kSInflexionX)), 0.0);
  };
}
inline BlendJointInput SShapedJoint() {
  const double slope = 0.5 * std::cos(-0.5 * kSInflexionX);  // dy/dx at x = 0
  return MakeJoint(SineWave(), -6.0, PlanarArc(std::atan(slope) + 0.5 * kDegToRad, -1.0 / 25.0),
                   8.0, 1.0, kTestToleranceMm);
}

// A helix piece (radius 10 mm, rise 2 mm/rad) meeting a line with a 0.5 degree kink.
inline BlendJointInput HelixMeetingLine() {
  const double r = 10.0, c = 2.0;
  const Eigen::Vector3d tangent(r, 0.0, c);  // helix tangent at t = 0
  const Eigen::Vector3d kinked =
      Eigen::AngleAxisd(0.5 * kDegToRad, Eigen::Vector3d::UnitZ()) * tangent.normalized();
  // Helix parameter spacing 0.1 rad ~ 1 mm of arc.
  BlendJointInput in = MakeJoint(Helix(r, c), -1.0, Line(kinked), 10.0, 0.1, kTestToleranceMm);
  in.right_points = Samples(Line(kinked), 0.0, 10.0, 11);
  return in;
}

}  // namespace tpfit::blend_test
