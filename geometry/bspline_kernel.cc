#include "geometry/bspline_kernel.h"

#include <algorithm>

namespace tpfit {

int FindSpan(const std::vector<double>& knots, int degree, double u) {
  const int n = static_cast<int>(knots.size()) - degree - 1;  // control points
  assert(n > degree);
  if (u >= knots[n]) {
    // The end of the range: the last span with positive length.
    int s = n - 1;
    while (s > degree && knots[s] >= knots[s + 1]) --s;
    return s;
  }
  if (u <= knots[degree]) {
    int s = degree;
    while (s < n - 1 && knots[s + 1] <= knots[s]) ++s;
    return s;
  }
  // upper_bound gives the first knot > u; the span starts one before it.
  const auto it = std::upper_bound(knots.begin() + degree, knots.begin() + n + 1, u);
  return static_cast<int>(it - knots.begin()) - 1;
}

void BasisFunctionDerivatives(const std::vector<double>& knots, int degree, int span, double u,
                              int order, double* ders) {
  std::array<double, kMaxBSplineDegree + 1> unit{};
  std::array<double, kMaxBSplineDegree + 2> values{};
  for (int j = 0; j <= degree; ++j) {
    unit.fill(0.0);
    unit[j] = 1.0;
    EvaluateSpanDerivatives<double, double>(knots.data(), degree, span, u, unit.data(),
                                            std::min(order, kMaxBSplineDegree + 1), values.data());
    for (int k = 0; k <= order; ++k) {
      ders[k * (degree + 1) + j] = k <= degree ? values[k] : 0.0;
    }
  }
}

}  // namespace tpfit
