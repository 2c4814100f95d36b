#pragma once
// The G2 blending of one soft break (paper section 3.4, READING_NOTES point 8):
//  1) trim parameters t1 on the left spline BS_{i-1} and t2 on the right
//     spline BS_i: P_{i-1} / P_{i+1} are the data points next to the joint
//     P_i; the reference point P_r1 is the inflexion of BS_{i-1} between
//     P_{i-1} and P_i closest to P_i, else P_{i-1} (same on the right);
//     P_t1 is the arc-length midpoint of P_r1 and P_i; then both sides are
//     set to the same arc length d from P_i, the shorter of the two;
//  2) the blending cubic from P_t1 to P_t2 (solvers/blend_spline_solver.h);
//  3) tolerance check with the independent distance of
//     geometry/point_curve_distance.h: the original points the blend spans
//     lie within the tolerance of the blend; the whole blend lies within
//     the tolerance of the input polyline of both subsections (a proven
//     bound, geometry/curve_polyline_bound.h); the nearest kept point on each side
//     lies within the tolerance of its trimmed neighbour (trimming leaves
//     the rest unchanged); and the curvature condition
//     converged. On failure d is multiplied by shrink_factor and steps 2-3
//     repeat, at most max_attempts times.
// A failed blend (usable = false) leaves the caller the fallback of keeping
// the G0 joint and treating P_i as a hard break point.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "geometry/bspline_curve.h"
#include "solvers/blend_g2_defects.h"
#include "solvers/blend_options.h"

namespace tpfit {

struct BlendJointInput {
  BSplineCurve left;   // BS_{i-1}, ends at P_i
  BSplineCurve right;  // BS_i, starts at P_i
  // Original (reduced) data points of the two subsections near the joint,
  // ordered along the path. left_points.back() and right_points.front() are
  // the joint P_i; each list needs at least 2 points.
  std::vector<Eigen::Vector3d> left_points;
  std::vector<Eigen::Vector3d> right_points;
  double tolerance_mm = 0.01;
};

struct BlendResult {
  bool usable = false;
  std::string message;  // why not usable (then: keep the G0 joint as an HBP)
  double t1 = 0.0;      // parameter of P_t1 on the left spline
  double t2 = 0.0;      // parameter of P_t2 on the right spline
  double half_length_mm = 0.0;  // arc length d from P_i to P_t1 and to P_t2
  BSplineCurve blend;           // P_t1 -> P_t2, u in [0, 1]
  BSplineCurve left_trimmed;    // left on [start, t1]
  BSplineCurve right_trimmed;   // right on [t2, end]
  G2Defect start_defect;        // left_trimmed end vs blend start
  G2Defect end_defect;          // blend end vs right_trimmed start
  double max_point_distance_mm = 0.0;  // spanned points to the blend
  double max_band_distance_mm = 0.0;   // blend to the input polyline (proven upper bound)
  int attempts = 0;          // tolerance checks made (1 = first blend kept)
  int band_rejections = 0;   // attempts whose blend left the band (direction b)
  int outer_iterations = 0;  // of the last attempt
  int inner_iterations = 0;  // Ceres iterations, all attempts
  double constraint_violation = 0.0;  // relative curvature difference, last attempt
  double seconds = 0.0;               // wall time of BlendJoint
};

// `options` must be valid (CHECKed). Never throws: geometric failure comes
// back as usable = false with a message.
BlendResult BlendJoint(const BlendOptions& options, const BlendJointInput& input);

}  // namespace tpfit
