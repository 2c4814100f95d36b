#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "geometry/curve_polyline_bound.h"
#include "geometry/point_curve_distance.h"
#include "tests/pipeline/span_test_checks.h"

namespace tpfit::span_test {

void ExpectPiecesInsideBothWays(const G1Run& run, const RunFitResult& fit, double tolerance,
                                int samples) {
  std::vector<double> nearest(run.points_mm.size(), 1e9);
  const PolylineDistanceField field(run.points_mm);
  for (const FittedPiece& p : fit.pieces) {
    const std::vector<double> d = DistancesToCurve(p.curve, run.points_mm);
    for (std::size_t i = 0; i < d.size(); ++i) nearest[i] = std::min(nearest[i], d[i]);
    for (int i = 0; i <= samples; ++i) {
      const double u = p.curve.StartParameter() +
                       (p.curve.EndParameter() - p.curve.StartParameter()) * i / samples;
      ASSERT_LE(field.Distance(p.curve.Evaluate(u)), tolerance) << "u " << u;
    }
  }
  for (std::size_t i = 0; i < nearest.size(); ++i) EXPECT_LE(nearest[i], tolerance) << i;
}

Eigen::Vector3d NumericEndDirection(const BSplineCurve& c, bool at_end) {
  const double u0 = c.StartParameter(), u1 = c.EndParameter(), du = 1e-7 * (u1 - u0);
  return at_end ? (c.Evaluate(u1) - c.Evaluate(u1 - du)).normalized()
                : (c.Evaluate(u0 + du) - c.Evaluate(u0)).normalized();
}

}  // namespace tpfit::span_test
