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
  // Cox-de Boor in one triangular table: ndu[j][r] (r < j) holds the knot
  // differences, ndu[r][j] (r <= j) the degree-j basis values; the
  // derivatives follow from differences of the lower-degree columns
  // (the textbook recurrence, e.g. Piegl and Tiller, The NURBS Book, 2.3).
  constexpr int kMax = kMaxBSplineDegree + 1;
  const int p = degree;
  const int s = span;
  const int n = std::min(order, p);
  double ndu[kMax][kMax];
  double left[kMax];
  double right[kMax];
  ndu[0][0] = 1.0;
  for (int j = 1; j <= p; ++j) {
    left[j] = u - knots[s + 1 - j];
    right[j] = knots[s + j] - u;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      ndu[j][r] = right[r + 1] + left[j - r];
      const double temp = ndu[r][j - 1] / ndu[j][r];
      ndu[r][j] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    ndu[j][j] = saved;
  }
  const int width = p + 1;
  for (int j = 0; j <= p; ++j) ders[j] = ndu[j][p];
  double a[2][kMax];
  for (int r = 0; r <= p; ++r) {
    int s1 = 0;
    int s2 = 1;
    a[0][0] = 1.0;
    for (int k = 1; k <= n; ++k) {
      double d = 0.0;
      const int rk = r - k;
      const int pk = p - k;
      if (r >= k) {
        a[s2][0] = a[s1][0] / ndu[pk + 1][rk];
        d = a[s2][0] * ndu[rk][pk];
      }
      const int j1 = rk >= -1 ? 1 : -rk;
      const int j2 = r - 1 <= pk ? k - 1 : p - r;
      for (int j = j1; j <= j2; ++j) {
        a[s2][j] = (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][rk + j];
        d += a[s2][j] * ndu[rk + j][pk];
      }
      if (r <= pk) {
        a[s2][k] = -a[s1][k - 1] / ndu[pk + 1][r];
        d += a[s2][k] * ndu[r][pk];
      }
      ders[k * width + r] = d;
      std::swap(s1, s2);
    }
  }
  // Scale order k by p! / (p-k)!.
  double factor = p;
  for (int k = 1; k <= n; ++k) {
    for (int j = 0; j <= p; ++j) ders[k * width + j] *= factor;
    factor *= p - k;
  }
  for (int k = n + 1; k <= order; ++k) {
    for (int j = 0; j <= p; ++j) ders[k * width + j] = 0.0;
  }
}

}  // namespace tpfit
