#pragma once
// Differential properties of a path sampled at ordered stations: the G01
// points themselves (finite differences, polyline_differentials.h) or dense
// samples of a B-spline path (analytic derivatives, spline_differentials.h).
// Both fill the same struct so that feature detection, metrics and output
// treat input and output paths alike.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <limits>
#include <vector>

namespace tpfit {

constexpr double kUndefined = std::numeric_limits<double>::quiet_NaN();

// Struct of arrays, all of size size(). A value that the stencil cannot
// define (near the ends of a polyline) is NaN; a direction that is not
// defined (zero curvature) is the zero vector.
struct DifferentialSamples {
  std::vector<Eigen::Vector3d> points_mm;
  // Index of the station in its source: the G01 point index in the run's
  // points_mm (polyline), or the index of the spline piece (spline path).
  std::vector<std::size_t> source_index;
  std::vector<double> s_mm;              // arc length from the first station
  std::vector<double> curvature_per_mm;  // k >= 0
  std::vector<double> jerk_per_mm2;      // |d^3 C / ds^3| (geometric jerk)
  std::vector<double> torsion_per_mm;    // tau = -dB/ds . N
  std::vector<double> dkds_per_mm2;      // F = dk/ds
  std::vector<Eigen::Vector3d> tangent;   // unit T
  std::vector<Eigen::Vector3d> binormal;  // unit B = T x N, zero when k ~ 0

  std::size_t size() const { return points_mm.size(); }
  void Resize(std::size_t n) {
    points_mm.assign(n, Eigen::Vector3d::Zero());
    source_index.assign(n, 0);
    s_mm.assign(n, 0.0);
    curvature_per_mm.assign(n, kUndefined);
    jerk_per_mm2.assign(n, kUndefined);
    torsion_per_mm.assign(n, kUndefined);
    dkds_per_mm2.assign(n, kUndefined);
    tangent.assign(n, Eigen::Vector3d::Zero());
    binormal.assign(n, Eigen::Vector3d::Zero());
  }
};

}  // namespace tpfit
