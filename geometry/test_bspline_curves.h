#pragma once
// Fixed B-spline curves for tests and benchmarks of every module.

#include <Eigen/Core>
#include <vector>

#include "geometry/bspline_curve.h"

namespace tpfit {

// Clamped uniform B-spline of `degree` on [0, 1] with these control points.
BSplineCurve BSplineFromControlPoints(const std::vector<Eigen::Vector3d>& control_points,
                                      int degree = 3);

// A full circle of radius_mm about the origin in the XY plane, as `segments`
// cubic Bezier arcs of equal angle theta = 2 pi / segments joined with G1
// continuity (interior knots of multiplicity 3 at i/segments). Each arc uses
// the handle length (4/3) tan(theta/4) R, whose radial error is about
// 2.7e-4 R (theta / (pi/2))^6: 1.6e-11 R for 64 segments.
BSplineCurve BezierCircle(double radius_mm, int segments);

// A fixed non-planar cubic with 9 control points and non-uniform knots on
// [0, 1]: a generic smooth test curve about 20 mm long.
BSplineCurve WavyTestCurve();

// A planar-ish cubic over `spans` uniform spans following a sine wave with
// a slow rise in z: for benchmarks that need many spans.
BSplineCurve SineWaveCurve(int spans, double span_length_mm);

}  // namespace tpfit
