// The rows of the option registry: one row a field of FitPipelineOptions,
// keyed by its struct path. Adding an option is one row here (see
// experiments/README.md, "Adding an option").

#include "experiments/fit_option_table.h"

#include "pipeline/fitter_factory.h"
#include "solvers/energy_weight_scaling.h"
#include "solvers/solver_choice_names.h"

namespace tpfit {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kBig = 1e9;  // upper end of weights and counts with no natural cap

#define KEY_FIELD TPFIT_KEY_FIELD
// A field of the sub-struct `outer(o)` under the key prefix + name.
#define SUB_FIELD(name) \
  prefix + #name, [outer](auto& o) -> auto& { return outer(o).name; }

// ControlPointFitOptions, bound under prefit.fit. and c2_fit.fit. alike.
// target_residual_mm is not bound: the pipeline sets it per request.
template <typename Outer>
void AddControlPointFitRows(const std::string& prefix, Outer outer,
                            std::vector<FitOptionBinding>* t) {
  t->push_back(
      Double(SUB_FIELD(stretch_weight), Closed(0, kBig), "stretch energy weight (dimensionless)"));
  t->push_back(
      Double(SUB_FIELD(bend_weight), Closed(0, kBig), "bend energy weight (dimensionless)"));
  t->push_back(Double(SUB_FIELD(torsion_weight), Closed(0, kBig),
                      "torsion-proxy energy weight, integral |C'''|^2 (dimensionless)"));
  t->push_back(Choice(SUB_FIELD(foot_point_mode),
                      {FootPointMode::kAlternating, FootPointMode::kFreeParameters,
                       FootPointMode::kTangentDistance},
                      FootPointModeName,
                      "foot-point parameters: alternate, optimise u, or alternate on tangent "
                      "distance"));
  t->push_back(
      Int(SUB_FIELD(foot_point_rounds), Closed(0, 1000), "re-projection + refit rounds (count)"));
  t->push_back(Double(SUB_FIELD(tangential_weight), Closed(0, 1),
                      "tangent foot points: weight of the residual along the curve"));
  t->push_back(Double(SUB_FIELD(min_round_improvement), OpenHigh(0, 1),
                      "end the rounds when one lowers the largest residual by less (fraction)"));
  t->push_back(Int(SUB_FIELD(projection.max_iterations), Closed(0, 1000),
                   "Newton steps per foot point (count)"));
  t->push_back(Double(SUB_FIELD(projection.parameter_tolerance), OpenLow(0, 1),
                      "Newton foot points stop below this step in u"));
  t->push_back(Int(SUB_FIELD(projection.max_step_halvings), Closed(0, 100),
                   "Newton backtracking halvings (count)"));
  t->push_back(
      Choice(SUB_FIELD(linear_solver),
             {LinearSolverChoice::kAuto, LinearSolverChoice::kDenseQr,
              LinearSolverChoice::kDenseNormalCholesky, LinearSolverChoice::kSparseNormalCholesky},
             LinearSolverChoiceName, "Ceres linear solver"));
  t->push_back(Int(SUB_FIELD(auto_dense_max_control_points), Closed(4, kBig),
                   "auto linear solver: dense up to this many control points"));
  t->push_back(Int(SUB_FIELD(fixed_parameter_max_iterations), Closed(1, kBig),
                   "Ceres iterations per fixed-u solve"));
  t->push_back(Int(SUB_FIELD(free_parameter_max_iterations), Closed(1, kBig),
                   "Ceres iterations per free-u solve"));
  t->push_back(Double(SUB_FIELD(function_tolerance), OpenLow(0, 1),
                      "Ceres relative cost change, fixed-u solves"));
  t->push_back(Double(SUB_FIELD(free_parameter_function_tolerance), OpenLow(0, 1),
                      "Ceres relative cost change, free-u solves"));
  t->push_back(Double(SUB_FIELD(gradient_tolerance), OpenLow(0, 1), "Ceres relative gradient"));
  t->push_back(Double(SUB_FIELD(parameter_tolerance), OpenLow(0, 1), "Ceres relative step"));
  t->push_back(Double(SUB_FIELD(min_tangent_handle_mm), Closed(0, 1e3),
                      "least length of an imposed end-tangent handle (mm)"));
}

// PenaltySchedule, bound under preprocess.smoothing.schedule. and blend.schedule.
template <typename Outer>
void AddScheduleRows(const std::string& prefix, Outer outer, std::vector<FitOptionBinding>* t) {
  t->push_back(Double(SUB_FIELD(initial_weight), OpenLow(0, 1e300),
                      "penalty/AL: first constraint weight, at most max_weight"));
  t->push_back(Double(SUB_FIELD(growth), OpenLow(1, 1e6), "penalty/AL: weight growth factor"));
  t->push_back(Double(SUB_FIELD(max_weight), OpenLow(0, 1e300), "penalty/AL: weight cap"));
  t->push_back(Double(SUB_FIELD(required_decrease), Open(0, 1),
                      "AL: grow the weight unless the violation fell below this fraction"));
  t->push_back(Int(SUB_FIELD(max_outer_iterations), Closed(1, 100000),
                   "penalty/AL outer iterations (inner solves)"));
}

// CeresCurveFitterOptions, bound under c2_fit. and span.c2_fit. alike.
template <typename Outer>
void AddCeresFitterRows(const std::string& prefix, Outer outer, std::vector<FitOptionBinding>* t) {
  t->push_back(Choice(SUB_FIELD(knot_strategy),
                      {KnotStrategy::kUniform, KnotStrategy::kAveraging, KnotStrategy::kAdaptive},
                      KnotStrategyName, "knot vector strategy"));
  t->push_back(Choice(SUB_FIELD(insertion),
                      {KnotInsertion::kSpanMidpoint, KnotInsertion::kWorstPoint}, KnotInsertionName,
                      "adaptive knots: where a knot is inserted"));
  t->push_back(Int(SUB_FIELD(initial_control_points), Closed(4, 1000000),
                   "control points of the first round, at most max_control_points"));
  t->push_back(Double(SUB_FIELD(initial_control_points_per_point), Closed(0, 1),
                      "when > 0, the first round has at least this many per data point"));
  t->push_back(Int(SUB_FIELD(max_control_points), Closed(4, 1000000),
                   "control point cap per fitted piece"));
  t->push_back(Int(SUB_FIELD(max_rounds), Closed(1, 100000), "knot refinement rounds"));
  t->push_back(Double(SUB_FIELD(growth_factor), OpenLow(1, 100),
                      "uniform/averaging knots: control points x this per round"));
  t->push_back(Double(SUB_FIELD(min_insertion_span_fraction), OpenHigh(0, 0.5),
                      "worst-point insertion: nearest allowed to a span end (fraction)"));
  t->push_back(Bool(SUB_FIELD(scale_energy_weights),
                    "read the energy weights as dimensionless (scaled per request)"));
  t->push_back(Choice(SUB_FIELD(weight_scaling),
                      {EnergyWeightScaling::kLengthPowers, EnergyWeightScaling::kSimilarity,
                       EnergyWeightScaling::kPerPoint},
                      EnergyWeightScalingName, "how dimensionless weights are scaled"));
  t->push_back(Bool(SUB_FIELD(warm_start_parameters),
                    "each knot vector starts from the re-projected parameters"));
  t->push_back(Bool(SUB_FIELD(stop_rounds_at_tolerance),
                    "end a knot vector's rounds once every point is within the tolerance"));
  t->push_back(Int(SUB_FIELD(given_knots_foot_point_rounds), Closed(0, 1000),
                   "when > 0: foot-point rounds, without the stall stop, of a fit on given knots "
                   "(knot removal and re-placement)"));
  t->push_back(Double(SUB_FIELD(alternating_below_chordal_ratio), Closed(0, 1e3),
                      "tangent foot points: a request whose tolerance is below this x its "
                      "points' chordal tolerance uses alternating (0: never)"));
  t->push_back(Bool(SUB_FIELD(fair_guarded_refits),
                    "a request the chordal guard turns to alternating keeps its energy weights"));
  AddControlPointFitRows(
      prefix + "fit.", [outer](auto& o) -> auto& { return outer(o).fit; }, t);
}

// spline_output and printing_error_mm are not options: tpfit fit sets them
// from the dialect.
void AddTopRows(std::vector<FitOptionBinding>* t) {
  t->push_back(Double(KEY_FIELD(tolerance_mm), OpenLow(0, 1e3), "tolerance band half-width (mm)"));
  t->push_back(
      Double(KEY_FIELD(chord_share), Open(0, 1), "share of the tolerance for output chords"));
  t->push_back(Double(KEY_FIELD(smoothing_share), OpenLow(0, 1),
                      "share of the fit tolerance point smoothing may move a point"));
  t->push_back(Int(KEY_FIELD(threads), Closed(0, 4096), "worker threads; 0: all cores"));
  {
    FitOptionBinding b;
    b.spec.key = "fitter";
    b.spec.type = OptionType::kString;
    b.spec.choices = FitterNames();  // only the fitters built in
    b.spec.doc = "C2-stage fitter";
    b.get = [](const FitPipelineOptions& o) { return OptionValue(o.fitter); };
    b.set = [](const OptionValue& v, FitPipelineOptions* o) {
      o->fitter = std::get<std::string>(v);
    };
    t->push_back(b);
  }
  t->push_back(Int(KEY_FIELD(soft_break_tangent_window), Closed(0, 1000),
                   "points on either side for the soft-break tangent; 0: none"));
  t->push_back(Bool(KEY_FIELD(blend_enabled), "G2 blending at soft breaks on/off"));
}

void AddPreprocessRows(std::vector<FitOptionBinding>* t) {
  t->push_back(Double(KEY_FIELD(preprocess.hbp.merge_distance_mm), Closed(0, 1e3),
                      "point reduction distance (mm)"));
  t->push_back(Double(KEY_FIELD(preprocess.hbp.collinear_tolerance_mm), Closed(0, 1e3),
                      "polyline simplification tolerance (mm)"));
  t->push_back(Double(KEY_FIELD(preprocess.hbp.long_line_mm), OpenLow(0, 1e6),
                      "isLongDis segment length (mm)"));
  t->push_back(Double(KEY_FIELD(preprocess.hbp.abs_angle_rad), OpenLow(0, kPi),
                      "isAbsHBP turning angle (rad), above parallel_angle_rad"));
  t->push_back(Double(KEY_FIELD(preprocess.hbp.parallel_angle_rad), OpenHigh(0, kPi),
                      "isParallel turning angle (rad)"));
  t->push_back(Double(KEY_FIELD(preprocess.hbp.uneven_ratio), OpenLow(1, 1e6),
                      "isUneven segment length ratio"));
  t->push_back(Double(KEY_FIELD(preprocess.hbp.collinear_sine), OpenHigh(0, 1),
                      "sine below which three points are collinear"));
  t->push_back(Int(KEY_FIELD(preprocess.subsections.min_points), Closed(2, 100000),
                   "least points per cut subsection"));
  t->push_back(Int(KEY_FIELD(preprocess.subsections.max_points), Closed(3, 200000),
                   "most points per subsection, at least 2 min_points - 1"));
  t->push_back(Bool(KEY_FIELD(preprocess.smoothing.enabled), "point smoothing on/off"));
  t->push_back(Choice(
      KEY_FIELD(preprocess.smoothing.method),
      {SmoothingMethod::kPenalty, SmoothingMethod::kAugmentedLagrangian, SmoothingMethod::kExact},
      SmoothingMethodName, "spread-constraint solver"));
  t->push_back(Choice(KEY_FIELD(preprocess.smoothing.form),
                      {SmoothingForm::kConvex, SmoothingForm::kLiteral}, SmoothingFormName,
                      "objective form"));
  t->push_back(
      Double(KEY_FIELD(preprocess.smoothing.mu), Closed(0, 1), "shape-preservation weight mu"));
  t->push_back(Double(KEY_FIELD(preprocess.smoothing.stretch_weight), Closed(0, 1e6),
                      "stretch term factor"));
  t->push_back(
      Double(KEY_FIELD(preprocess.smoothing.shape_weight), Closed(0, 1e6), "shape term factor"));
  t->push_back(
      Bool(KEY_FIELD(preprocess.smoothing.constrain_spread), "centroid-spread constraint on/off"));
  t->push_back(Double(KEY_FIELD(preprocess.smoothing.constraint_tolerance), OpenLow(0, 1),
                      "penalty/AL: stop at this relative spread violation"));
  t->push_back(Double(KEY_FIELD(preprocess.smoothing.objective_tolerance), OpenLow(0, 1),
                      "AL: stop when the objective changes by less (relative)"));
  AddScheduleRows(
      "preprocess.smoothing.schedule.",
      [](auto& o) -> auto& { return o.preprocess.smoothing.schedule; }, t);
  t->push_back(Int(KEY_FIELD(preprocess.smoothing.max_inner_iterations), Closed(1, 100000),
                   "Ceres iterations per inner solve"));
}

void AddBandRows(std::vector<FitOptionBinding>* t) {
  t->push_back(Double(KEY_FIELD(band.long_segment_factor), Closed(0, 1e6),
                      "samples on segments longer than this x the median segment; 0: none"));
  t->push_back(Int(KEY_FIELD(band.max_refinements), Closed(0, 20),
                   "re-fits with doubled samples where a fit leaves the band"));
  t->push_back(Int(KEY_FIELD(band.max_samples_per_segment), Closed(1, 4096),
                   "most data samples on one input segment"));
}

// How input and output are judged (evaluation/evaluation_options.h,
// evaluation/cycle_time.h); the evaluation's tolerance and threads are the
// top-level keys.
void AddEvaluationRows(std::vector<FitOptionBinding>* t) {
  t->push_back(Double(KEY_FIELD(evaluation.merge_distance_mm), OpenLow(0, 1e3),
                      "evaluation: G01 points closer than this to the last kept one are dropped"));
  t->push_back(Double(KEY_FIELD(evaluation.c2_factor), OpenLow(0, 1e6),
                      "evaluation: K of the C2 discontinuity rule (paper: 3-5)"));
  t->push_back(Int(KEY_FIELD(evaluation.c2_half_window_points), Closed(1, 1000),
                   "evaluation: half-width of the C2 rule's neighbourhood (points)"));
  t->push_back(Double(KEY_FIELD(evaluation.c2_min_dkds_per_mm2), Closed(0, kBig),
                      "evaluation: |dk/ds| (1/mm^2) below which no point is a C2 candidate"));
  t->push_back(Double(KEY_FIELD(evaluation.min_curvature_per_mm), Closed(0, kBig),
                      "evaluation: curvature (1/mm) below which a point has no normal"));
  t->push_back(Double(KEY_FIELD(evaluation.inflexion_window_mm), Closed(0, kBig),
                      "evaluation: engineering inflexion window T_d (mm); 0 derives it"));
  t->push_back(Double(KEY_FIELD(evaluation.inflexion_curvature_per_mm), Closed(0, kBig),
                      "evaluation: engineering inflexion threshold T_c (1/mm); 0 derives it"));
  t->push_back(Double(KEY_FIELD(evaluation.corner_angle_rad), Open(0, kPi),
                      "evaluation: turning angle above which a G01 vertex is a corner (rad)"));
  t->push_back(Double(KEY_FIELD(evaluation.dkds_sign_epsilon_per_mm2), Closed(0, kBig),
                      "evaluation: |dk/ds| below this counts as 0 in sign changes"));
  t->push_back(Double(KEY_FIELD(evaluation.station_spacing_mm), Closed(0, kBig),
                      "evaluation: station spacing h (mm); 0 = the input's median segment"));
  t->push_back(Double(KEY_FIELD(evaluation.default_spline_spacing_mm), OpenLow(0, kBig),
                      "evaluation: station spacing of a spline path judged alone (mm)"));
  t->push_back(Double(KEY_FIELD(evaluation.station_chordal_tolerance_mm), Closed(0, kBig),
                      "evaluation: chordal tolerance eps of curves' stations, steps about "
                      "sqrt(8 eps / k) on bends (mm); 0 = the input's CAM tolerance"));
  t->push_back(Bool(KEY_FIELD(evaluation.c2_bar_from_input),
                    "evaluation: the output's C2 candidate bar is the input run's mean |dk/ds| "
                    "(false: each side's own)"));
  t->push_back(Bool(KEY_FIELD(evaluation.curvature_stations),
                    "evaluation: curves' stations follow their curvature (false: equal steps "
                    "of h)"));
  t->push_back(Double(KEY_FIELD(evaluation.long_segment_factor), Open(1, kBig),
                      "evaluation: segments longer than this many spacings get stations"));
  t->push_back(Double(KEY_FIELD(evaluation.knot_curvature_jump_per_mm), Closed(0, kBig),
                      "evaluation: curvature-vector jump (1/mm) counted as a knot C2 break"));
  t->push_back(Double(KEY_FIELD(machine.max_feed_mm_per_min), OpenLow(0, kBig),
                      "cycle time: feed cap, speed = min(program feed, this) (mm/min)"));
  t->push_back(Double(KEY_FIELD(machine.max_acceleration_mm_per_s2), Closed(0, kBig),
                      "cycle time: path acceleration limit (mm/s^2); 0: unlimited"));
  t->push_back(Double(KEY_FIELD(machine.max_jerk_mm_per_s3), Closed(0, kBig),
                      "cycle time: path jerk limit (mm/s^3); 0: unlimited"));
  t->push_back(Double(KEY_FIELD(machine.block_rate_per_s), Closed(0, kBig),
                      "cycle time: controller block rate (blocks/s); 0: unlimited"));
  t->push_back(Double(KEY_FIELD(machine.junction_deviation_mm), Closed(0, kBig),
                      "cycle time: junction deviation of the G01 corner model (mm)"));
  t->push_back(Bool(KEY_FIELD(machine.corner_arc_within_moves),
                    "cycle time: the corner arc fits on its two moves (false: grbl's plain "
                    "junction deviation)"));
  t->push_back(Bool(KEY_FIELD(machine.corner_arc_time),
                    "cycle time: the corner arc's speed bound holds along the arc (false: at "
                    "the vertex only)"));
  t->push_back(Double(KEY_FIELD(machine.spline_sample_spacing_mm), OpenLow(0, kBig),
                      "cycle time: curvature sample spacing along splines (mm)"));
  t->push_back(Double(KEY_FIELD(machine.spline_bound_sample_spacing_mm), Closed(0, kBig),
                      "cycle time: finer spacing (mm) of the spans where the curvature bound "
                      "may bind (0: none)"));
}

void AddFitRows(std::vector<FitOptionBinding>* t) {
  t->push_back(Bool(KEY_FIELD(prefit.enabled), "C1 pre-fit B-Spline0 on/off"));
  t->push_back(Double(KEY_FIELD(prefit.control_points_per_point), OpenLow(0, 1),
                      "pre-fit control points per data point, first attempt"));
  t->push_back(Double(KEY_FIELD(prefit.tolerance_share), Open(0, 0.95),
                      "share of the fit tolerance B-Spline0 may leave the smoothed points "
                      "(with smoothing_share below 0.95)"));
  t->push_back(Int(KEY_FIELD(prefit.max_refinements), Closed(0, 100),
                   "pre-fit control point doublings before using the smoothed points"));
  AddControlPointFitRows(
      "prefit.fit.", [](auto& o) -> auto& { return o.prefit.fit; }, t);
  t->push_back(
      Double(KEY_FIELD(resample.samples_per_point), OpenLow(0, 100), "samples per data point"));
  t->push_back(
      Int(KEY_FIELD(resample.min_samples), Closed(4, 1000000), "least samples per subsection"));
  t->push_back(Double(KEY_FIELD(resample.flat_curvature_factor), OpenLow(0, 1e6),
                      "k0 * L: curvature floor of the sample density (dimensionless)"));
  t->push_back(Int(KEY_FIELD(resample.density_stations_per_span), Closed(2, 10000),
                   "curvature stations per B-Spline0 span"));
  AddCeresFitterRows(
      "c2_fit.", [](auto& o) -> auto& { return o.c2_fit; }, t);
}

// The span method (method = span): corners, splitting and its own C2 fitter.
void AddSpanRows(std::vector<FitOptionBinding>* t) {
  t->push_back(Choice(KEY_FIELD(method), {FitMethod::kPaper, FitMethod::kSpan}, FitMethodName,
                      "paper: the published pipeline (subsections, smoothing, pre-fit, blends); "
                      "span: spans between real corners fitted whole"));
  t->push_back(Double(KEY_FIELD(span.corners.abs_angle_rad), Open(0, kPi),
                      "span method: turning angle above which a vertex may be a corner (rad)"));
  t->push_back(Double(KEY_FIELD(span.corners.baseline_tolerances), Closed(0, 1e6),
                      "span method: length of the wide corner test's chords (tolerances)"));
  t->push_back(Double(KEY_FIELD(span.corners.wide_angle_fraction), OpenLow(0, 1),
                      "span method: wide turning angle needed, fraction of abs_angle_rad"));
  t->push_back(Int(KEY_FIELD(span.max_splits), Closed(0, 30),
                   "span method: halvings of a span whose fit misses"));
  t->push_back(Int(KEY_FIELD(span.max_splits_inside_band), Closed(0, 30),
                   "span method: halvings while the fit is inside the band but too sharp or "
                   "running backwards"));
  t->push_back(Int(KEY_FIELD(span.min_split_points), Closed(2, 1000000),
                   "span method: least points of each half"));
  t->push_back(Int(KEY_FIELD(span.knot_removal_trials), Closed(0, 1000),
                   "span method: re-fits per span fit spent removing knots the band allows"));
  t->push_back(Int(KEY_FIELD(span.knot_redistribution_trials), Closed(0, 1000),
                   "span method: re-fits per span fit bisecting the control points on knots "
                   "placed by the curve's need"));
  t->push_back(Int(KEY_FIELD(span.minimax_rounds), Closed(0, 100),
                   "span method: Lawson re-weightings towards the minimax fit of a knot re-fit "
                   "that misses the band by a little"));
  t->push_back(Int(KEY_FIELD(span.knot_refit_path_samplings), Closed(0, 100),
                   "span method: re-fits of a knot re-fit whose curve leaves the band between "
                   "inside points, sampled more there"));
  t->push_back(Int(KEY_FIELD(span.path_rescue_insertions), Closed(0, 100),
                   "span method: knot insertions re-fitting a span fit whose curve leaves the "
                   "band between inside points"));
  t->push_back(Bool(KEY_FIELD(span.straight_lines),
                    "a span within the band of its chord is one straight move"));
  t->push_back(Bool(KEY_FIELD(span.reject_backtracking),
                    "span method: reject a span fit that runs backwards against its polyline "
                    "inside the band"));
  t->push_back(Bool(KEY_FIELD(span.tangent_to_polyline),
                    "span method: a half fitted beside a half kept as G1 is re-fitted to meet "
                    "it tangent, or kept as G1 too"));
  t->push_back(Choice(KEY_FIELD(span.end_tangents),
                      {SpanEndTangent::kLeastSquares, SpanEndTangent::kCornerLegs,
                       SpanEndTangent::kLegsWhereSharper},
                      SpanEndTangentName,
                      "span method: a span's ends leave along least_squares tangents of their "
                      "points, the input's first and last moves (legs), or the legs where a "
                      "least-squares tangent would turn a corner sharper (legs_where_sharper)"));
  t->push_back(Double(KEY_FIELD(span.leg_min_neighbour_move_ratio), Closed(0, kBig),
                      "span method, legs_where_sharper: no leg beside a single move shorter than "
                      "this times the leg"));
  t->push_back(Bool(KEY_FIELD(span.refit_hooked_free_ends),
                    "span method: a span fit whose free end turns its corner sharper than the "
                    "input's leg is fitted again along the leg; where that fails, kept if it "
                    "has fewer control points than moves, else kept as G1"));
  t->push_back(Double(KEY_FIELD(span.long_line_moves), Closed(0, kBig),
                      "span method: a move at least this many times its span's median move is "
                      "kept as its line, the fits either side meeting it tangent (0 = off)"));
  t->push_back(Double(KEY_FIELD(span.long_line_min_mm), Closed(0, kBig),
                      "span method: the shortest move kept as its line by span.long_line_moves "
                      "(mm)"));
  t->push_back(Bool(KEY_FIELD(span.kinked_joint_to_g1),
                    "span method: a cubic that cannot meet its G1 neighbour tangent is kept as "
                    "G1 too (false: kept kinked, counted)"));
  t->push_back(Double(KEY_FIELD(span.polyline_joint_angle_rad), Closed(0, 3.2),
                      "span method: kink (rad) up to which a cubic-G1 joint counts as tangent"));
  t->push_back(Double(KEY_FIELD(span.max_curvature_ratio), Closed(1e-3, 1e6),
                      "span method: reject a span fit sharper than this x its points' curvature "
                      "(plus the band's own 8 d / h^2)"));
  t->push_back(Double(KEY_FIELD(span.corner_zone_segments), Closed(0, 1e3),
                      "span method: near a corner, within this many of its segment lengths, a "
                      "span fit may turn as sharply as the input's corner"));
  t->push_back(Double(KEY_FIELD(span.max_curvature_ratio_below_run_max), Closed(1e-3, 1e6),
                      "span method: accept a span fit up to this x its points' curvature while "
                      "below the run's sharpest vertex"));
  AddCeresFitterRows(
      "span.c2_fit.", [](auto& o) -> auto& { return o.span.c2_fit; }, t);
}

void AddBlendRows(std::vector<FitOptionBinding>* t) {
  t->push_back(Int(KEY_FIELD(blend.num_spans), Closed(2, 64), "spans of a blending cubic"));
  t->push_back(
      Double(KEY_FIELD(blend.joint_weight), Closed(0, kBig), "data weight of the joint point"));
  t->push_back(Double(KEY_FIELD(blend.data_weight), Closed(0, kBig),
                      "data weight of the other points inside a blend"));
  t->push_back(Double(KEY_FIELD(blend.bend_weight), Closed(0, kBig), "blend fairing weight"));
  t->push_back(
      Choice(KEY_FIELD(blend.constraint_method),
             {BlendConstraintMethod::kPenalty, BlendConstraintMethod::kAugmentedLagrangian},
             BlendConstraintMethodName, "curvature-vector constraint solver"));
  AddScheduleRows(
      "blend.schedule.", [](auto& o) -> auto& { return o.blend.schedule; }, t);
  t->push_back(Double(KEY_FIELD(blend.curvature_relative_tolerance), OpenLow(0, 1e3),
                      "stop at this relative curvature-vector difference"));
  t->push_back(Double(KEY_FIELD(blend.curvature_floor_per_mm), OpenLow(0, 1e6),
                      "curvature floor of the relative difference (1/mm)"));
  t->push_back(Int(KEY_FIELD(blend.max_inner_iterations), Closed(1, 100000),
                   "Levenberg-Marquardt iterations per solve"));
  t->push_back(Double(KEY_FIELD(blend.min_tangent_length_fraction), Open(0, 1),
                      "least end tangent length (fraction of the chord)"));
  t->push_back(Int(KEY_FIELD(blend.inflexion_samples), Closed(2, 100000),
                   "curvature samples per piece for inflexions"));
  t->push_back(Double(KEY_FIELD(blend.shrink_factor), Open(0, 1),
                      "half-length factor after a failed band check"));
  t->push_back(Int(KEY_FIELD(blend.max_attempts), Closed(1, 1000), "band checks before giving up"));
}

#undef SUB_FIELD
#undef KEY_FIELD

std::vector<FitOptionBinding> MakeBindings() {
  std::vector<FitOptionBinding> t;
  AddTopRows(&t);
  AddSpanRows(&t);
  AddPreprocessRows(&t);
  AddBandRows(&t);
  AddEvaluationRows(&t);
  AddFitRows(&t);
  AddBlendRows(&t);
  return t;
}

}  // namespace

const std::vector<FitOptionBinding>& FitOptionBindings() {
  static const std::vector<FitOptionBinding> table = MakeBindings();
  return table;
}

const std::vector<std::pair<std::string, std::string>>& DeprecatedFitOptionKeys() {
  // The short keys of the first release (configs in experiments/ used them).
  static const std::vector<std::pair<std::string, std::string>> aliases = {
      {"hbp.merge_distance_mm", "preprocess.hbp.merge_distance_mm"},
      {"hbp.collinear_tolerance_mm", "preprocess.hbp.collinear_tolerance_mm"},
      {"hbp.long_line_mm", "preprocess.hbp.long_line_mm"},
      {"hbp.abs_angle_rad", "preprocess.hbp.abs_angle_rad"},
      {"hbp.parallel_angle_rad", "preprocess.hbp.parallel_angle_rad"},
      {"hbp.uneven_ratio", "preprocess.hbp.uneven_ratio"},
      {"subsection.min_points", "preprocess.subsections.min_points"},
      {"subsection.max_points", "preprocess.subsections.max_points"},
      {"smoothing.enabled", "preprocess.smoothing.enabled"},
      {"smoothing.method", "preprocess.smoothing.method"},
      {"smoothing.form", "preprocess.smoothing.form"},
      {"smoothing.mu", "preprocess.smoothing.mu"},
      {"smoothing.stretch_weight", "preprocess.smoothing.stretch_weight"},
      {"smoothing.shape_weight", "preprocess.smoothing.shape_weight"},
      {"smoothing.constrain_spread", "preprocess.smoothing.constrain_spread"},
      {"prefit.stretch_weight", "prefit.fit.stretch_weight"},
      {"prefit.bend_weight", "prefit.fit.bend_weight"},
      {"prefit.torsion_weight", "prefit.fit.torsion_weight"},
      {"prefit.foot_point_rounds", "prefit.fit.foot_point_rounds"},
      {"prefit.min_round_improvement", "prefit.fit.min_round_improvement"},
      {"fit.stretch_weight", "c2_fit.fit.stretch_weight"},
      {"fit.bend_weight", "c2_fit.fit.bend_weight"},
      {"fit.torsion_weight", "c2_fit.fit.torsion_weight"},
      {"fit.knots", "c2_fit.knot_strategy"},
      {"fit.foot_points", "c2_fit.fit.foot_point_mode"},
      {"fit.foot_point_rounds", "c2_fit.fit.foot_point_rounds"},
      {"fit.min_round_improvement", "c2_fit.fit.min_round_improvement"},
      {"fit.max_control_points", "c2_fit.max_control_points"},
      {"blend.enabled", "blend_enabled"},
      {"blend.method", "blend.constraint_method"},
      // The span method's first keys (main, 2026-12-18).
      {"pipeline.method", "method"},
      {"corners.abs_angle_rad", "span.corners.abs_angle_rad"},
      {"corners.baseline_tolerances", "span.corners.baseline_tolerances"},
      {"corners.wide_angle_fraction", "span.corners.wide_angle_fraction"},
      {"span.bend_weight", "span.c2_fit.fit.bend_weight"},
      {"span.stretch_weight", "span.c2_fit.fit.stretch_weight"},
      {"span.torsion_weight", "span.c2_fit.fit.torsion_weight"},
      {"span.initial_control_points_per_point", "span.c2_fit.initial_control_points_per_point"},
      {"span.warm_start_parameters", "span.c2_fit.warm_start_parameters"},
      {"span.knot_insertion", "span.c2_fit.insertion"},
      {"span.knots", "span.c2_fit.knot_strategy"},
  };
  return aliases;
}

}  // namespace tpfit
