#include "geometry/curve_polyline_bound.h"

#include <glog/logging.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "geometry/bezier_span.h"
#include "geometry/polyline.h"

namespace tpfit {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double BoxDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  const Eigen::Vector3d below = (lo - p).cwiseMax(0.0);
  const Eigen::Vector3d above = (p - hi).cwiseMax(0.0);
  return (below + above).norm();
}

// One Bezier piece of a span on the parameter interval [u0, u1].
struct Piece {
  std::vector<Eigen::Vector3d> b;
  double u0 = 0.0, u1 = 0.0;
  double upper = 0.0;
  int depth = 0;
  bool operator<(const Piece& o) const { return upper < o.upper; }  // max-heap
};

// De Casteljau at t = 1/2: the two halves' control points.
void SplitHalf(const std::vector<Eigen::Vector3d>& b, std::vector<Eigen::Vector3d>* left,
               std::vector<Eigen::Vector3d>* right) {
  const int n = static_cast<int>(b.size());
  std::vector<Eigen::Vector3d> w = b;
  left->assign(n, Eigen::Vector3d::Zero());
  right->assign(n, Eigen::Vector3d::Zero());
  (*left)[0] = w[0];
  (*right)[n - 1] = w[n - 1];
  for (int level = 1; level < n; ++level) {
    for (int i = 0; i + level < n; ++i) w[i] = 0.5 * (w[i] + w[i + 1]);
    (*left)[level] = w[0];
    (*right)[n - 1 - level] = w[n - 1 - level];
  }
}

// The piece's point at t = 1/2 (the same de Casteljau levels as SplitHalf).
Eigen::Vector3d Midpoint(std::vector<Eigen::Vector3d> w) {
  for (std::size_t level = 1; level < w.size(); ++level) {
    for (std::size_t i = 0; i + level < w.size(); ++i) w[i] = 0.5 * (w[i] + w[i + 1]);
  }
  return w[0];
}

}  // namespace

bool CurvePolylineBoundOptions::IsValid(std::string* why) const {
  if (!(resolution_mm > 0.0) || !std::isfinite(resolution_mm)) {
    *why = "resolution_mm must be > 0";
    return false;
  }
  if (!(accept_below_mm >= 0.0)) {
    *why = "accept_below_mm must be >= 0";
    return false;
  }
  if (max_depth < 0 || max_depth > 60) {
    *why = "max_depth must be in [0, 60]";
    return false;
  }
  return true;
}

PolylineDistanceField::PolylineDistanceField(const std::vector<Eigen::Vector3d>& points)
    : points_(points) {
  CHECK(!points.empty()) << "a polyline needs a point";
  const int segments = std::max(1, static_cast<int>(points.size()) - 1);
  nodes_.reserve(2 * segments);
  root_ = Build(0, segments - 1);
}

int PolylineDistanceField::Build(int first, int last) {
  Node node;
  node.first = first;
  node.last = last;
  const int end = std::min(last + 1, static_cast<int>(points_.size()) - 1);
  node.lo = node.hi = points_[first];
  for (int i = first; i <= end; ++i) {
    node.lo = node.lo.cwiseMin(points_[i]);
    node.hi = node.hi.cwiseMax(points_[i]);
  }
  const int index = static_cast<int>(nodes_.size());
  nodes_.push_back(node);
  if (last - first >= 4) {
    const int mid = first + (last - first) / 2;
    const int l = Build(first, mid);
    const int r = Build(mid + 1, last);
    nodes_[index].left = l;
    nodes_[index].right = r;
  }
  return index;
}

double PolylineDistanceField::SegmentHullMax(int segment,
                                             const std::vector<Eigen::Vector3d>& hull) const {
  const Eigen::Vector3d& a = points_[segment];
  const Eigen::Vector3d& b = points_[std::min<std::size_t>(segment + 1, points_.size() - 1)];
  double worst = 0.0;
  for (const Eigen::Vector3d& p : hull) worst = std::max(worst, PointSegmentDistance(p, a, b));
  return worst;
}

void PolylineDistanceField::SearchPoint(int index, const Eigen::Vector3d& p, double* best,
                                        int* segment) const {
  const Node& node = nodes_[index];
  if (BoxDistance(p, node.lo, node.hi) >= *best) return;
  if (node.left < 0) {
    for (int s = node.first; s <= node.last; ++s) {
      const Eigen::Vector3d& a = points_[s];
      const Eigen::Vector3d& b = points_[std::min<std::size_t>(s + 1, points_.size() - 1)];
      const double d = PointSegmentDistance(p, a, b);
      if (d < *best) {
        *best = d;
        *segment = s;
      }
    }
    return;
  }
  const double dl = BoxDistance(p, nodes_[node.left].lo, nodes_[node.left].hi);
  const double dr = BoxDistance(p, nodes_[node.right].lo, nodes_[node.right].hi);
  const int first = dl <= dr ? node.left : node.right;
  SearchPoint(first, p, best, segment);
  SearchPoint(first == node.left ? node.right : node.left, p, best, segment);
}

double PolylineDistanceField::Distance(const Eigen::Vector3d& p) const {
  double best = kInf;
  int segment = 0;
  SearchPoint(root_, p, &best, &segment);
  return best;
}

int PolylineDistanceField::NearestSegment(const Eigen::Vector3d& p) const {
  double best = kInf;
  int segment = 0;
  SearchPoint(root_, p, &best, &segment);
  return segment;
}

bool PolylineDistanceField::SearchAlong(int index, const Eigen::Vector3d& p,
                                        const Eigen::Vector3d& direction, double radius_mm) const {
  const Node& node = nodes_[index];
  if (BoxDistance(p, node.lo, node.hi) > radius_mm) return false;
  if (node.left < 0) {
    for (int s = node.first; s <= node.last; ++s) {
      const Eigen::Vector3d& a = points_[s];
      const Eigen::Vector3d& b = points_[std::min<std::size_t>(s + 1, points_.size() - 1)];
      if ((b - a).dot(direction) > 0.0 && PointSegmentDistance(p, a, b) <= radius_mm) return true;
    }
    return false;
  }
  return SearchAlong(node.left, p, direction, radius_mm) ||
         SearchAlong(node.right, p, direction, radius_mm);
}

bool PolylineDistanceField::HasSegmentAlong(const Eigen::Vector3d& p,
                                            const Eigen::Vector3d& direction,
                                            double radius_mm) const {
  return SearchAlong(root_, p, direction, radius_mm);
}

// A node can only hold a segment whose hull maximum is at least the largest
// box distance of the hull points (every segment lies inside the box).
void PolylineDistanceField::SearchHull(int index, const std::vector<Eigen::Vector3d>& hull,
                                       double* best) const {
  const Node& node = nodes_[index];
  const auto box_bound = [&](const Node& n) {
    double m = 0.0;
    for (const Eigen::Vector3d& p : hull) m = std::max(m, BoxDistance(p, n.lo, n.hi));
    return m;
  };
  if (box_bound(node) >= *best) return;
  if (node.left < 0) {
    for (int s = node.first; s <= node.last; ++s) *best = std::min(*best, SegmentHullMax(s, hull));
    return;
  }
  const double dl = box_bound(nodes_[node.left]);
  const double dr = box_bound(nodes_[node.right]);
  const int first = dl <= dr ? node.left : node.right;
  SearchHull(first, hull, best);
  SearchHull(first == node.left ? node.right : node.left, hull, best);
}

double PolylineDistanceField::HullBound(const std::vector<Eigen::Vector3d>& hull) const {
  double best = kInf;
  SearchHull(root_, hull, &best);
  return best;
}

CurvePolylineBound PolylineDistanceField::BoundCurve(const BSplineCurve& curve,
                                                     const CurvePolylineBoundOptions& options,
                                                     double threshold_mm, double floor_mm) const {
  std::string why;
  CHECK(options.IsValid(&why)) << why;
  CurvePolylineBound result;
  std::priority_queue<Piece> open;
  double proven = 0.0;
  // The lower bound: true distances at real curve points of a piece (its
  // ends are curve points; its middle is evaluated by de Casteljau).
  const auto prove = [&](const Piece& piece) {
    const std::pair<double, Eigen::Vector3d> candidates[] = {
        {piece.u0, piece.b.front()},
        {0.5 * (piece.u0 + piece.u1), Midpoint(piece.b)},
        {piece.u1, piece.b.back()}};
    for (const auto& [u, p] : candidates) {
      const double d = Distance(p);
      if (d > proven) {
        proven = d;
        result.worst_parameter = u;
      }
    }
  };
  const auto push = [&](Piece piece) {
    prove(piece);
    piece.upper = HullBound(piece.b);
    open.push(std::move(piece));
  };
  for (BezierSpan& span : ToBezierSpans(curve)) {
    Piece piece;
    piece.b = std::move(span.points);
    piece.u0 = span.u0;
    piece.u1 = span.u1;
    push(std::move(piece));
  }
  std::vector<Piece> done;
  while (!open.empty()) {
    const double stop = std::max({proven, options.accept_below_mm, floor_mm}) +
                        options.resolution_mm;
    if (open.top().upper <= stop) break;
    Piece piece = open.top();
    open.pop();
    if (piece.depth >= options.max_depth) {
      done.push_back(std::move(piece));
      continue;
    }
    std::vector<Eigen::Vector3d> l, r;
    SplitHalf(piece.b, &l, &r);
    const double um = 0.5 * (piece.u0 + piece.u1);
    Piece a{std::move(l), piece.u0, um, 0.0, piece.depth + 1};
    Piece b{std::move(r), um, piece.u1, 0.0, piece.depth + 1};
    push(std::move(a));
    push(std::move(b));
  }
  while (!open.empty()) {
    done.push_back(open.top());
    open.pop();
  }
  std::vector<std::pair<double, double>> outside;
  for (const Piece& p : done) {
    result.upper_bound_mm = std::max(result.upper_bound_mm, p.upper);
    if (p.upper > threshold_mm) outside.emplace_back(p.u0, p.u1);
  }
  std::sort(outside.begin(), outside.end());
  for (const auto& iv : outside) {
    if (!result.outside.empty() && iv.first <= result.outside.back().second) {
      result.outside.back().second = std::max(result.outside.back().second, iv.second);
    } else {
      result.outside.push_back(iv);
    }
  }
  result.lower_bound_mm = proven;
  result.upper_bound_mm = std::max(result.upper_bound_mm, proven);
  return result;
}

CurvePolylineBound BoundCurveToPolyline(const BSplineCurve& curve,
                                        const std::vector<Eigen::Vector3d>& polyline,
                                        const CurvePolylineBoundOptions& options,
                                        double threshold_mm) {
  const PolylineDistanceField field(polyline);
  return field.BoundCurve(curve, options, threshold_mm);
}

}  // namespace tpfit
