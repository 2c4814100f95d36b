#include "evaluation/polyline_differentials.h"

#include <glog/logging.h>

#include <cmath>

namespace tpfit {
namespace {

using Eigen::Vector3d;

}  // namespace

DifferentialSamples ComputePolylineDifferentials(const Polyline& points,
                                                 double min_curvature_per_mm) {
  const std::size_t n = points.size();
  DifferentialSamples out;
  out.Resize(n);
  out.points_mm = points;
  for (std::size_t i = 0; i < n; ++i) out.source_index[i] = i;
  out.s_mm = CumulativeChordLength(points);
  if (n < 2) return out;
  const std::vector<double>& s = out.s_mm;
  for (std::size_t i = 1; i < n; ++i) {
    CHECK_GT(s[i], s[i - 1]) << "coincident points " << i - 1 << ", " << i
                             << ": reduce the polyline first";
  }

  // First divided differences d1[i] on [i, i+1], i = 0..n-2 (unit vectors).
  std::vector<Vector3d> d1(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) d1[i] = (points[i + 1] - points[i]) / (s[i + 1] - s[i]);
  // Second divided differences d2[i] on [i-1, i, i+1], i = 1..n-2.
  std::vector<Vector3d> d2(n, Vector3d::Zero());
  for (std::size_t i = 1; i + 1 < n; ++i) d2[i] = (d1[i] - d1[i - 1]) / (s[i + 1] - s[i - 1]);
  // Third divided differences d3[i] on [i-1, i, i+1, i+2], i = 1..n-3.
  std::vector<Vector3d> d3(n, Vector3d::Zero());
  for (std::size_t i = 1; i + 2 < n; ++i) d3[i] = (d2[i + 1] - d2[i]) / (s[i + 2] - s[i - 1]);

  // Tangents: central chord at interior points, the end chords at the ends.
  out.tangent[0] = d1[0];
  out.tangent[n - 1] = d1[n - 2];
  for (std::size_t i = 1; i + 1 < n; ++i) out.tangent[i] = (points[i + 1] - points[i - 1]).normalized();

  std::vector<Vector3d> normal(n, Vector3d::Zero());
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const Vector3d second = 2.0 * d2[i];
    const double k = second.norm();
    out.curvature_per_mm[i] = k;
    if (k > min_curvature_per_mm) {
      normal[i] = second / k;
      const Vector3d b = out.tangent[i].cross(normal[i]);
      // b has norm ~1 whenever N is not parallel to T (it is orthogonal to the
      // chord direction up to O(h^2)); guard the degenerate case anyway.
      if (b.norm() > 1e-12) out.binormal[i] = b.normalized();
    }
  }

  for (std::size_t i = 2; i + 2 < n; ++i) {
    // C''' on [i-2..i+1] is 6 d3[i-1], on [i-1..i+2] is 6 d3[i].
    out.jerk_per_mm2[i] = 0.5 * (6.0 * d3[i - 1] + 6.0 * d3[i]).norm();
    const std::vector<double>& k = out.curvature_per_mm;
    out.dkds_per_mm2[i] =
        0.5 * ((k[i + 1] - k[i]) / (s[i + 1] - s[i]) + (k[i] - k[i - 1]) / (s[i] - s[i - 1]));
    const bool frames = !out.binormal[i - 1].isZero() && !out.binormal[i].isZero() &&
                        !out.binormal[i + 1].isZero();
    if (frames) {
      const Vector3d db = 0.5 * ((out.binormal[i] - out.binormal[i - 1]) / (s[i] - s[i - 1]) +
                                 (out.binormal[i + 1] - out.binormal[i]) / (s[i + 1] - s[i]));
      out.torsion_per_mm[i] = -db.dot(normal[i]);
    }
  }
  return out;
}

}  // namespace tpfit
