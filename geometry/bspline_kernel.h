#pragma once
// Scalar-generic B-spline kernels. They are templated on the scalar T (double
// or ceres::Jet) and on the point type, so the same code evaluates curves in
// the geometry core and inside Ceres cost functors. No Ceres include here.
//
// Conventions: knots U[0..m], degree p, control points P_0..P_{n-1} with
// m = n + p. The span s of a parameter u satisfies U[s] <= u < U[s+1] and
// p <= s <= n-1; only P_{s-p}..P_s act on it.

#include <array>
#include <cassert>
#include <vector>

namespace tpfit {

constexpr int kMaxBSplineDegree = 7;

// Span index for u (a double: for Jets pass the scalar part). u at or beyond
// the end of the range maps to the last non-empty span, u before the start to
// the first one.
int FindSpan(const std::vector<double>& knots, int degree, double u);

// Evaluates C^(k)(u), k = 0..order, of the curve restricted to `span`.
// `local[j]` is the control point P_{span-degree+j}, j = 0..degree.
// Derivative orders above the degree are zero. The derivative control points
// of order k are built locally,
//   L^(k)_j = (p-k+1) (L^(k-1)_{j+1} - L^(k-1)_j) / (U[i+p+1] - U[i+k]), i = s-p+j,
// and each is evaluated by de Boor's algorithm on the shifted knot vector.
// Every denominator spans [U[s], U[s+1]], so none vanishes in a non-empty span.
template <typename T, typename Point>
void EvaluateSpanDerivatives(const double* knots, int degree, int span, const T& u,
                             const Point* local, int order, Point* out) {
  assert(degree >= 0 && degree <= kMaxBSplineDegree);
  const int p = degree;
  const int s = span;
  std::array<Point, kMaxBSplineDegree + 1> level;
  for (int j = 0; j <= p; ++j) level[j] = local[j];
  for (int k = 0; k <= order; ++k) {
    if (k > p) {
      out[k] = local[0] * T(0.0);
      continue;
    }
    if (k > 0) {
      // Differentiate the local control polygon once more.
      for (int j = 0; j <= p - k; ++j) {
        const int i = s - p + j;
        const double scale = (p - k + 1) / (knots[i + p + 1] - knots[i + k]);
        level[j] = (level[j + 1] - level[j]) * T(scale);
      }
    }
    // de Boor on the degree q = p-k curve; local j is global index i = s-p+j.
    const int q = p - k;
    std::array<Point, kMaxBSplineDegree + 1> d;
    for (int j = 0; j <= q; ++j) d[j] = level[j];
    for (int r = 1; r <= q; ++r) {
      for (int j = q; j >= r; --j) {
        const int i = s - p + j;
        const double lo = knots[i + k];
        const double hi = knots[i + p + 1 - r];
        const T alpha = (u - T(lo)) / T(hi - lo);
        d[j] = d[j - 1] * (T(1.0) - alpha) + d[j] * alpha;
      }
    }
    out[k] = d[q];
  }
}

// Values of the derivatives of the p+1 basis functions that act on `span`:
// ders[k * (degree+1) + j] = d^k/du^k N_{span-degree+j, degree}(u), k = 0..order.
void BasisFunctionDerivatives(const std::vector<double>& knots, int degree, int span, double u,
                              int order, double* ders);

}  // namespace tpfit
