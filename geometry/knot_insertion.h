#pragma once
// Knot insertion (Boehm's algorithm). The kernel is templated on the point
// type (Eigen vectors of double or of ceres::Jet; knots stay double), so it
// can refine control points that are optimisation variables. Inserting a
// knot never changes the curve, only its representation.

#include <glog/logging.h>

#include <vector>

#include "geometry/bspline_curve.h"
#include "geometry/bspline_kernel.h"

namespace tpfit {

// Inserts u once into (knots, control_points) of a clamped B-spline of
// `degree`. u must lie strictly inside the parameter range, with its
// current multiplicity below the degree (CHECKed). With k the span
// (U[k] <= u < U[k+1]) and s the multiplicity of u, the new points are
//   Q_i = P_i                                   i <= k - p
//   Q_i = a_i P_i + (1 - a_i) P_{i-1},          k-p+1 <= i <= k-s,
//         a_i = (u - U_i) / (U_{i+p} - U_i)
//   Q_i = P_{i-1}                               i >= k - s + 1
// and u is placed after U[k].
template <typename Point>
void InsertKnotOnce(std::vector<double>* knots, int degree, std::vector<Point>* control_points,
                    double u) {
  const int p = degree;
  std::vector<double>& U = *knots;
  std::vector<Point>& P = *control_points;
  CHECK(u > U[p] && u < U[U.size() - p - 1]) << "knot " << u << " outside the open range";
  const int k = FindSpan(U, p, u);
  int s = 0;
  while (k - s >= 0 && U[k - s] == u) ++s;
  CHECK_LT(s, p) << "knot " << u << " already has multiplicity " << s;
  std::vector<Point> Q;
  Q.reserve(P.size() + 1);
  for (int i = 0; i <= k - p; ++i) Q.push_back(P[i]);
  for (int i = k - p + 1; i <= k - s; ++i) {
    const double a = (u - U[i]) / (U[i + p] - U[i]);
    Q.push_back(P[i] * a + P[i - 1] * (1.0 - a));
  }
  for (int i = k - s + 1; i <= static_cast<int>(P.size()); ++i) Q.push_back(P[i - 1]);
  U.insert(U.begin() + k + 1, u);
  P = std::move(Q);
}

// Multiplicity of the value u in the knot vector (exact comparison).
int KnotMultiplicity(const std::vector<double>& knots, double u);

// The same curve with u inserted `times` more times (multiplicity after
// insertion at most the degree; CHECKed).
BSplineCurve InsertKnot(const BSplineCurve& curve, double u, int times = 1);

}  // namespace tpfit
