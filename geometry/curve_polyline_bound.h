#pragma once
// Direction (b) of the tolerance band: how far a curve strays from a
// polyline, as a proven upper bound over the WHOLE curve, not over samples.
//
// Method (branch and bound on Bezier pieces):
//  * Distance to one segment S is a convex function of the point, so over
//    the convex hull of a Bezier piece's control points b_i it is at most
//    max_i d(b_i, S); the curve piece lies in that hull. The distance to the
//    polyline is the minimum over its segments, hence
//        max_t d(B(t), polyline) <= U = min_S max_i d(b_i, S).
//    U is an upper bound whatever subset of segments is searched.
//  * A lower bound L is the true distance of real curve points (the piece's
//    end and middle points), so max over the curve lies in [L, U].
//  * Pieces whose U could still raise the maximum above what is already
//    proven are halved by de Casteljau; halving shrinks the hull, so U - L
//    falls like the piece's size. Refinement stops at `resolution_mm`.
// Segments are reached through a binary tree of boxes over index ranges
// (a tool path's segments are spatially coherent in index order), visited
// and pruned by the box distance, which bounds every segment inside.

#include <Eigen/Core>
#include <vector>

#include "geometry/bspline_curve.h"

namespace tpfit {

struct CurvePolylineBoundOptions {
  // Refine until the bound is within this of the proven maximum (mm).
  double resolution_mm = 1e-5;
  // Pieces whose bound is at or below this need no refinement (mm): e.g.
  // a fraction of the tolerance when only "inside or not" matters.
  double accept_below_mm = 0.0;
  // Most halvings of one Bezier span (count); a piece at this depth keeps
  // its bound (still an upper bound, only looser).
  int max_depth = 40;
  bool IsValid(std::string* why) const;
};

struct CurvePolylineBound {
  double upper_bound_mm = 0.0;  // never below the true max distance
  double lower_bound_mm = 0.0;  // attained at a real curve point
  double worst_parameter = 0.0;  // curve parameter where the lower bound is attained
  // Parameter intervals [a, b] of the final pieces whose bound exceeds the
  // threshold given to BoundCurve (possible violations), merged, in order.
  std::vector<std::pair<double, double>> outside;
};

// A polyline prepared for many bound queries. The points must outlive it.
class PolylineDistanceField {
 public:
  explicit PolylineDistanceField(const std::vector<Eigen::Vector3d>& points);

  // Exact distance from p to the polyline (a single point: to that point).
  double Distance(const Eigen::Vector3d& p) const;
  // Index of a nearest segment (i: from point i to point i + 1).
  int NearestSegment(const Eigen::Vector3d& p) const;
  // True when a segment within `radius_mm` of p points along `direction`
  // (positive dot product): a curve there with that tangent runs forward.
  bool HasSegmentAlong(const Eigen::Vector3d& p, const Eigen::Vector3d& direction,
                       double radius_mm) const;

  // min over segments of max over `hull` of the distance to that segment:
  // an upper bound of the distance of every point in the hull's convex hull.
  double HullBound(const std::vector<Eigen::Vector3d>& hull) const;

  // Bound of max_u d(curve(u), polyline). Pieces are refined only while
  // their bound exceeds max(proven maximum, options.accept_below_mm,
  // `floor_mm`) by more than the resolution; `floor_mm` lets a caller that
  // bounds many curves skip work below a maximum it has already proven.
  // `outside` collects the pieces whose final bound exceeds `threshold_mm`.
  CurvePolylineBound BoundCurve(const BSplineCurve& curve, const CurvePolylineBoundOptions& options,
                                double threshold_mm, double floor_mm = 0.0) const;

  std::size_t NumPoints() const { return points_.size(); }
  const Eigen::Vector3d& Point(std::size_t i) const { return points_[i]; }

 private:
  struct Node {
    Eigen::Vector3d lo, hi;
    int first = 0, last = 0;  // segment index range, inclusive
    int left = -1, right = -1;
  };
  int Build(int first, int last);
  void SearchPoint(int node, const Eigen::Vector3d& p, double* best, int* segment) const;
  bool SearchAlong(int node, const Eigen::Vector3d& p, const Eigen::Vector3d& direction,
                   double radius_mm) const;
  void SearchHull(int node, const std::vector<Eigen::Vector3d>& hull, double* best) const;
  double SegmentHullMax(int segment, const std::vector<Eigen::Vector3d>& hull) const;

  const std::vector<Eigen::Vector3d>& points_;
  std::vector<Node> nodes_;
  int root_ = -1;
};

// Convenience for one curve against one polyline.
CurvePolylineBound BoundCurveToPolyline(const BSplineCurve& curve,
                                        const std::vector<Eigen::Vector3d>& polyline,
                                        const CurvePolylineBoundOptions& options,
                                        double threshold_mm);

}  // namespace tpfit
