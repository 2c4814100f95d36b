#include "geometry/curve_distance_query.h"

#include <glog/logging.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "geometry/bspline_kernel.h"

namespace tpfit {
namespace {

constexpr int kMaxSubdivisionDepth = 30;
constexpr int kMaxNewtonIterations = 100;
// A bound must undercut the best squared distance by this fraction (plus
// kPruneFloorSq) before a region is searched: below it the Bernstein
// coefficients' round-off hides any difference (1e-12 relative in d^2 is
// 5e-13 relative in d).
constexpr double kPruneRelative = 1e-12;
constexpr double kPruneFloorSq = 1e-24;  // mm^2
// Boxes are widened by this (plus a relative part) against round-off in the
// Bezier conversion.
constexpr double kBoxPadding = 1e-9;  // mm
// Newton stops when the bracket is this fraction of the span width.
constexpr double kBracketFraction = 1e-15;

double BoxDistanceSq(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                     const Eigen::Vector3d& p) {
  const Eigen::Vector3d below = (lo - p).cwiseMax(0.0);
  const Eigen::Vector3d above = (p - hi).cwiseMax(0.0);
  return (below + above).squaredNorm();
}

}  // namespace

struct CurveDistanceQuery::Best {
  double distance_sq = std::numeric_limits<double>::infinity();
  double parameter = 0.0;
  Eigen::Vector3d foot = Eigen::Vector3d::Zero();
  // Regions whose lower bound is at or above this cannot hold a closer point.
  double PruneLevel() const {
    if (!std::isfinite(distance_sq)) return distance_sq;
    return distance_sq - (kPruneRelative * distance_sq + kPruneFloorSq);
  }
};

CurveDistanceQuery::CurveDistanceQuery(const BSplineCurve& curve) : curve_(curve) {
  std::string why;
  CHECK(curve.IsValid(&why)) << why;
  spans_ = ToBezierSpans(curve);
  const int p = curve.degree;
  for (int i = 0; i <= p; ++i) {
    for (int j = 0; j <= p; ++j) {
      pair_weights_.push_back(Binomial(p, i) * Binomial(p, j) / Binomial(2 * p, i + j));
    }
  }
  leaf_of_span_.assign(spans_.size(), -1);
  nodes_.reserve(2 * spans_.size());
  Build(0, NumSpans() - 1);
}

int CurveDistanceQuery::Build(int first_span, int last_span) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  Node node;
  node.first_span = first_span;
  node.last_span = last_span;
  if (first_span == last_span) {
    leaf_of_span_[first_span] = index;
    const std::vector<Eigen::Vector3d>& b = spans_[first_span].points;
    node.lo = node.hi = b[0];
    for (const Eigen::Vector3d& q : b) {
      node.lo = node.lo.cwiseMin(q);
      node.hi = node.hi.cwiseMax(q);
    }
    const double pad = kBoxPadding + 1e-12 * (node.hi - node.lo).norm();
    node.lo.array() -= pad;
    node.hi.array() += pad;
  } else {
    const int mid = (first_span + last_span) / 2;
    node.left = Build(first_span, mid);
    node.right = Build(mid + 1, last_span);
    node.lo = nodes_[node.left].lo.cwiseMin(nodes_[node.right].lo);
    node.hi = nodes_[node.left].hi.cwiseMax(nodes_[node.right].hi);
  }
  nodes_[index] = node;
  return index;
}

int CurveDistanceQuery::SpanOf(double u) const {
  const auto it = std::upper_bound(spans_.begin(), spans_.end(), u,
                                   [](double v, const BezierSpan& s) { return v < s.u1; });
  return std::min(static_cast<int>(it - spans_.begin()), NumSpans() - 1);
}

CurveProjection CurveDistanceQuery::Project(const Eigen::Vector3d& point) const {
  return ProjectNear(point, 0, -1);
}

CurveProjection CurveDistanceQuery::ProjectNear(const Eigen::Vector3d& point, int first_span,
                                                int last_span) const {
  first_span = std::max(first_span, 0);
  last_span = std::min(last_span, NumSpans() - 1);
  Best best;
  for (int s = first_span; s <= last_span; ++s) {
    const Node& leaf = nodes_[leaf_of_span_[s]];
    if (BoxDistanceSq(leaf.lo, leaf.hi, point) < best.PruneLevel()) SearchSpan(s, point, &best);
  }
  SearchTree(0, point, first_span, last_span, &best);
  CurveProjection out;
  out.parameter = best.parameter;
  out.foot_point = best.foot;
  out.distance_mm = std::sqrt(best.distance_sq);
  return out;
}

void CurveDistanceQuery::SearchTree(int index, const Eigen::Vector3d& point, int skip_first,
                                    int skip_last, Best* best) const {
  const Node& node = nodes_[index];
  if (node.first_span >= skip_first && node.last_span <= skip_last) return;
  if (BoxDistanceSq(node.lo, node.hi, point) >= best->PruneLevel()) return;
  if (node.left < 0) {
    SearchSpan(node.first_span, point, best);
    return;
  }
  const Node& l = nodes_[node.left];
  const Node& r = nodes_[node.right];
  const bool left_first = BoxDistanceSq(l.lo, l.hi, point) <= BoxDistanceSq(r.lo, r.hi, point);
  SearchTree(left_first ? node.left : node.right, point, skip_first, skip_last, best);
  SearchTree(left_first ? node.right : node.left, point, skip_first, skip_last, best);
}

void CurveDistanceQuery::SearchSpan(int span, const Eigen::Vector3d& point, Best* best) const {
  const std::vector<Eigen::Vector3d>& b = spans_[span].points;
  const int p = static_cast<int>(b.size()) - 1;
  // Span ends are always candidates (they are the curve's ends for the
  // first and last span).
  Consider(spans_[span].u0, point, best);
  Consider(spans_[span].u1, point, best);
  std::array<Eigen::Vector3d, kMaxBSplineDegree + 1> q;
  for (int i = 0; i <= p; ++i) q[i] = b[i] - point;
  Coefficients c;
  c.n = 2 * p + 1;
  c.c.fill(0.0);
  for (int i = 0; i <= p; ++i) {
    for (int j = 0; j <= p; ++j) c.c[i + j] += pair_weights_[i * (p + 1) + j] * q[i].dot(q[j]);
  }
  SearchInterval(span, c, 0.0, 1.0, 0, point, best);
}

void CurveDistanceQuery::SearchInterval(int span, const Coefficients& coefficients, double t0,
                                        double t1, int depth, const Eigen::Vector3d& point,
                                        Best* best) const {
  const double* c = coefficients.c.data();
  const int size = coefficients.n;
  if (*std::min_element(c, c + size) >= best->PruneLevel()) return;
  const BezierSpan& s = spans_[span];
  const auto to_u = [&s](double t) { return s.u0 + t * (s.u1 - s.u0); };
  // Signs of the differences, ignoring those lost in round-off.
  double scale = 0.0;
  for (int k = 0; k < size; ++k) scale = std::max(scale, std::abs(c[k]));
  const double zero = 64 * std::numeric_limits<double>::epsilon() * scale;
  int changes = 0, first_sign = 0, last_sign = 0;
  for (int k = 0; k + 1 < size; ++k) {
    const double d = c[k + 1] - c[k];
    const int sign = d > zero ? 1 : (d < -zero ? -1 : 0);
    if (sign == 0) continue;
    if (first_sign == 0) first_sign = sign;
    if (last_sign != 0 && sign != last_sign) ++changes;
    last_sign = sign;
  }
  if (changes == 0) {
    Consider(to_u(c[0] <= c[size - 1] ? t0 : t1), point, best);
    return;
  }
  if (changes == 1) {
    if (first_sign < 0) {
      NewtonOnBracket(to_u(t0), to_u(t1), point, best);
    } else {  // an interior maximum: the ends hold the minimum
      Consider(to_u(t0), point, best);
      Consider(to_u(t1), point, best);
    }
    return;
  }
  const double tm = 0.5 * (t0 + t1);
  if (depth >= kMaxSubdivisionDepth) {
    // Tangential contact within round-off: any of these is a real foot point.
    NewtonOnBracket(to_u(t0), to_u(t1), point, best);
    Consider(to_u(tm), point, best);
    return;
  }
  // de Casteljau at 1/2 on the scalar Bernstein coefficients.
  Coefficients left, right, work = coefficients;
  left.n = right.n = size;
  const int n = size - 1;
  for (int r = 0; r <= n; ++r) {
    left.c[r] = work.c[0];
    right.c[n - r] = work.c[n - r];
    for (int k = 0; k < n - r; ++k) work.c[k] = 0.5 * (work.c[k] + work.c[k + 1]);
  }
  const double left_min = *std::min_element(left.c.begin(), left.c.begin() + size);
  const double right_min = *std::min_element(right.c.begin(), right.c.begin() + size);
  if (left_min <= right_min) {
    SearchInterval(span, left, t0, tm, depth + 1, point, best);
    SearchInterval(span, right, tm, t1, depth + 1, point, best);
  } else {
    SearchInterval(span, right, tm, t1, depth + 1, point, best);
    SearchInterval(span, left, t0, tm, depth + 1, point, best);
  }
}

void CurveDistanceQuery::Consider(double u, const Eigen::Vector3d& point, Best* best) const {
  const Eigen::Vector3d c = curve_.Evaluate(u);
  const double d2 = (c - point).squaredNorm();
  if (d2 < best->distance_sq) {
    best->distance_sq = d2;
    best->parameter = u;
    best->foot = c;
  }
}

void CurveDistanceQuery::NewtonOnBracket(double ua, double ub, const Eigen::Vector3d& point,
                                         Best* best) const {
  double lo = ua, hi = ub;
  const double tolerance = kBracketFraction * (ub - ua) + 1e-300;
  double u = 0.5 * (lo + hi);
  Eigen::Vector3d d[3];
  for (int it = 0; it < kMaxNewtonIterations && hi - lo > tolerance; ++it) {
    curve_.EvaluateDerivatives(u, 2, d);
    const Eigen::Vector3d r = d[0] - point;
    const double f = d[1].dot(r);
    const double fp = d[2].dot(r) + d[1].squaredNorm();
    if (f == 0.0) break;
    if (f < 0)
      lo = u;
    else
      hi = u;
    double next = fp > 0 ? u - f / fp : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const bool converged = std::abs(next - u) <= tolerance;
    u = next;
    if (converged) break;
  }
  Consider(u, point, best);
}

}  // namespace tpfit
