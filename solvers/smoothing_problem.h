#pragma once
// The point-smoothing problem of paper eq. (3) for one subsection, shared by
// the three solvers: original points P_0..P_n (mm), x_0 = P_0 and x_n = P_n
// fixed (subsections must join), objective
//   f(X) = w_s sum_{i<n} |x_{i+1} - x_i|^2 + w_p sum_i |x_i - P_i|^2   (mm^2)
// with (w_s, w_p) from SmoothingOptions::StretchWeight/ShapeWeight, and the
// constraint g(X) = sum_i |x_i - P_m|^2 - C = 0 where P_m and C come from
// the ORIGINAL points (so the original points are feasible). The fixed ends
// count in the sum as constants.

#include <Eigen/Core>
#include <vector>

#include "solvers/smoothing_options.h"

namespace tpfit {

using SmoothingPoints = std::vector<Eigen::Vector3d>;

// P_m = mean of the points.
Eigen::Vector3d Centroid(const SmoothingPoints& points);
// sum_i |x_i - centroid|^2 (mm^2).
double SpreadAbout(const SmoothingPoints& points, const Eigen::Vector3d& centroid);
// f(X) above.
double SmoothingObjective(const SmoothingPoints& x, const SmoothingPoints& original,
                          double stretch_weight, double shape_weight);
// |g(X)| / C for the constraint built from `original` (0 when C == 0).
double RelativeSpreadViolation(const SmoothingPoints& x, const SmoothingPoints& original);

// The three solvers; each CHECK-fails on invalid options. Inputs with fewer
// than 3 points are returned unchanged (nothing is free).
SmoothingResult SmoothPointsExact(const SmoothingPoints& original, const SmoothingOptions& options);
SmoothingResult SmoothPointsPenalty(const SmoothingPoints& original,
                                    const SmoothingOptions& options);
SmoothingResult SmoothPointsAugmentedLagrangian(const SmoothingPoints& original,
                                                const SmoothingOptions& options);
// Dispatches on options.method (and returns the input when !options.enabled).
SmoothingResult SmoothPoints(const SmoothingPoints& original, const SmoothingOptions& options);

}  // namespace tpfit
