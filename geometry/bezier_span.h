#pragma once
// The Bezier form of each knot span of a B-spline curve. The Bezier control
// points of a span bound it (convex hull property), which is what the exact
// point-curve distance uses to isolate and prune.

#include <Eigen/Core>
#include <vector>

#include "geometry/bspline_curve.h"

namespace tpfit {

struct BezierSpan {
  double u0 = 0.0;                      // parameter at t = 0
  double u1 = 0.0;                      // parameter at t = 1; u = u0 + t (u1 - u0)
  std::vector<Eigen::Vector3d> points;  // degree + 1 Bezier control points, mm
};

// One BezierSpan per non-empty knot span, in parameter order. Built from the
// derivatives at the span start: with h = u1 - u0, the forward differences
// of the Bezier points are Delta^k b_0 = (p-k)!/p! h^k C^(k)(u0) and
// b_j = sum_k binom(j,k) Delta^k b_0.
std::vector<BezierSpan> ToBezierSpans(const BSplineCurve& curve);

// Binomial coefficient n over k for 0 <= k <= n <= 2 * kMaxBSplineDegree.
double Binomial(int n, int k);

}  // namespace tpfit
