#include "solvers/ceres_curve_fitter.h"

#include <glog/logging.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "geometry/bspline_kernel.h"
#include "geometry/chord_sagitta.h"
#include "geometry/cubic_degree.h"
#include "solvers/energy_weight_scaling.h"
#include "solvers/foot_point_parameters.h"
#include "solvers/knot_vector.h"

namespace tpfit {
namespace {

std::vector<double> GlobalKnots(KnotStrategy strategy, const std::vector<double>& parameters,
                                int num_control_points) {
  return strategy == KnotStrategy::kAveraging ? AveragingCubicKnots(parameters, num_control_points)
                                              : UniformCubicKnots(num_control_points);
}

// New knot values for the spans holding points whose residual exceeds the
// tolerance, and for the end spans whose imposed tangent came out reversed:
// a coarse cubic through a turning end cannot hold that tangent, a finer one
// near that end can.
std::vector<double> RefinedKnotValues(const CeresCurveFitterOptions& options,
                                      const std::vector<double>& knots,
                                      const ControlPointFitOutput& fit, double tolerance_mm) {
  std::vector<int> spans;
  std::vector<double> worst_u;
  std::vector<double> worst_r;
  for (std::size_t i = 0; i < fit.residuals_mm.size(); ++i) {
    if (fit.residuals_mm[i] <= tolerance_mm) continue;
    const int s = FindSpan(knots, kCubicDegree, fit.parameters[i]);
    const auto it = std::find(spans.begin(), spans.end(), s);
    if (it == spans.end()) {
      spans.push_back(s);
      worst_u.push_back(fit.parameters[i]);
      worst_r.push_back(fit.residuals_mm[i]);
    } else {
      const std::size_t k = it - spans.begin();
      if (fit.residuals_mm[i] > worst_r[k]) {
        worst_u[k] = fit.parameters[i];
        worst_r[k] = fit.residuals_mm[i];
      }
    }
  }
  std::vector<double> values = SpanMidpoints(knots, spans);
  if (options.insertion == KnotInsertion::kWorstPoint) {
    for (std::size_t k = 0; k < spans.size(); ++k) {
      const double lo = knots[spans[k]];
      const double hi = knots[spans[k] + 1];
      const double margin = options.min_insertion_span_fraction * (hi - lo);
      if (worst_u[k] > lo + margin && worst_u[k] < hi - margin) values[k] = worst_u[k];
    }
  }
  const int first_span = kCubicDegree;
  const int last_span = static_cast<int>(knots.size()) - kCubicDegree - 2;
  for (const auto& [reversed, span] : {std::pair{fit.start_tangent_reversed, first_span},
                                       std::pair{fit.end_tangent_reversed, last_span}}) {
    if (reversed && std::find(spans.begin(), spans.end(), span) == spans.end()) {
      values.push_back(0.5 * (knots[span] + knots[span + 1]));
    }
  }
  std::sort(values.begin(), values.end());
  return values;
}

// Why a refinement ended without a usable fit: the last fit was either out
// of tolerance or, within it, had an imposed end tangent come out reversed.
std::string Describe(const char* what, int rounds, int control_points, double max_mm,
                     double tolerance_mm, bool tangent_reversed) {
  std::ostringstream s;
  s << what << " after " << rounds << " rounds with " << control_points << " control points: ";
  if (tangent_reversed && max_mm <= tolerance_mm) {
    s << "within tolerance (max deviation " << max_mm << " mm) but an imposed end tangent "
      << "reversed";
  } else {
    s << "max deviation " << max_mm << " mm > tolerance " << tolerance_mm << " mm";
  }
  return s.str();
}

// The chordal tolerance the request's points were cut at: the 95th
// percentile of their vertex sagittas (0 without smooth vertices). Vertices
// that do not turn are skipped: the band fit's samples along long segments
// are among the points.
double ChordalToleranceOf(const std::vector<Eigen::Vector3d>& points) {
  ChordSagittaOptions vertices;
  vertices.min_turn_angle_rad = 1e-6;
  std::vector<double> sagittas;
  AppendVertexSagittas(points, vertices, &sagittas);
  return PercentileInPlace(&sagittas, 0.95);
}

}  // namespace

bool CeresCurveFitterOptions::IsValid(std::string* why) const {
  auto fail = [why](const std::string& w) {
    if (why != nullptr) *why = w;
    return false;
  };
  std::string fit_why;
  if (!fit.IsValid(&fit_why)) return fail("fit." + fit_why);
  if (initial_control_points < kCubicDegree + 1) return fail("initial_control_points < 4");
  if (max_control_points < initial_control_points) {
    return fail("max_control_points < initial_control_points");
  }
  if (max_rounds < 1) return fail("max_rounds < 1");
  if (given_knots_foot_point_rounds < 0) return fail("given_knots_foot_point_rounds < 0");
  if (!(alternating_below_chordal_ratio >= 0.0)) {
    return fail("alternating_below_chordal_ratio must be >= 0");
  }
  if (!(initial_control_points_per_point >= 0.0 && initial_control_points_per_point <= 1.0)) {
    return fail("initial_control_points_per_point must be in [0, 1]");
  }
  if (!(growth_factor > 1.0)) return fail("growth_factor must be > 1");
  if (!(min_insertion_span_fraction >= 0.0 && min_insertion_span_fraction < 0.5)) {
    return fail("min_insertion_span_fraction must be in [0, 0.5)");
  }
  return true;
}

FitResult CeresCurveFitter::Fit(const FitRequest& request) const {
  const auto start = std::chrono::steady_clock::now();
  FitResult result;
  auto finish = [&](FitResult r) {
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
  };
  std::string why;
  if (!options_.IsValid(&why)) {
    result.message = "invalid options: " + why;
    return finish(result);
  }
  if (!(request.tolerance_mm > 0.0)) {
    result.message = "tolerance_mm must be > 0";
    return finish(result);
  }
  ControlPointFitInput input;
  input.points = request.points;
  input.fix_start_point = request.fix_start_point;
  input.fix_end_point = request.fix_end_point;
  input.start_tangent = request.start_tangent;
  input.end_tangent = request.end_tangent;
  if (!TryChordLengthParameters(input.points, &input.parameters)) {
    result.message = "degenerate input: fewer than 2 points or zero chord length";
    return finish(result);
  }
  const std::vector<double> chord_parameters = input.parameters;
  int num_cp = options_.initial_control_points;
  if (options_.initial_control_points_per_point > 0.0) {
    const int wanted = static_cast<int>(
        std::ceil(options_.initial_control_points_per_point * input.points.size()));
    num_cp = std::max(num_cp, wanted);
    if (request.max_control_points > 0) num_cp = std::min(num_cp, request.max_control_points);
    num_cp = std::max(num_cp, kCubicDegree + 1);
  }
  input.knots = GlobalKnots(options_.knot_strategy, chord_parameters, num_cp);
  ControlPointFitOptions fit_options = options_.fit;
  if (options_.scale_energy_weights) {
    double length = 0.0;
    for (std::size_t i = 1; i < input.points.size(); ++i) {
      length += (input.points[i] - input.points[i - 1]).norm();
    }
    fit_options = WithScaledEnergyWeights(options_.fit, request.tolerance_mm, length,
                                          options_.weight_scaling, input.points.size());
  }
  if (options_.stop_rounds_at_tolerance) fit_options.target_residual_mm = request.tolerance_mm;
  if (fit_options.foot_point_mode == FootPointMode::kTangentDistance &&
      options_.alternating_below_chordal_ratio > 0.0 &&
      request.tolerance_mm <
          options_.alternating_below_chordal_ratio * ChordalToleranceOf(input.points)) {
    fit_options.foot_point_mode = FootPointMode::kAlternating;
    if (!options_.fair_guarded_refits) {
      fit_options.stretch_weight = 0.0;
      fit_options.bend_weight = 0.0;
      fit_options.torsion_weight = 0.0;
    }
  }
  if (!request.knots.empty()) {
    // The caller's knot vector, once (knot removal tries these).
    input.knots = request.knots;
    if (request.parameters.size() == input.points.size()) input.parameters = request.parameters;
    input.point_weights = request.point_weights;
    if (options_.given_knots_foot_point_rounds > 0) {
      fit_options.foot_point_rounds = options_.given_knots_foot_point_rounds;
      fit_options.min_round_improvement = 0.0;
    }
    const ControlPointFitOutput fit = FitControlPoints(fit_options, input);
    result.iterations = 1;
    result.curve = fit.curve;
    result.parameters = fit.parameters;
    result.reported_max_error_mm = fit.max_residual_mm;
    result.usable = fit.usable;
    result.message = fit.message;
    return finish(result);
  }
  for (int round = 1;; ++round) {
    ControlPointFitOutput fit = FitControlPoints(fit_options, input);
    result.iterations = round;
    result.curve = fit.curve;
    result.parameters = fit.parameters;
    result.reported_max_error_mm = fit.max_residual_mm;
    const bool reversed = fit.start_tangent_reversed || fit.end_tangent_reversed;
    if (!fit.usable && !(reversed && options_.knot_strategy == KnotStrategy::kAdaptive &&
                         round < options_.max_rounds)) {
      result.message = fit.message;
      return finish(result);
    }
    num_cp = fit.curve.NumControlPoints();
    if (fit.usable && fit.max_residual_mm <= request.tolerance_mm) {
      result.usable = true;
      return finish(result);
    }
    if (round >= options_.max_rounds) {
      result.message = Describe("max_rounds cap hit", round, num_cp, fit.max_residual_mm,
                                request.tolerance_mm, reversed);
      return finish(result);
    }
    std::vector<double> next;
    if (options_.knot_strategy == KnotStrategy::kAdaptive) {
      next = InsertKnotValues(input.knots,
                              RefinedKnotValues(options_, input.knots, fit, request.tolerance_mm));
    } else {
      const int grown = std::max(num_cp + 1, static_cast<int>(std::ceil(num_cp * options_.growth_factor)));
      next = GlobalKnots(options_.knot_strategy, chord_parameters, grown);
    }
    const int next_cp = static_cast<int>(next.size()) - kCubicDegree - 1;
    const int cap = request.max_control_points > 0
                        ? std::min(request.max_control_points, options_.max_control_points)
                        : options_.max_control_points;
    if (next_cp > cap || next_cp <= num_cp) {
      result.message = Describe(next_cp <= num_cp ? "no knot could be inserted"
                                                  : "max_control_points cap hit",
                                round, num_cp, fit.max_residual_mm, request.tolerance_mm, reversed);
      return finish(result);
    }
    input.knots = std::move(next);
    // Warm start: the re-projected u_i, unless they fold over (ordered data
    // must keep ordered parameters: a point projected back onto an earlier
    // part of a coarse curve never recovers); else chord length again.
    const bool ordered = std::is_sorted(fit.parameters.begin(), fit.parameters.end());
    input.parameters =
        options_.warm_start_parameters && ordered ? fit.parameters : chord_parameters;
  }
}

}  // namespace tpfit
