#pragma once
// Every option of the fitting pipeline of paper section 3, in one struct with
// documented defaults: preprocessing (section 2), the C1 pre-fit
// "B-Spline0", re-sampling, the C2 fit "B-Spline1", G2 blending, and how the
// tolerance band is shared between the fit and the output discretisation.

#include <string>

#include "evaluation/cycle_time.h"
#include "evaluation/evaluation_options.h"
#include "pipeline/band_fit.h"
#include "pipeline/corner_breaks.h"
#include "pipeline/preprocess_options.h"
#include "solvers/blend_options.h"
#include "solvers/ceres_curve_fitter.h"
#include "solvers/control_point_fit.h"

namespace tpfit {

// Energy weights of the pipeline's fits are dimensionless (see
// solvers/energy_weight_scaling.h): w = 1 lets the energy of a unit-shaped
// piece cost as much as one tolerance of deviation.
ControlPointFitOptions DefaultPipelineFitOptions();
CeresCurveFitterOptions DefaultC2FitOptions();

struct PrefitOptions {
  bool enabled = true;  // false: the C2 fit takes the smoothed points directly
  // Control points of the C1 pre-fit per data point (dimensionless) in the
  // first attempt; at least 4. Interior knots are double (C1 at breakpoints).
  double control_points_per_point = 0.5;
  // B-Spline0 must stay within this share of the fit tolerance of the
  // smoothed points; the control points are doubled until it does (at most
  // max_refinements times), else the smoothed points are used as samples.
  double tolerance_share = 0.2;
  int max_refinements = 2;
  ControlPointFitOptions fit = DefaultPipelineFitOptions();  // dimensionless weights
};

// Re-sampling on B-Spline0 by chord-deviation area: a curve piece of arc
// length h and curvature k deviates from its chord by the area k h^3 / 12,
// so intervals of equal area have h ~ k^(-1/3). Samples equidistribute
// integral (k(s) + k0)^(1/3) ds with k0 = flat_curvature_factor / L (L the
// piece length), so flat stretches still get samples.
struct ResampleOptions {
  double samples_per_point = 1.0;  // samples per data point of the subsection
  int min_samples = 8;             // least samples per subsection (count)
  double flat_curvature_factor = 1.0;  // k0 * L (dimensionless)
  int density_stations_per_span = 8;   // curvature stations per B-Spline0 span
};

// Which pipeline fits the runs.
enum class FitMethod {
  // The paper as published (plus the two-sided band): hard break points of
  // section 2.2, subsections of 10-30 points, smoothing, pre-fit,
  // re-sampling, one C2 fit per subsection, G2 blends at soft breaks.
  kPaper,
  // Spans between real corners fitted whole (pipeline/span_fit.h).
  kSpan,
};
const char* FitMethodName(FitMethod m);
bool ParseFitMethod(const std::string& name, FitMethod* out);

CeresCurveFitterOptions DefaultSpanC2FitOptions();

// The tangent a span's end leaves along (span_fit.cc FitWholeSpan).
enum class SpanEndTangent {
  // The least-squares tangent of the span's first or last
  // soft_break_tangent_window points (until 2026-12-24). It estimates the
  // tangent some points in, so it may turn a corner sharper than the input
  // does: 264 of mb31's 396 cubic-cubic corners at 0.01 mm.
  kLeastSquares,
  // The input's own first or last move, the corner's leg: the output turns
  // every corner by the input's angle, and a run end leaves along its chord.
  kCornerLegs,
  // The least-squares tangent, or the leg at a corner where the former
  // would turn sharper than the input's legs do: no corner is turned
  // sharper, and the rest keep the better estimate.
  kLegsWhereSharper,
};
const char* SpanEndTangentName(SpanEndTangent t);

struct SpanMethodOptions {
  CornerBreakOptions corners;
  // A span whose fit misses is halved at most this many levels deep before
  // its pieces stay G1 (count).
  int max_splits = 3;
  // Deeper still, while the fit lies inside the band but is rejected for its
  // shape (too sharp, or running backwards): halving frees the tangent at
  // the cut and such halves are cheap to fit, whereas a span that misses
  // the band keeps missing level after level (at 0.001 mm, depth 5 for
  // every span cost mb31's first 25,000 lines 24 % more fit time, this rule
  // 2 %; the whole of mb31 878 -> 934 s, +6 %, for 2.5 % fewer POLY blocks
  // on those lines). Measured at 2 eps, sinumerik_poly: insole 2.80 -> 3.00
  // moves per block; lhchips, flower, cameo, stellabee and tiger within
  // 0.1 % (count; a value at most max_splits halves no deeper than it).
  int max_splits_inside_band = 5;
  // Halves are made only while each keeps at least this many points (count).
  int min_split_points = 4;
  // A span fit is rejected when its max curvature exceeds this multiple of
  // the points' own discrete curvature (dimensionless): a curve may loop or
  // kink inside a wide band, and one sharper than its input gains nothing.
  // 3, not 1.5: measured at 2 eps (sinumerik), 1.5 left most of the
  // butterfly's spans G1 (866 blocks, 3.05 moves per block at 3 against
  // 2.28) and a third more of the insole (1.65 -> 1.88 moves per block),
  // while the kinks it exists for run at 10-100x the points' curvature.
  double max_curvature_ratio = 3.0;
  // Near a span end at a corner, within this many of the corner's segment
  // lengths of it, the curve may turn as sharply as the input does at the
  // corner (its discrete curvature there), not only the ceiling above: the
  // points inside the span cannot see the corner, and a free end bends
  // into it (count of segment lengths, 0 = no allowance).
  double corner_zone_segments = 1.0;
  // A span fit up to this multiple of its points' curvature (plus the
  // band's) is accepted too, as long as it stays below the run's sharpest
  // vertex (the evaluation's discrete curvature): it then turns nowhere
  // sharper than the input does somewhere in the run (dimensionless; at
  // most max_curvature_ratio disables it).
  double max_curvature_ratio_below_run_max = 5.0;
  // A span (or half) whose every point lies within the band of the chord
  // between its ends is written as that one straight move: a cubic would
  // cost its control points in blocks for the same straight path.
  bool straight_lines = true;
  // Reject a span fit that runs backwards against its polyline somewhere
  // (geometry/curve_progress.h): inside the band a loop can go forward, back
  // and forward again, and the machine would re-cut that stretch. Such fits
  // are also where the output turned sharper than the input (stellabee).
  bool reject_backtracking = true;
  // A half fitted next to a half kept as G1 meets it tangent: it is fitted
  // again with its end along the G1 half's first move, or kept as G1 too
  // when that fit fails (span_fit.cc MeetPolylinesTangent). Without it the
  // joint is a kink between the cut's estimated tangent and that move.
  bool tangent_to_polyline = true;
  // How a span's ends (corners or run ends) are directed; where a fit along
  // them fails, the end is left free. Measured at 2 eps, sinumerik blocks,
  // least squares / legs / legs where sharper (with the ratio below):
  // lhchips 3.05 / 2.99 / 3.03 moves per block, flower 2.81 / 3.22 / 3.00;
  // mb31 at 0.01 mm cycle 1216.09 / 1215.18 / 1215.04 s (input 1215.21).
  SpanEndTangent end_tangents = SpanEndTangent::kLegsWhereSharper;
  // legs_where_sharper: no leg beside a single move shorter than this times
  // the leg (a micro move at a cusp, met along itself by tangent_to_polyline).
  // The 2,575-point butterfly at 0.01 mm: 456 control points with legs
  // there (0), 390 at 0.5; mb31 (its single moves as long as its legs) is
  // the same either way.
  double leg_min_neighbour_move_ratio = 0.5;
  // A span fit whose free end (no tangent imposed) turns its corner sharper
  // than the input's leg there is fitted again along that leg; where that
  // fails it is kept hooked if it has fewer control points than moves, and
  // is otherwise a failed fit (halved, or kept as its G1 moves when too short
  // to halve; span_fit.cc StraightenHookedFreeEnds).
  // Measured at 2 eps (results/quality) against keeping every hooked fit:
  // joints more than 5 deg sharper than the input tiger 102 -> 29, cameo
  // 154 -> 125; control points tiger 27,158 -> 26,437, cameo 13,810 ->
  // 13,684; stellabee's cycle estimate 1671.4 -> 1674.9 s (its V notches run
  // slower as G1).
  bool refit_hooked_free_ends = true;
  // A move inside a span at least this many times the span's median move
  // (count of median moves; 0 = off, the default) and at least
  // long_line_min_mm long, which its neighbours run into tangent (span_fit.cc
  // LongMovesInSpan), is kept as its straight line, the fits either side
  // meeting it tangent, as CAM runs an arc into a line. A cubic laid along a
  // long line is not straight: it rings off the curved stretch beside it
  // (curvature 1e-4-1e-2 1/mm), and each ring is an inflexion the input's
  // line does not have. Off by default: it suits 2.5-D pockets of lines and
  // arcs, not 3-D finishing. Measured at 8 (sinumerik, against 0): sheeptile
  // at 0.01 mm moves per block +9 %, mathematical inflexions 1589 -> 1282
  // (input 489); at 2 eps +3 %, 738 -> 458; but at 2 eps lhchips' cycle
  // estimate 89.2 -> 91.6 s and flower's C2 breaks 13 -> 124, its max
  // curvature 3.2 -> 12.4 1/mm, where the fits beside its floors' lines turn
  // harder than one cubic across them.
  double long_line_moves = 0.0;
  // The shortest such line (mm): 5, the paper's long-line length (isLongDis).
  // With no minimum, at 2 eps lhchips' 336 lines of 0.2-2 mm took its C2
  // breaks 269 -> 362 and its cycle estimate 89.2 -> 93.8 s.
  double long_line_min_mm = 5.0;
  // A joint whose directions differ by at most this (rad) counts as tangent
  // already and is not re-fitted. 1e-3 rad: a kink of 0.06 deg.
  double polyline_joint_angle_rad = 1e-3;
  // A cubic that cannot be fitted tangent to its G1 neighbour is kept as G1
  // too (true: no kink left, at the cost of the cubic's compression, and its
  // other neighbour is then checked in turn) or kept as it was, kinked, and
  // counted (false). false: at 2 eps on insole (sinumerik) 14 joints are
  // made tangent and 5 kept kinked, 3.03 moves per block as without the
  // re-fits, where true leaves none kinked at 2.89 (7 more cubics kept G1).
  bool kinked_joint_to_g1 = false;
  // Re-fits spent per accepted span fit on removing knots the band does not
  // need (pipeline/band_fit.h RemoveKnotsInsideBand; count, 0 = off; only
  // fitters that fit on given knots, i.e. ceres).
  int knot_removal_trials = 8;
  // Re-fits spent per accepted span fit bisecting the control point count
  // on knots placed by the curve's need, before the removal (band_fit.h
  // RedistributeKnotsInsideBand; count, 0 = off; ceres only). 6: at 0.01 mm
  // mb31 has the same control points as with 10 in a tenth less fit time,
  // the butterfly 524 against 531 (4: 540).
  int knot_redistribution_trials = 6;
  // Lawson re-weightings towards the minimax fit of a knot re-placement or
  // removal re-fit that misses the band by a little (count, 0 = plain least
  // squares). 2: at 2 eps, moves per sinumerik block lhchips 2.71 -> 2.89,
  // insole 2.08 -> 2.24, flower 2.33 -> 2.49, butterfly (0.01 mm) 524 -> 458
  // control points, for 10-20 % more fit time; 3 or 4 did no better.
  int minimax_rounds = 2;
  // Re-fits of a knot re-placement or removal whose points are inside the
  // band but whose curve leaves it between them, with the polyline sampled
  // more there (count, 0 = none). 2: at 2 eps, moves per sinumerik block
  // insole 2.24 -> 2.28, cameo 2.26 -> 2.29, mb31 4.32 -> 4.46; at 0.01 mm
  // the butterflies 464 -> 419 and 548 -> 464 control points; fit time at
  // 0.001 mm about +20 % (tiger 35 -> 43 s).
  int knot_refit_path_samplings = 2;
  // A span fit whose points are inside but whose curve leaves the band
  // between them gets a knot in each knot interval it leaves from and is
  // re-fitted as the knot re-fits are, up to this many insertions (count,
  // 0 = none; only a miss by at most 1.5 x the tolerance; pipeline/band_fit.h
  // RescueOffPathFit).
  int path_rescue_insertions = 2;
  // The C2 fitter of whole spans: similarity-invariant energy scaling
  // (solvers/energy_weight_scaling.h) and a cap sized for long spans.
  CeresCurveFitterOptions c2_fit = DefaultSpanC2FitOptions();
  bool IsValid(std::string* why) const;
};

struct FitPipelineOptions {
  FitMethod method = FitMethod::kSpan;
  SpanMethodOptions span;  // method = span
  // The tolerance band (mm), both ways: every input G01 point within this
  // distance of the output path, and every point of the output path within
  // it of the input polyline.
  double tolerance_mm = 0.01;
  // Share of the tolerance given to the fine-G1 output's chord error (the
  // "g1" dialect); the curves themselves must meet (1 - share) * tolerance.
  double chord_share = 0.2;
  // The fit tolerance is budgeted over the stages: point smoothing may move
  // a point by at most smoothing_share of it (a subsection whose smoothed
  // points move farther has its displacements scaled down to that, and is
  // counted), B-Spline0 may leave the smoothed points by
  // prefit.tolerance_share, and the C2 fit of the samples gets the rest.
  // The original points are checked against the full fit tolerance after.
  double smoothing_share = 0.3;

  PreprocessOptions preprocess;
  BandOptions band;  // samples on long segments, refinement where a fit leaves the band
  PrefitOptions prefit;
  ResampleOptions resample;
  // The C2 stage: "ceres" (CeresCurveFitter with c2_fit) or an OCC baseline
  // ("occ-bsc", "occ-p2b", "occ-var").
  std::string fitter = "ceres";
  CeresCurveFitterOptions c2_fit = DefaultC2FitOptions();  // dimensionless weights
  // Both fits next to a soft break get the same end tangent, estimated from
  // a least-squares quadratic over this many reduced points on either side
  // (points); 0 imposes none (the blend then also absorbs the tangent kink).
  int soft_break_tangent_window = 6;
  bool blend_enabled = true;
  BlendOptions blend;

  // Worker threads for runs / hard-break spans; 0 = all cores. The output
  // is identical for any count.
  int threads = 0;

  // How input and output are judged (tpfit fit --out, compare, eval): not
  // read by the fit itself. evaluation.tolerance_mm and .threads are not
  // options of their own; EvaluationFor() sets them from the two above.
  EvaluationOptions evaluation;
  MachineLimits machine;  // the cycle-time estimate's machine
  EvaluationOptions EvaluationFor() const {
    EvaluationOptions e = evaluation;
    e.tolerance_mm = tolerance_mm;
    e.threads = threads;
    return e;
  }

  // The Ceres options of the C2 stage for the chosen method.
  const CeresCurveFitterOptions& C2FitOptions() const {
    return method == FitMethod::kSpan ? span.c2_fit : c2_fit;
  }
  // Set by the caller that knows the dialect: the output prints splines
  // (sinumerik, fanuc), so no chord share is taken; only the printing
  // round-off of the control points (mm) is kept back. The chord share
  // applies only where chords are printed.
  bool spline_output = false;
  double printing_error_mm = 0.0;

  // The tolerance the curves must meet.
  double FitToleranceMm() const {
    return spline_output ? tolerance_mm - printing_error_mm : tolerance_mm * (1.0 - chord_share);
  }
  bool IsValid(std::string* why) const;
};

}  // namespace tpfit
