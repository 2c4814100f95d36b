#include "pipeline/fit_pipeline_options.h"

#include <algorithm>
#include <cmath>

#include "pipeline/fitter_factory.h"

namespace tpfit {

ControlPointFitOptions DefaultPipelineFitOptions() {
  ControlPointFitOptions o;
  o.stretch_weight = 0.0;
  o.bend_weight = 0.1;
  o.torsion_weight = 0.0;
  // Alternation converges linearly; a round that lowers the worst residual
  // by under 5 % rarely changes a knot decision (mb31 at 0.01 mm: +0.3 %
  // control points, a fifth less fit time).
  o.min_round_improvement = 0.05;
  return o;
}

CeresCurveFitterOptions DefaultC2FitOptions() {
  CeresCurveFitterOptions o;
  o.fit = DefaultPipelineFitOptions();
  o.scale_energy_weights = true;
  // Knots go where points are out of tolerance, one per offending span.
  o.insertion = KnotInsertion::kWorstPoint;
  return o;
}

CeresCurveFitterOptions DefaultSpanC2FitOptions() {
  CeresCurveFitterOptions o = DefaultC2FitOptions();
  // Tangent-distance refits let the points slide along the curve, which
  // frees knots; without fairing they also let the curve turn inside a wide
  // band where the input runs straight. A bend energy scaled per point,
  // (h/L)^2 tolerance^2 / L^2, means the same on a 5 mm span and on a
  // 500 mm one; scaled tolerance^2 / L^2 alone it grows with L^2 and costs
  // a long span knots (bend 1e-3 so scaled: the 1,973-point butterfly 694
  // control points at 0.01 mm). Spans the guard below keeps on point
  // distance are fitted unfaired (fair_guarded_refits = false; that
  // butterfly 383 against 535 faired). Measured against alternating refits
  // without fairing (results/quality, sinumerik, control points) at 2 eps:
  // insole 5,642 -> 4,849, cameo 15,987 -> 14,195, tiger 30,669 -> 27,621,
  // mb31 32,480 -> 30,087, flower 6,678 -> 6,309 (C2 773 -> 806, input 826;
  // tangent refits without the bend energy: 973); at 0.01 mm the butterflies
  // 419 -> 383 and 504 -> 399.
  o.weight_scaling = EnergyWeightScaling::kPerPoint;
  o.fit.bend_weight = 2.0;
  o.fit.foot_point_mode = FootPointMode::kTangentDistance;
  o.fit.tangential_weight = 0.5;
  o.max_control_points = 100000;
  o.max_rounds = 60;
  // A whole span starts with a few knots (a 4-point start on a long span is
  // so far off that its re-projected parameters fold over) and keeps the
  // re-projected parameters between knot vectors while they stay ordered.
  o.initial_control_points_per_point = 0.03;
  // Knot removal and re-placement judge a knot vector by one fit on it:
  // with the stall stop its parameters end half converged and vectors that
  // hold the band are rejected. Measured at 2 eps (sinumerik): moves per
  // block flower 2.49 -> 2.60, cameo 2.22 -> 2.26, lhchips 2.89 -> 2.93.
  o.given_knots_foot_point_rounds = 8;
  // Tangent refits below 2x a span's own chordal tolerance cost time and
  // knots: mb31's first 25,000 lines at 0.001 mm, 4,832 control points in
  // 91 s unguarded, 4,414 in 53 s guarded (alternating: 4,386 in 47 s).
  o.alternating_below_chordal_ratio = 2.0;
  return o;
}

const char* FitMethodName(FitMethod m) {
  switch (m) {
    case FitMethod::kPaper:
      return "paper";
    case FitMethod::kSpan:
      return "span";
  }
  return "?";
}

const char* SpanEndTangentName(SpanEndTangent t) {
  switch (t) {
    case SpanEndTangent::kLeastSquares:
      return "least_squares";
    case SpanEndTangent::kCornerLegs:
      return "legs";
    case SpanEndTangent::kLegsWhereSharper:
      return "legs_where_sharper";
  }
  return "?";
}

bool ParseFitMethod(const std::string& name, FitMethod* out) {
  for (FitMethod m : {FitMethod::kPaper, FitMethod::kSpan}) {
    if (name == FitMethodName(m)) {
      *out = m;
      return true;
    }
  }
  return false;
}

bool SpanMethodOptions::IsValid(std::string* why) const {
  if (max_splits < 0 || max_splits > 30 || max_splits_inside_band < 0 ||
      max_splits_inside_band > 30 || min_split_points < 2 ||
      !(max_curvature_ratio > 0.0)) {
    if (why != nullptr) *why = "span.max_splits and span.max_splits_inside_band must be in [0, 30], "
                                     "span.min_split_points >= 2, "
                                     "span.max_curvature_ratio > 0";
    return false;
  }
  if (knot_removal_trials < 0 || knot_redistribution_trials < 0 || minimax_rounds < 0 ||
      knot_refit_path_samplings < 0) {
    if (why != nullptr) {
      *why = "span.knot_removal_trials, span.knot_redistribution_trials, span.minimax_rounds "
             "and span.knot_refit_path_samplings must be >= 0";
    }
    return false;
  }
  if (!(polyline_joint_angle_rad >= 0.0 && polyline_joint_angle_rad <= 3.2)) {
    if (why != nullptr) *why = "span.polyline_joint_angle_rad must be in [0, 3.2]";
    return false;
  }
  if (!(leg_min_neighbour_move_ratio >= 0.0) || !std::isfinite(leg_min_neighbour_move_ratio)) {
    if (why != nullptr) *why = "span.leg_min_neighbour_move_ratio must be a number >= 0";
    return false;
  }
  // Messages name the option keys: span.corners.*, span.c2_fit.*.
  if (!corners.IsValid(why)) {
    if (why != nullptr) *why = "span." + *why;
    return false;
  }
  if (!c2_fit.IsValid(why)) {
    if (why != nullptr) *why = "span.c2_fit." + *why;
    return false;
  }
  return true;
}

bool FitPipelineOptions::IsValid(std::string* why) const {
  auto fail = [why](const std::string& w) {
    if (why != nullptr) *why = w;
    return false;
  };
  if (!(tolerance_mm > 0.0) || !std::isfinite(tolerance_mm)) {
    return fail("tolerance_mm must be a positive number");
  }
  if (!(chord_share > 0.0 && chord_share < 1.0)) return fail("chord_share must be in (0, 1)");
  if (!(printing_error_mm >= 0.0 && printing_error_mm < 0.5 * tolerance_mm)) {
    return fail("printing_error_mm must be in [0, tolerance_mm / 2): use more decimals");
  }
  if (!(smoothing_share > 0.0 && smoothing_share <= 1.0)) {
    return fail("smoothing_share must be in (0, 1]");
  }
  if (!(prefit.tolerance_share > 0.0) || smoothing_share + prefit.tolerance_share >= 0.95 ||
      prefit.max_refinements < 0) {
    return fail("smoothing_share + prefit.tolerance_share must stay below 0.95 (the C2 fit "
                "needs a share), prefit.max_refinements >= 0");
  }
  if (!(prefit.control_points_per_point > 0.0 && prefit.control_points_per_point <= 1.0)) {
    return fail("prefit.control_points_per_point must be in (0, 1]");
  }
  if (!(resample.samples_per_point > 0.0) || resample.min_samples < 4 ||
      !(resample.flat_curvature_factor > 0.0) || resample.density_stations_per_span < 2) {
    return fail("resample options out of range");
  }
  if (threads < 0) return fail("threads must be >= 0");
  if (soft_break_tangent_window < 0) return fail("soft_break_tangent_window must be >= 0");
  const std::vector<std::string> fitters = FitterNames();
  if (std::find(fitters.begin(), fitters.end(), fitter) == fitters.end()) {
    return fail("unknown fitter '" + fitter + "' (not built in)");
  }
  // A nested struct's message gets its struct path, so it names the option
  // key of experiments/fit_option_table.cc.
  const auto nested = [why](bool ok, const char* path) {
    if (!ok && why != nullptr) *why = path + *why;
    return ok;
  };
  return nested(preprocess.hbp.IsValid(why), "preprocess.hbp.") &&
         nested(preprocess.subsections.IsValid(why), "preprocess.subsections.") &&
         nested(preprocess.smoothing.IsValid(why), "preprocess.smoothing.") &&
         band.IsValid(why) && span.IsValid(why) &&  // their messages name their keys already
         nested(prefit.fit.IsValid(why), "prefit.fit.") && nested(c2_fit.IsValid(why), "c2_fit.") &&
         nested(blend.IsValid(why), "blend.") &&
         nested(EvaluationFor().IsValid(why), "evaluation.") &&
         nested(machine.IsValid(why), "machine.");
}

}  // namespace tpfit
