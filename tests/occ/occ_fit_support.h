#pragma once
// Shared inputs and the independent distance check for the OCC baseline
// tests. The distance here is deliberately separate from the fitters' own
// reports and from solvers/occ's deviation estimate.

#include <Eigen/Core>
#include <vector>

#include "geometry/bspline_curve.h"

namespace tpfit {
namespace occ_test {

// `count` points on a circle arc of `radius_mm` in the XY plane, from angle 0
// to `sweep_rad`, evenly spaced by angle.
std::vector<Eigen::Vector3d> SampleArc(double radius_mm, double sweep_rad, int count);

// The same arc with every coordinate perturbed by uniform noise in
// [-noise_mm, noise_mm] from a fixed-seed generator.
std::vector<Eigen::Vector3d> SampleNoisyArc(double radius_mm, double sweep_rad, int count,
                                            double noise_mm, unsigned seed);

// `count` points, evenly spaced in x over [0, 30] mm, of the wavy space curve
// (x, 2 sin x, 0.5 cos 0.7x): many curvature changes, so a smooth fit is
// limited by the tolerance rather than by the data.
std::vector<Eigen::Vector3d> SampleWavyCurve(int count);

// A non-planar cubic B-spline with 7 control points and non-uniform knots.
BSplineCurve ReferenceCubic();

// `count` points of `curve` at evenly spaced parameters.
std::vector<Eigen::Vector3d> SampleCurve(const BSplineCurve& curve, int count);

// Number of curve samples used by IndependentMaxDistanceMm.
constexpr int kDistanceSamples = 100000;

// Max over points of the minimum distance to kDistanceSamples evenly spaced
// (in parameter) samples of `curve`, in mm. Each candidate is a point on the
// curve, so this is never below the true distance (only slightly above).
double IndependentMaxDistanceMm(const BSplineCurve& curve,
                                const std::vector<Eigen::Vector3d>& points);

}  // namespace occ_test
}  // namespace tpfit
