#include "geometry/test_bspline_curves.h"

#include <glog/logging.h>

#include <cmath>

#include "geometry/cubic_degree.h"

namespace tpfit {

BSplineCurve BSplineFromControlPoints(const std::vector<Eigen::Vector3d>& control_points,
                                      int degree) {
  CHECK_GE(static_cast<int>(control_points.size()), degree + 1);
  BSplineCurve c;
  c.degree = degree;
  c.control_points = control_points;
  c.knots = ClampedUniformKnots(static_cast<int>(control_points.size()), degree);
  return c;
}

BSplineCurve BezierCircle(double radius_mm, int segments) {
  CHECK_GE(segments, 2);
  const double theta = 2 * M_PI / segments;
  const double handle = 4.0 / 3.0 * std::tan(theta / 4) * radius_mm;
  BSplineCurve c;
  c.degree = kCubicDegree;
  const auto on_circle = [radius_mm](double a) {
    return Eigen::Vector3d(radius_mm * std::cos(a), radius_mm * std::sin(a), 0);
  };
  const auto tangent = [](double a) { return Eigen::Vector3d(-std::sin(a), std::cos(a), 0); };
  c.knots = {0, 0, 0, 0};
  for (int i = 0; i < segments; ++i) {
    const double a = i * theta, b = (i + 1) * theta;
    if (i == 0) c.control_points.push_back(on_circle(a));
    c.control_points.push_back(on_circle(a) + handle * tangent(a));
    c.control_points.push_back(on_circle(b) - handle * tangent(b));
    c.control_points.push_back(on_circle(b));
    const double knot = (i + 1.0) / segments;
    for (int m = 0; m < (i + 1 < segments ? 3 : 4); ++m)
      c.knots.push_back(i + 1 < segments ? knot : 1.0);
  }
  return c;
}

BSplineCurve WavyTestCurve() {
  BSplineCurve c;
  c.degree = kCubicDegree;
  c.control_points = {{0, 0, 0},  {2, 3, 0.5},  {5, 2, 1},  {7, -1, 0.5}, {9, 0, -1},
                      {10, 3, 0}, {12, 4, 1.5}, {15, 2, 2}, {17, 0, 1}};
  c.knots = {0, 0, 0, 0, 0.1, 0.3, 0.45, 0.6, 0.8, 1, 1, 1, 1};
  return c;
}

BSplineCurve SineWaveCurve(int spans, double span_length_mm) {
  CHECK_GE(spans, 1);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < spans + 3; ++i) {
    const double x = i * span_length_mm;
    points.push_back({x, 3 * span_length_mm * std::sin(0.4 * i), 0.05 * x});
  }
  return BSplineFromControlPoints(points, 3);
}

}  // namespace tpfit
