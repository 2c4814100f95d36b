#include "geometry/bspline_curve.h"

#include <cmath>

#include "geometry/bspline_kernel.h"

namespace tpfit {

bool BSplineCurve::IsValid(std::string* why) const {
  auto fail = [why](const std::string& w) {
    if (why != nullptr) *why = w;
    return false;
  };
  if (degree < 1 || degree > kMaxBSplineDegree) return fail("degree out of range");
  const int n = NumControlPoints();
  if (n < degree + 1) return fail("fewer than degree+1 control points");
  if (static_cast<int>(knots.size()) != n + degree + 1) return fail("knot count != n + p + 1");
  for (std::size_t i = 0; i < knots.size(); ++i) {
    if (!std::isfinite(knots[i])) return fail("non-finite knot");
    if (i > 0 && knots[i] < knots[i - 1]) return fail("knots decrease");
  }
  for (int i = 1; i <= degree; ++i) {
    if (knots[i] != knots[0] || knots[knots.size() - 1 - i] != knots.back()) {
      return fail("knot vector not clamped");
    }
  }
  if (!(EndParameter() > StartParameter())) return fail("empty parameter range");
  for (const Eigen::Vector3d& p : control_points) {
    if (!p.allFinite()) return fail("non-finite control point");
  }
  return true;
}

void BSplineCurve::EvaluateDerivatives(double u, int order, Eigen::Vector3d* derivatives) const {
  const int span = FindSpan(knots, degree, u);
  EvaluateSpanDerivatives<double, Eigen::Vector3d>(knots.data(), degree, span, u,
                                                   &control_points[span - degree], order,
                                                   derivatives);
}

Eigen::Vector3d BSplineCurve::Evaluate(double u) const {
  Eigen::Vector3d out[1];
  EvaluateDerivatives(u, 0, out);
  return out[0];
}

std::vector<double> BSplineCurve::Breakpoints() const {
  std::vector<double> out;
  for (std::size_t i = degree; i + degree < knots.size(); ++i) {
    if (out.empty() || knots[i] > out.back()) out.push_back(knots[i]);
  }
  return out;
}

std::vector<double> ClampedUniformKnots(int num_control_points, int degree) {
  const int spans = num_control_points - degree;
  std::vector<double> knots;
  knots.reserve(num_control_points + degree + 1);
  for (int i = 0; i <= degree; ++i) knots.push_back(0.0);
  for (int i = 1; i < spans; ++i) knots.push_back(static_cast<double>(i) / spans);
  for (int i = 0; i <= degree; ++i) knots.push_back(1.0);
  return knots;
}

}  // namespace tpfit
