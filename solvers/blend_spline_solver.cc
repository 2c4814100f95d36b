#include "solvers/blend_spline_solver.h"

#include <ceres/ceres.h>
#include <glog/logging.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>

#include "geometry/cubic_degree.h"
#include "geometry/gauss_legendre.h"
#include "problems/blend_control_layout.h"
#include "problems/blend_curvature_residual.h"
#include "problems/blend_linear_residual.h"

namespace tpfit {
namespace {

constexpr double kUnitLengthTolerance = 1e-9;

// Gauss-Legendre points per span for the quartic |C''|^2 (exact).
constexpr int kBendPoints = 3;

// Start values: control points sampled at the Greville abscissae from the
// cubic Hermite curve with end tangents of length |chord| (a smooth guess on
// the tangent lines, so a and b start feasible).
BlendBlocks InitialBlocks(const BlendSplineInput& in, const std::vector<double>& knots, int n,
                          double chord_mm, double min_length_mm) {
  const Eigen::Vector3d m0 = chord_mm * in.start.unit_tangent;
  const Eigen::Vector3d m1 = chord_mm * in.end.unit_tangent;
  auto hermite = [&](double t) -> Eigen::Vector3d {
    const double t2 = t * t, t3 = t2 * t;
    return (2 * t3 - 3 * t2 + 1) * in.start.point_mm + (t3 - 2 * t2 + t) * m0 +
           (-2 * t3 + 3 * t2) * in.end.point_mm + (t3 - t2) * m1;
  };
  BlendBlocks b;
  b.start = in.start.point_mm;
  b.end = in.end.point_mm;
  const EndCurvatureCoefficients cs = StartCurvatureCoefficients(knots);
  const EndCurvatureCoefficients ce = EndCurvatureCoefficientsOf(knots);
  b.start_length_mm = std::max(chord_mm / cs.alpha, min_length_mm);
  b.end_length_mm = std::max(chord_mm / ce.alpha, min_length_mm);
  for (int j = 2; j <= n - 3; ++j) {
    const double greville = (knots[j + 1] + knots[j + 2] + knots[j + 3]) / 3.0;
    b.interior.push_back(hermite(greville));
  }
  return b;
}

// Chord-length parameters of the data points on the polyline S, points, E.
std::vector<double> DataParameters(const BlendSplineInput& in) {
  std::vector<double> s(in.points.size());
  Eigen::Vector3d previous = in.start.point_mm;
  double total = 0.0;
  for (size_t i = 0; i < in.points.size(); ++i) {
    total += (in.points[i] - previous).norm();
    s[i] = total;
    previous = in.points[i];
  }
  total += (in.end.point_mm - previous).norm();
  for (double& v : s) v = std::clamp(v / total, 0.0, 1.0);
  return s;
}

}  // namespace

BlendSplineSolution SolveBlendSpline(const BlendOptions& options, const BlendSplineInput& in) {
  std::string why;
  DCHECK(options.IsValid(&why)) << why;  // validated at the boundary
  CHECK_NEAR(in.start.unit_tangent.norm(), 1.0, kUnitLengthTolerance);
  CHECK_NEAR(in.end.unit_tangent.norm(), 1.0, kUnitLengthTolerance);
  const double chord_mm = (in.end.point_mm - in.start.point_mm).norm();
  CHECK_GT(chord_mm, 0.0) << "blend ends coincide";
  CHECK_GT(in.tolerance_mm, 0.0);

  const int n = options.num_spans + kCubicDegree;
  const std::vector<double> knots = ClampedUniformKnots(n, kCubicDegree);
  const BlendControlLayout layout(n, in.start.unit_tangent, in.end.unit_tangent);
  const double min_length_mm = options.min_tangent_length_fraction * chord_mm;
  BlendBlocks blocks = InitialBlocks(in, knots, n, chord_mm, min_length_mm);

  std::vector<double*> block(layout.NumBlocks());
  block[BlendControlLayout::StartBlock()] = blocks.start.data();
  block[BlendControlLayout::StartLengthBlock()] = &blocks.start_length_mm;
  for (int k = 0; k < layout.NumInterior(); ++k) {
    block[layout.InteriorBlock(k)] = blocks.interior[k].data();
  }
  block[layout.EndLengthBlock()] = &blocks.end_length_mm;
  block[layout.EndBlock()] = blocks.end.data();

  ceres::Problem problem;
  for (int b = 0; b < layout.NumBlocks(); ++b) {
    problem.AddParameterBlock(block[b], layout.BlockSize(b));
  }
  // Position condition: the end points are the neighbours' points, exactly.
  problem.SetParameterBlockConstant(block[BlendControlLayout::StartBlock()]);
  problem.SetParameterBlockConstant(block[layout.EndBlock()]);
  // Tangent condition: a, b > 0 keeps the tangent direction (not reversed)
  // and |C'| away from zero.
  problem.SetParameterLowerBound(block[BlendControlLayout::StartLengthBlock()], 0, min_length_mm);
  problem.SetParameterLowerBound(block[layout.EndLengthBlock()], 0, min_length_mm);

  auto add_linear = [&](BlendLinearResidual* cost) {
    std::vector<double*> blocks_used;
    for (int b : cost->Blocks()) blocks_used.push_back(block[b]);
    problem.AddResidualBlock(cost, nullptr, blocks_used);
  };
  const std::vector<double> u = DataParameters(in);
  for (size_t i = 0; i < in.points.size(); ++i) {
    const double w = static_cast<int>(i) == in.joint_index ? options.joint_weight
                                                            : options.data_weight;
    if (w == 0.0) continue;
    add_linear(BlendLinearResidual::Create(layout, knots, u[i], 0, in.points[i],
                                           std::sqrt(w) / in.tolerance_mm));
  }
  if (options.bend_weight > 0.0) {
    const GaussLegendreRule& rule = GaussLegendreUnit(kBendPoints);
    for (int span = kCubicDegree; span < n; ++span) {
      const double h = knots[span + 1] - knots[span];
      for (int g = 0; g < kBendPoints; ++g) {
        const double scale = std::sqrt(options.bend_weight * rule.weights[g] * h) / in.tolerance_mm;
        add_linear(BlendLinearResidual::Create(layout, knots, knots[span] + h * rule.nodes[g], 2,
                                               Eigen::Vector3d::Zero(), scale));
      }
    }
  }

  // The curvature conditions; their targets and weights move between solves.
  BlendCurvatureCondition start_condition, end_condition;
  problem.AddResidualBlock(
      EndCurvatureResidual::Create(StartCurvatureCoefficients(knots), in.start.unit_tangent,
                                   &start_condition, chord_mm),
      nullptr, block[BlendControlLayout::StartBlock()],
      block[BlendControlLayout::StartLengthBlock()], block[layout.InteriorBlock(0)]);
  problem.AddResidualBlock(
      EndCurvatureResidual::Create(EndCurvatureCoefficientsOf(knots), -in.end.unit_tangent,
                                   &end_condition, chord_mm),
      nullptr, block[layout.EndBlock()], block[layout.EndLengthBlock()],
      block[layout.InteriorBlock(layout.NumInterior() - 1)]);

  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::DENSE_NORMAL_CHOLESKY;
  solver.max_num_iterations = options.max_inner_iterations;
  solver.logging_type = ceres::SILENT;
  solver.num_threads = 1;
  solver.function_tolerance = 1e-14;
  solver.gradient_tolerance = 1e-14;
  solver.parameter_tolerance = 1e-14;

  BlendSplineSolution out;
  out.curve.degree = kCubicDegree;
  out.curve.knots = knots;
  const bool al = options.constraint_method == BlendConstraintMethod::kAugmentedLagrangian;
  // Multipliers of c = L (kN - K), dimensionless; end states of the last solve.
  Eigen::Vector3d lambda_start = Eigen::Vector3d::Zero(), lambda_end = Eigen::Vector3d::Zero();
  CurveState s, e;
  const OuterLoopResult loop = RunPenaltyOuterLoop(
      al, options.schedule,
      [&](double weight) {
        const double shift = al ? 1.0 / (weight * chord_mm) : 0.0;
        start_condition.sqrt_weight = end_condition.sqrt_weight = std::sqrt(weight);
        start_condition.target_per_mm = in.start.curvature_per_mm - shift * lambda_start;
        end_condition.target_per_mm = in.end.curvature_per_mm - shift * lambda_end;
        ceres::Solver::Summary summary;
        ceres::Solve(solver, &problem, &summary);
        VLOG(2) << summary.FullReport();
        out.inner_iterations += static_cast<int>(summary.iterations.size());
        out.curve.control_points = layout.ControlPoints(blocks);
        s = CurveStateAt(out.curve, 0.0);
        e = CurveStateAt(out.curve, 1.0);
        const double floor = options.curvature_floor_per_mm;
        out.violation = std::max(
            RelativeCurvatureDifference(s.curvature_per_mm, in.start.curvature_per_mm, floor),
            RelativeCurvatureDifference(e.curvature_per_mm, in.end.curvature_per_mm, floor));
        out.violation_history.push_back(out.violation);
        return OuterStep{out.violation, out.violation <= options.curvature_relative_tolerance};
      },
      [&](double weight) {
        lambda_start += weight * chord_mm * (s.curvature_per_mm - in.start.curvature_per_mm);
        lambda_end += weight * chord_mm * (e.curvature_per_mm - in.end.curvature_per_mm);
      });
  out.outer_iterations = loop.iterations;
  out.converged = loop.converged;
  std::ostringstream msg;
  msg << BlendConstraintMethodName(options.constraint_method) << ": " << out.outer_iterations
      << " outer iterations, curvature violation " << out.violation
      << (out.converged ? "" : " (outer iteration cap hit)");
  out.message = msg.str();
  return out;
}

}  // namespace tpfit
