#pragma once
// Polyline utilities shared by preprocessing and evaluation. Reductions
// return the indices of the points they keep, so every kept point can be
// traced to its input block (nothing is lost without a record).

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace tpfit {

using Polyline = std::vector<Eigen::Vector3d>;

// Cumulative chord length s_0 = 0, s_i = s_{i-1} + |P_i - P_{i-1}| (mm).
std::vector<double> CumulativeChordLength(const Polyline& points);

// Parameters in [0, 1] proportional to chord length (alpha = 1) or to
// |P_i - P_{i-1}|^alpha (alpha = 0.5: centripetal). Degenerate input (total
// length 0) gives uniform parameters.
std::vector<double> ChordLengthParameters(const Polyline& points);
std::vector<double> CentripetalParameters(const Polyline& points);
std::vector<double> PowerParameters(const Polyline& points, double alpha);

// Point reduction: walks the polyline and drops every point closer than
// `merge_distance_mm` to the last kept point. The first and last points are
// always kept (when the last is too close to the previous kept point, that
// previous one is dropped instead, unless it is the first).
std::vector<std::size_t> ReducePoints(const Polyline& points, double merge_distance_mm);

// Douglas-Peucker simplification: keeps the fewest points such that every
// dropped point lies within `tolerance_mm` of the chord that replaces it.
// Collinear runs collapse to their two end points. Ends always kept.
std::vector<std::size_t> SimplifyPolyline(const Polyline& points, double tolerance_mm);

// Median of the segment lengths (mm); 0 for fewer than 2 points.
double MedianSegmentLength(const Polyline& points);

// Distance from p to the segment [a, b] (a == b allowed).
double PointSegmentDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                            const Eigen::Vector3d& b);

// The points at the given indices.
Polyline Gather(const Polyline& points, const std::vector<std::size_t>& indices);

}  // namespace tpfit
