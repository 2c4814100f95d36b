#pragma once
// Fits one G1 run: preprocessing (hard breaks, subsections, smoothing), the
// per-subsection fit, and G2 blending across every soft break. Between hard
// breaks the result is one chain of pieces (G2 at blended soft breaks); at
// hard breaks the corner stays sharp and the break point is kept exactly.

#include <cstddef>
#include <string>
#include <vector>

#include "geometry/bspline_curve.h"
#include "pipeline/fit_pipeline_options.h"
#include "pipeline/preprocess.h"
#include "pipeline/subsection_fit.h"
#include "solvers/curve_fitter.h"
#include "toolpath/toolpath.h"

namespace tpfit {

// One output piece: a cubic (fitted or blend), a degree-1 polyline (the
// original points, a fallback) or one straight line replacing a span whose
// every point lies within the band of its chord.
struct FittedPiece {
  enum class Kind { kSubsection, kBlend, kPolyline, kLine };
  Kind kind = Kind::kSubsection;
  BSplineCurve curve;
  double feed_mm_per_min = 0.0;
  // Original run point indices the piece covers (first, last inclusive).
  std::size_t first_point = 0;
  std::size_t last_point = 0;
};

struct RunFitStats {
  std::size_t input_points = 0;      // run points (moves + 1)
  std::size_t reduced_points = 0;
  std::size_t hbps = 0;
  std::size_t subsections = 0;
  std::size_t cubic_subsections = 0;  // fitted (smoothed or direct)
  std::size_t direct_fallbacks = 0;
  std::size_t polyline_subsections = 0;
  std::size_t line_subsections = 0;  // spans within the band of their chord: one straight move
  std::size_t smoothing_scaled = 0;  // subsections whose smoothing was scaled back
  // Rejections per stage and cause: no usable curve, direction (a) points
  // to curve, direction (b) curve to polyline (a subsection counts once per
  // stage it was rejected at).
  std::size_t smoothed_rejected_fit = 0;
  std::size_t smoothed_rejected_points = 0;
  std::size_t smoothed_rejected_path = 0;
  std::size_t direct_rejected_fit = 0;
  std::size_t direct_rejected_points = 0;
  std::size_t direct_rejected_path = 0;
  std::size_t span_rejected_curvature = 0;  // span fits sharper than their points
  std::size_t span_rejected_backtracking = 0;  // span fits running back inside the band
  // span fits whose free end hooked at a corner (turned it sharper than the
  // input's leg): re-fitted along the leg, or kept so where that failed
  std::size_t span_hooks_straightened = 0;
  std::size_t span_hooks_kept = 0;
  // hooked span fits kept as G1 instead: no fewer control points than moves
  std::size_t span_hooks_to_g1 = 0;
  // long moves inside spans kept as their lines (span.long_line_moves)
  std::size_t span_long_lines = 0;
  // Span method, span.tangent_to_polyline: cubics re-fitted to meet a G1
  // neighbour tangent; cubics whose re-fit failed, kept as G1 too
  // (span.kinked_joint_to_g1) or kept kinked.
  std::size_t span_joint_refits = 0;
  std::size_t span_joint_fallbacks = 0;
  std::size_t span_joint_kinks_kept = 0;
  std::size_t path_rescues = 0;  // span fits off the band between points, inside with more knots
  std::size_t band_refinements = 0;  // re-fits with samples added where a curve left the band
  std::size_t knots_removed = 0;     // span method: interior knots the band did not need
  std::size_t soft_breaks = 0;
  std::size_t blends = 0;            // soft breaks blended G2
  std::size_t blend_failures = 0;    // soft breaks left G1 (reported)
  std::size_t blend_rejected_path = 0;  // blend attempts rejected by direction (b)
  std::size_t control_points = 0;    // over all cubic pieces
  double max_g2_position_gap_mm = 0.0;
  double max_g2_tangent_angle_rad = 0.0;
  double max_g2_curvature_relative = 0.0;
  double preprocess_s = 0.0;
  double fit_s = 0.0;
  double blend_s = 0.0;
};

struct RunFitResult {
  std::vector<FittedPiece> pieces;  // in path order, contiguous
  // The hard breaks (indices into the run's points, ascending; kept exactly
  // by the pieces): the paper method's HBPs, the span method's corner
  // breaks. The shape corners of the evaluation.
  std::vector<std::size_t> hbp_indices;
  RunFitStats stats;
  std::vector<std::string> notes;   // fallbacks and failures, for the report
};

// The stages are split so that a scheduler can fit the hard-break spans of
// all runs in parallel: PlanRun (preprocessing), FitSpan per span (spans are
// independent), AssembleRun. FitRun does the three in order.
struct RunPlan {
  PreprocessedRun pre;
  // Per hard-break span: its subsections [first, last] (indices into
  // pre.subsections, inclusive) and feed.
  struct Span {
    std::size_t first_subsection = 0;  // paper method
    std::size_t last_subsection = 0;
    std::size_t first_point = 0;  // span method: positions in pre.reduced_points
    std::size_t last_point = 0;
    double feed_mm_per_min = 0.0;
  };
  std::vector<Span> spans;
  FitMethod method = FitMethod::kPaper;
  // Span method: the run's sharpest vertex (MaxVertexCurvature of
  // pre.reduced_points, 1/mm), the bound of span.max_curvature_ratio_below_run_max.
  double max_vertex_curvature_per_mm = 0.0;
};

struct SpanFitResult {
  std::vector<FittedPiece> pieces;
  RunFitStats stats;  // only the span's counts and times
  std::vector<std::string> notes;
};

RunPlan PlanRun(const G1Run& run, const FitPipelineOptions& options);
// `c2_fitter` must be safe to call from several threads at once (const).
SpanFitResult FitSpan(const G1Run& run, const RunPlan& plan, std::size_t span,
                      const FitPipelineOptions& options, const CurveFitter& c2_fitter);
RunFitResult AssembleRun(const G1Run& run, const RunPlan& plan, std::vector<SpanFitResult> spans);

// Adds counts and times, takes maxima of the G2 defects.
void AccumulateStats(const RunFitStats& part, RunFitStats* total);

RunFitResult FitRun(const G1Run& run, const FitPipelineOptions& options,
                    const CurveFitter& c2_fitter);

}  // namespace tpfit
