#pragma once
// Step 2 of the blending (paper section 3.4): the blending cubic B-spline
// from P_t1 to P_t2 that matches each neighbour's position, unit tangent and
// curvature vector k N at its ends (true G2, READING_NOTES point 8), fitted
// to the joint P_i and the original points it spans, with a bend fairing
// term. A tiny Ceres problem (n = num_spans + 3 control points, DENSE_NORMAL_CHOLESKY):
//  * position: end control points are blocks held constant;
//  * tangent line: Q_1 = Q_0 + a T_s, Q_{n-2} = Q_{n-1} - b T_e with scalar
//    blocks a, b bounded below (problems/blend_control_layout.h);
//  * curvature vector: the nonlinear condition, by a quadratic penalty of
//    growing weight or an augmented Lagrangian outer loop
//    (BlendOptions::constraint_method; problems/blend_curvature_residual.h).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "geometry/bspline_curve.h"
#include "solvers/blend_g2_defects.h"
#include "solvers/blend_options.h"

namespace tpfit {

struct BlendSplineInput {
  CurveState start;  // the left neighbour at P_t1
  CurveState end;    // the right neighbour at P_t2
  // Original points the blend spans, ordered from P_t1 to P_t2 (may be empty).
  std::vector<Eigen::Vector3d> points;
  int joint_index = -1;       // index of P_i in points (joint_weight), -1: none
  double tolerance_mm = 0.01; // scales the data and bend terms
};

struct BlendSplineSolution {
  BSplineCurve curve;  // on u in [0, 1], clamped uniform knots
  // Max over both ends of the relative curvature-vector difference after the
  // last outer iteration, and after each one (violation_history[k]).
  double violation = 0.0;
  std::vector<double> violation_history;
  bool converged = false;  // violation <= curvature_relative_tolerance
  int outer_iterations = 0;
  int inner_iterations = 0;  // Ceres iterations summed over outer iterations
  std::string message;
};

// `options` must be valid (CHECKed); the chord |P_t2 - P_t1| must be > 0 and
// the tangents unit vectors.
BlendSplineSolution SolveBlendSpline(const BlendOptions& options, const BlendSplineInput& input);

}  // namespace tpfit
