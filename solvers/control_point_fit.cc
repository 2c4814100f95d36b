#include "solvers/control_point_fit.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "geometry/bspline_kernel.h"
#include "glog/logging.h"
#include "problems/bend_energy_residual.h"
#include "problems/data_residual.h"
#include "problems/end_tangent_manifold.h"
#include "problems/stretch_energy_residual.h"
#include "problems/torsion_energy_residual.h"
#include "solvers/knot_vector.h"

namespace tpfit {
namespace {

// Tangents must be unit vectors to this accuracy.
constexpr double kUnitTangentTolerance = 1e-6;

// The problem state shared by every solve of one FitControlPoints call.
struct FitState {
  const ControlPointFitOptions* options = nullptr;
  const ControlPointFitInput* input = nullptr;
  std::vector<double> knots;
  std::vector<double> control_points;  // 3 per control point, mm
  std::vector<double> parameters;      // u_i
  // Unit tangents of the previous curve at u_i (kTangentDistance, after the
  // first solve; empty before it, a zero vector where the curve stalls).
  std::vector<Eigen::Vector3d> tangents;
  int num_control_points = 0;
  int iterations = 0;
  ceres::Solver::Summary summary;

  double* Block(int j) { return control_points.data() + 3 * j; }
};

void AddEnergies(FitState* state, ceres::Problem* problem) {
  const ControlPointFitOptions& o = *state->options;
  const std::vector<double>& k = state->knots;
  for (int s = kCubicDegree; s < state->num_control_points; ++s) {
    if (!(k[s + 1] > k[s])) continue;
    double* b[kCubicOrder] = {state->Block(s - 3), state->Block(s - 2), state->Block(s - 1),
                              state->Block(s)};
    if (o.stretch_weight > 0.0) {
      problem->AddResidualBlock(CreateStretchEnergyResidual(k, s, o.stretch_weight), nullptr, b[0],
                                b[1], b[2], b[3]);
    }
    if (o.bend_weight > 0.0) {
      problem->AddResidualBlock(CreateBendEnergyResidual(k, s, o.bend_weight), nullptr, b[0], b[1],
                                b[2], b[3]);
    }
    if (o.torsion_weight > 0.0) {
      problem->AddResidualBlock(CreateTorsionProxyEnergyResidual(k, s, o.torsion_weight), nullptr,
                                b[0], b[1], b[2], b[3]);
    }
  }
}

// Boundary conditions: fixed end points are constant blocks (a clamped curve
// interpolates its end control points); an imposed tangent keeps P1 (or
// P_{n-2}) on the ray from the fixed end point through FixedDirectionManifold.
void AddEndConditions(FitState* state, ceres::Problem* problem) {
  const ControlPointFitInput& in = *state->input;
  const int n = state->num_control_points;
  if (in.fix_start_point) problem->SetParameterBlockConstant(state->Block(0));
  if (in.fix_end_point) problem->SetParameterBlockConstant(state->Block(n - 1));
  if (in.start_tangent) {
    problem->SetManifold(state->Block(1), new FixedDirectionManifold(*in.start_tangent));
  }
  if (in.end_tangent) {
    problem->SetManifold(state->Block(n - 2), new FixedDirectionManifold(-*in.end_tangent));
  }
}

void Solve(FitState* state, bool free_parameters) {
  const ControlPointFitOptions& o = *state->options;
  const ControlPointFitInput& in = *state->input;
  ceres::Problem::Options problem_options;
  problem_options.enable_fast_removal = false;
  ceres::Problem problem(problem_options);
  const double weight = 1.0 / static_cast<double>(in.points.size());
  const bool weighted = in.point_weights.size() == in.points.size();
  for (std::size_t i = 0; i < in.points.size(); ++i) {
    const double u = state->parameters[i];
    const double wi = weighted ? weight * in.point_weights[i] : weight;
    const int s = FindSpan(state->knots, kCubicDegree, u);
    double* b[kCubicOrder] = {state->Block(s - 3), state->Block(s - 2), state->Block(s - 1),
                              state->Block(s)};
    if (free_parameters) {
      double* ui = &state->parameters[i];
      problem.AddResidualBlock(FreeParameterDataResidual::Create(state->knots, s, in.points[i],
                                                                 wi),
                               nullptr, b[0], b[1], b[2], b[3], ui);
      problem.SetParameterLowerBound(ui, 0, state->knots[s]);
      problem.SetParameterUpperBound(ui, 0, state->knots[s + 1]);
    } else if (state->tangents.size() == in.points.size()) {
      problem.AddResidualBlock(FixedParameterDataResidual::CreateTangentDistance(
                                   state->knots, u, in.points[i], wi, state->tangents[i],
                                   o.tangential_weight),
                               nullptr, b[0], b[1], b[2], b[3]);
    } else {
      problem.AddResidualBlock(
          FixedParameterDataResidual::Create(state->knots, u, in.points[i], wi), nullptr, b[0],
          b[1], b[2], b[3]);
    }
  }
  AddEnergies(state, &problem);
  AddEndConditions(state, &problem);

  ceres::Solver::Options solver;
  solver.linear_solver_type = ResolveLinearSolver(o, state->num_control_points, free_parameters);
  solver.max_num_iterations =
      free_parameters ? o.free_parameter_max_iterations : o.fixed_parameter_max_iterations;
  if (!free_parameters) {
    solver.initial_trust_region_radius = 1e16;
    // With that radius the damping is negligible, and the column scaling it
    // would shape only costs time.
    solver.jacobi_scaling = false;
  }
  solver.function_tolerance =
      free_parameters ? o.free_parameter_function_tolerance : o.function_tolerance;
  solver.gradient_tolerance = o.gradient_tolerance;
  solver.parameter_tolerance = o.parameter_tolerance;
  solver.logging_type = ceres::SILENT;
  solver.num_threads = 1;
  ceres::Solve(solver, &problem, &state->summary);
  VLOG(1) << state->summary.FullReport();
  state->iterations += static_cast<int>(state->summary.iterations.size());
}

BSplineCurve CurrentCurve(const FitState& state) {
  BSplineCurve curve;
  curve.degree = kCubicDegree;
  curve.knots = state.knots;
  curve.control_points.resize(state.num_control_points);
  for (int j = 0; j < state.num_control_points; ++j) {
    curve.control_points[j] = Eigen::Map<const Eigen::Vector3d>(&state.control_points[3 * j]);
  }
  return curve;
}

// Initial control points: P0/P_{n-1} on the end data points (they stay there
// when fixed), a tangent handle of the length a constant-speed chord-length
// curve would have, everything else on the chord (the fixed-u problem is
// linear, so only the boundary values matter).
void InitialiseControlPoints(FitState* state) {
  const ControlPointFitInput& in = *state->input;
  const int n = state->num_control_points;
  const Eigen::Vector3d a = in.points.front();
  const Eigen::Vector3d b = in.points.back();
  double length = 0.0;
  for (std::size_t i = 1; i < in.points.size(); ++i) {
    length += (in.points[i] - in.points[i - 1]).norm();
  }
  state->control_points.assign(3 * n, 0.0);
  for (int j = 0; j < n; ++j) {
    const double t = static_cast<double>(j) / (n - 1);
    Eigen::Map<Eigen::Vector3d>(state->Block(j)) = (1.0 - t) * a + t * b;
  }
  const std::vector<double>& k = state->knots;
  if (in.start_tangent) {
    const double handle = length * (k[4] - k[1]) / 3.0;
    Eigen::Map<Eigen::Vector3d>(state->Block(1)) = a + handle * *in.start_tangent;
  }
  if (in.end_tangent) {
    const double handle = length * (k[n + 2] - k[n - 1]) / 3.0;
    Eigen::Map<Eigen::Vector3d>(state->Block(n - 2)) = b - handle * *in.end_tangent;
  }
}

double MaxOf(const std::vector<double>& values) {
  double worst = 0.0;
  for (double v : values) worst = std::max(worst, v);
  return worst;
}

std::string CheckInput(const ControlPointFitInput& in) {
  if (in.points.size() < 2) return "fewer than 2 points";
  if (in.parameters.size() != in.points.size()) return "parameters and points differ in count";
  BSplineCurve probe;
  probe.knots = in.knots;
  probe.control_points.assign(in.knots.size() >= 4 ? in.knots.size() - 4 : 0,
                              Eigen::Vector3d::Zero());
  std::string why;
  if (!probe.IsValid(&why)) return "knot vector: " + why;
  if (probe.StartParameter() != 0.0 || probe.EndParameter() != 1.0) return "knots not on [0, 1]";
  for (std::size_t i = 0; i < in.points.size(); ++i) {
    if (!in.points[i].allFinite()) return "non-finite point " + std::to_string(i);
    if (!(in.parameters[i] >= 0.0 && in.parameters[i] <= 1.0)) {
      return "parameter " + std::to_string(i) + " outside [0, 1]";
    }
  }
  if (in.start_tangent && !in.fix_start_point) return "start tangent needs a fixed start point";
  if (in.end_tangent && !in.fix_end_point) return "end tangent needs a fixed end point";
  for (const auto* t : {&in.start_tangent, &in.end_tangent}) {
    if (*t && std::abs((*t)->norm() - 1.0) > kUnitTangentTolerance) return "tangent not unit";
  }
  return "";
}

}  // namespace

ControlPointFitOutput FitControlPoints(const ControlPointFitOptions& options,
                                       const ControlPointFitInput& input) {
  ControlPointFitOutput out;
  std::string why;
  // Not only the boundary's options: callers pass derived ones (weights
  // scaled per request, a target residual), so this stays a runtime check.
  if (!options.IsValid(&why)) {
    out.message = "invalid options: " + why;
    return out;
  }
  FitState state;
  state.options = &options;
  state.input = &input;
  state.knots = input.double_interior_knots ? DoubleInteriorKnots(input.knots) : input.knots;
  ControlPointFitInput checked = input;
  checked.knots = state.knots;
  why = CheckInput(checked);
  if (!why.empty()) {
    out.message = "invalid input: " + why;
    return out;
  }
  state.num_control_points = static_cast<int>(state.knots.size()) - kCubicOrder;
  state.parameters = input.parameters;
  InitialiseControlPoints(&state);

  const bool free_mode = options.foot_point_mode == FootPointMode::kFreeParameters;
  const bool tangent_mode = options.foot_point_mode == FootPointMode::kTangentDistance;
  Solve(&state, /*free_parameters=*/false);
  if (options.foot_point_rounds > 0) {
    double previous_max = std::numeric_limits<double>::infinity();
    for (int round = 0;; ++round) {
      const BSplineCurve current = CurrentCurve(state);
      ReprojectParameters(current, input.points, options.projection, &state.parameters,
                          &out.residuals_mm);
      const double max_residual = MaxOf(out.residuals_mm);
      const bool on_target =
          options.target_residual_mm > 0.0 && max_residual <= options.target_residual_mm;
      const bool stalled = options.min_round_improvement > 0.0 &&
                           max_residual > (1.0 - options.min_round_improvement) * previous_max;
      if (round == options.foot_point_rounds || on_target || stalled) break;
      previous_max = max_residual;
      if (tangent_mode) {
        state.tangents.resize(input.points.size());
        Eigen::Vector3d d[2];
        for (std::size_t i = 0; i < input.points.size(); ++i) {
          current.EvaluateDerivatives(state.parameters[i], 1, d);
          const double speed = d[1].norm();
          state.tangents[i] = speed > 0.0 ? Eigen::Vector3d(d[1] / speed)
                                          : Eigen::Vector3d::Zero();
        }
      }
      Solve(&state, free_mode);
    }
  }
  out.curve = CurrentCurve(state);
  if (options.foot_point_rounds == 0) {
    out.residuals_mm.resize(input.points.size());
    for (std::size_t i = 0; i < input.points.size(); ++i) {
      out.residuals_mm[i] = (out.curve.Evaluate(state.parameters[i]) - input.points[i]).norm();
    }
  }
  out.last_summary = state.summary;
  out.solver_iterations = state.iterations;
  out.parameters = std::move(state.parameters);
  out.max_residual_mm = MaxOf(out.residuals_mm);

  if (!out.last_summary.IsSolutionUsable()) {
    out.message = "Ceres: " + out.last_summary.message;
    return out;
  }
  if (!out.curve.IsValid(&why)) {
    out.message = "fitted curve invalid: " + why;
    return out;
  }
  const int n = state.num_control_points;
  const auto& cp = out.curve.control_points;
  out.start_tangent_reversed =
      input.start_tangent && input.start_tangent->dot(cp[1] - cp[0]) <= options.min_tangent_handle_mm;
  out.end_tangent_reversed =
      input.end_tangent && input.end_tangent->dot(cp[n - 1] - cp[n - 2]) <= options.min_tangent_handle_mm;
  if (out.start_tangent_reversed || out.end_tangent_reversed) {
    out.message = std::string(out.start_tangent_reversed ? "start" : "end") +
                  " tangent reversed or degenerate (handle <= min_tangent_handle_mm)";
    return out;
  }
  out.usable = true;
  return out;
}

}  // namespace tpfit
