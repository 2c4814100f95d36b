#pragma once
// The lower-level Ceres fit: a cubic B-spline with a GIVEN knot vector and
// GIVEN start parameters u_i, control points as 3-D parameter blocks, data
// residuals (problems/data_residual.h) plus optional stretch / bend /
// jerk-torsion-proxy energies (problems/*_energy_residual.h), end points and
// end tangents as explicit boundary conditions. CeresCurveFitter builds its
// knot refinement on top of it; the pipeline calls it directly, e.g. for the
// C1 pre-fit "B-Spline0" (cubic with double interior knots).
//
// Weights: each data point carries weight 1/N, so the data cost is the mean
// squared deviation (mm^2); the energies are integrals over u in [0, 1]
// (chord-length), in mm^2 per unit weight.

#include <ceres/ceres.h>

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "geometry/bspline_curve.h"
#include "solvers/foot_point_parameters.h"

namespace tpfit {

enum class FootPointMode {
  // Fit with u fixed (linear least squares), re-project every u_i onto the
  // curve by Newton, repeat.
  kAlternating,
  // Fixed-u fit for a start, then every u_i is its own scalar parameter
  // block, bounded inside its span, solved jointly with the control points:
  // minimises the true point-to-curve distance.
  kFreeParameters,
  // As kAlternating, but each refit after the first measures a point's
  // deviation mostly across the curve: the residual's component along the
  // previous curve's tangent at the foot point counts only
  // tangential_weight (problems/data_residual.h). Still one linear solve a
  // round, and it gets near the foot-point optimum in a few rounds where the
  // point-distance refit creeps.
  kTangentDistance,
};

enum class LinearSolverChoice {
  // DENSE_NORMAL_CHOLESKY for at most auto_dense_max_control_points control
  // points with u fixed (half the time of DENSE_QR on the corpus'
  // subsections; the energy term keeps the normal equations well
  // conditioned); SPARSE_NORMAL_CHOLESKY (SuiteSparse) above that or
  // whenever the u_i are free (one extra block per point), DENSE_QR then if
  // SuiteSparse is missing.
  kAuto,
  kDenseQr,
  kDenseNormalCholesky,
  kSparseNormalCholesky,
};

struct ControlPointFitOptions {
  // Energy weights (dimensionless factors of integrals over u in [0, 1],
  // against the mean squared data deviation in mm^2). On u in [0, 1] the
  // bend integral of a path of length L and curvature kappa is about
  // L^4 kappa^2, so a weight w biases the fit by roughly w L^4 kappa^2
  // against tolerance^2: keep weights tiny for tolerance fitting. The default
  // bend weight only keeps spans without data well-posed.
  double stretch_weight = 0.0;  // * integral |C'|^2 du
  double bend_weight = 1e-12;   // * integral |C''|^2 du
  double torsion_weight = 0.0;  // * integral |C'''|^2 du (jerk/torsion proxy)

  FootPointMode foot_point_mode = FootPointMode::kAlternating;
  // kAlternating: re-projection + refit rounds after the first fixed-u fit
  // (0 = one fit at the given parameters, no re-projection).
  // kFreeParameters: rounds of (re-project, free-u solve) after the first
  // fixed-u fit; at least 1 is needed for free parameters to take effect.
  int foot_point_rounds = 3;
  // kTangentDistance: weight of the along-tangent residual component, in
  // [0, 1] (0: pure tangent distance, which can overshoot where the curve
  // is still far from the points; 1: kAlternating).
  double tangential_weight = 0.1;
  // Early ends of the rounds (both off at 0). The rounds stop once every
  // re-projected residual is at most target_residual_mm (a tolerance-driven
  // caller is done then), or when a round lowers the largest residual by
  // less than min_round_improvement of it (the alternation has stalled: it
  // converges linearly, and further rounds do not change a verdict).
  double target_residual_mm = 0.0;
  double min_round_improvement = 0.0;  // fraction in [0, 1)
  NewtonProjectionOptions projection;

  LinearSolverChoice linear_solver = LinearSolverChoice::kAuto;
  int auto_dense_max_control_points = 60;  // threshold of the kAuto rule (count)

  // A fixed-u problem is linear: with a huge initial trust region the first
  // Levenberg-Marquardt step is the Gauss-Newton solution, the second only
  // confirms convergence.
  int fixed_parameter_max_iterations = 1;  // Ceres iterations per fixed-u solve
  int free_parameter_max_iterations = 50;  // Ceres iterations per free-u solve
  double function_tolerance = 1e-14;       // relative cost change (Ceres), fixed-u solves
  // Relative cost change ending a free-u solve (Ceres): the nonlinear solve
  // creeps for many iterations below this without moving the curve visibly.
  double free_parameter_function_tolerance = 1e-8;
  double gradient_tolerance = 1e-16;       // (Ceres, relative)
  double parameter_tolerance = 1e-14;      // relative step (Ceres)
  // Smallest accepted |P1 - P0| along an imposed end tangent (mm); a handle
  // at or below it means the fit wanted the tangent reversed.
  double min_tangent_handle_mm = 1e-9;

  bool IsValid(std::string* why) const;
};

// The Ceres linear solver the options select for a problem of that shape.
ceres::LinearSolverType ResolveLinearSolver(const ControlPointFitOptions& options,
                                            int num_control_points, bool free_parameters);

struct ControlPointFitInput {
  std::vector<Eigen::Vector3d> points;  // mm, at least 2
  std::vector<double> parameters;       // u_i in [0, 1], one per point
  std::vector<double> knots;            // clamped cubic on [0, 1], >= 4 control points
  // Relative weights of the points' data terms (> 0; empty: all 1).
  std::vector<double> point_weights;
  // Replace every interior knot by a double knot first (C1 pre-fit).
  bool double_interior_knots = false;
  bool fix_start_point = true;  // P0 = points.front(), constant
  bool fix_end_point = true;    // P_{n-1} = points.back(), constant
  // Unit tangents imposed at the ends (need the matching end fixed).
  std::optional<Eigen::Vector3d> start_tangent;
  std::optional<Eigen::Vector3d> end_tangent;
};

struct ControlPointFitOutput {
  bool usable = false;
  std::string message;  // why not usable
  // Unusable only because an imposed end tangent came out reversed or
  // degenerate (the solve itself succeeded; more knots near that end can
  // cure it).
  bool start_tangent_reversed = false;
  bool end_tangent_reversed = false;
  BSplineCurve curve;
  std::vector<double> parameters;    // final u_i (re-projected unless no rounds)
  std::vector<double> residuals_mm;  // |C(u_i) - x_i| at the final u_i
  double max_residual_mm = -1.0;
  int solver_iterations = 0;  // summed over all Ceres solves
  ceres::Solver::Summary last_summary;
};

ControlPointFitOutput FitControlPoints(const ControlPointFitOptions& options,
                                       const ControlPointFitInput& input);

}  // namespace tpfit
