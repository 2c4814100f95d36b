#pragma once
// Exact point-to-curve distances: the project's independent tolerance check.
// Both functions use CurveDistanceQuery (see curve_distance_query.h for the
// method). A reported distance is always |C(u) - p| for a real parameter u,
// so it is never smaller than the true distance; the bounded global search
// makes it equal to it up to round-off (about 1e-12 relative).

#include <Eigen/Core>
#include <vector>

#include "geometry/bspline_curve.h"
#include "geometry/curve_distance_query.h"  // CurveProjection

namespace tpfit {

// Closest point of the whole curve to `point` (global over all spans). Builds
// a CurveDistanceQuery per call: for many points use DistancesToCurve or a
// CurveDistanceQuery directly.
CurveProjection ProjectPointOnCurve(const BSplineCurve& curve, const Eigen::Vector3d& point);

// Distances in mm of ORDERED points (following the curve's direction, as the
// data points of a fit do) to the curve. For each point the spans within
// kOrderedSearchWindowSpans of the previous point's foot span are searched
// first; the rest of the curve is then searched only where its bounding boxes
// could still hold a closer point, so the result is the global one.
constexpr int kOrderedSearchWindowSpans = 2;
std::vector<double> DistancesToCurve(const BSplineCurve& curve,
                                     const std::vector<Eigen::Vector3d>& points);

// As DistancesToCurve, returning the full projections.
std::vector<CurveProjection> ProjectOrderedPoints(const BSplineCurve& curve,
                                                  const std::vector<Eigen::Vector3d>& points);

}  // namespace tpfit
