#pragma once
// Exact closest-point queries against one B-spline curve, prepared once and
// asked many times. This is the project's independent tolerance check: every
// distance it reports is |C(u) - p| at a real parameter u of the curve, so it
// is never smaller than the true distance, and a global search (bounded, not
// sampled) makes it equal to the true distance up to round-off.
//
// Method, per knot span (in Bezier form b_0..b_p on t in [0, 1]):
//  * D(t) = |B(t) - p|^2 is a polynomial of degree 2p; its Bernstein
//    coefficients c_k = sum_{i+j=k} C(p,i) C(p,j) / C(2p,k) (b_i-p).(b_j-p)
//    bound it from below (min_k c_k <= D on the interval).
//  * Root isolation of D' by the Bernstein sign rule: the differences
//    c_{k+1} - c_k have as many sign changes as D' has roots, or more. Zero
//    changes: D is monotone, the lower end is the candidate. One change from
//    - to +: exactly one interior minimum, found by safeguarded Newton
//    (Newton steps inside a shrinking bracket, bisection otherwise) on the
//    real curve's f(u) = C'(u).(C(u) - p). Otherwise the interval is halved
//    (de Casteljau on the c_k), up to kMaxSubdivisionDepth levels.
//  * Intervals whose lower bound cannot beat the best found (less a relative
//    1e-12 margin: differences below that are not resolvable) are pruned.
// Spans are reached through a binary tree of axis-aligned boxes around the
// spans' Bezier points, visited nearest box first and pruned the same way.

#include <Eigen/Core>
#include <array>
#include <vector>

#include "geometry/bezier_span.h"
#include "geometry/bspline_curve.h"
#include "geometry/bspline_kernel.h"

namespace tpfit {

struct CurveProjection {
  double parameter = 0;
  Eigen::Vector3d foot_point = Eigen::Vector3d::Zero();
  double distance_mm = 0;
};

class CurveDistanceQuery {
 public:
  // The curve must be valid (CHECKed) and outlive the query.
  explicit CurveDistanceQuery(const BSplineCurve& curve);

  // Global closest point over all spans.
  CurveProjection Project(const Eigen::Vector3d& point) const;

  // As Project, but spans first_span..last_span (clamped to the valid range)
  // are searched first to get a good bound; the rest of the curve is still
  // searched wherever its boxes could hold a closer point.
  CurveProjection ProjectNear(const Eigen::Vector3d& point, int first_span, int last_span) const;

  // Index of the span holding parameter u (the last span for the end).
  int SpanOf(double u) const;
  int NumSpans() const { return static_cast<int>(spans_.size()); }

 private:
  struct Best;
  // Bernstein coefficients of a squared distance (degree 2p); n_ are used.
  struct Coefficients {
    std::array<double, 2 * kMaxBSplineDegree + 1> c;
    int n = 0;
  };
  struct Node {
    Eigen::Vector3d lo, hi;             // box, mm
    int first_span = 0, last_span = 0;  // inclusive span range
    int left = -1, right = -1;          // children, -1 for a leaf
  };
  int Build(int first_span, int last_span);
  void SearchTree(int node, const Eigen::Vector3d& point, int skip_first, int skip_last,
                  Best* best) const;
  void SearchSpan(int span, const Eigen::Vector3d& point, Best* best) const;
  void SearchInterval(int span, const Coefficients& c, double t0, double t1, int depth,
                      const Eigen::Vector3d& point, Best* best) const;
  void Consider(double u, const Eigen::Vector3d& point, Best* best) const;
  void NewtonOnBracket(double ua, double ub, const Eigen::Vector3d& point, Best* best) const;

  const BSplineCurve& curve_;
  std::vector<BezierSpan> spans_;
  std::vector<Node> nodes_;
  std::vector<int> leaf_of_span_;  // node index of each span's leaf
  // pair_weights_[i * (p+1) + j] = C(p,i) C(p,j) / C(2p,i+j).
  std::vector<double> pair_weights_;
};

}  // namespace tpfit
