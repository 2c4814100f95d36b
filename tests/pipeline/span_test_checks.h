#pragma once
// Independent checks shared by the span-method tests: both band directions
// of a fit's pieces, and a curve's end directions measured numerically.

#include <Eigen/Core>

#include "geometry/bspline_curve.h"
#include "pipeline/run_fit.h"
#include "toolpath/toolpath.h"

namespace tpfit::span_test {

// Both band directions of a run's fitted pieces, by independent code: every
// point within `tolerance` of some piece (exact feet), and `samples` + 1
// points of each piece within `tolerance` of the run's polyline (gtest
// failures, not a return value).
void ExpectPiecesInsideBothWays(const G1Run& run, const RunFitResult& fit, double tolerance,
                                int samples);

// The unit direction of a curve at its start (or end), by a chord of 1e-7
// of its parameter range: independent of its control points.
Eigen::Vector3d NumericEndDirection(const BSplineCurve& c, bool at_end);

}  // namespace tpfit::span_test
