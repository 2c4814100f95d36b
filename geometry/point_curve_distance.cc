#include "geometry/point_curve_distance.h"

namespace tpfit {

CurveProjection ProjectPointOnCurve(const BSplineCurve& curve, const Eigen::Vector3d& point) {
  return CurveDistanceQuery(curve).Project(point);
}

std::vector<CurveProjection> ProjectOrderedPoints(const BSplineCurve& curve,
                                                  const std::vector<Eigen::Vector3d>& points) {
  std::vector<CurveProjection> out;
  out.reserve(points.size());
  if (points.empty()) return out;
  const CurveDistanceQuery query(curve);
  int previous_span = -1;
  for (const Eigen::Vector3d& p : points) {
    const CurveProjection projection =
        previous_span < 0 ? query.Project(p)
                          : query.ProjectNear(p, previous_span - kOrderedSearchWindowSpans,
                                              previous_span + kOrderedSearchWindowSpans);
    previous_span = query.SpanOf(projection.parameter);
    out.push_back(projection);
  }
  return out;
}

std::vector<double> DistancesToCurve(const BSplineCurve& curve,
                                     const std::vector<Eigen::Vector3d>& points) {
  std::vector<double> out;
  out.reserve(points.size());
  for (const CurveProjection& p : ProjectOrderedPoints(curve, points)) out.push_back(p.distance_mm);
  return out;
}

}  // namespace tpfit
