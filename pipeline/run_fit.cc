#include "pipeline/run_fit.h"

#include <algorithm>
#include <Eigen/Dense>
#include <chrono>

#include "pipeline/blend_stage.h"
#include "pipeline/path_tangent.h"
#include "pipeline/span_fit.h"

namespace tpfit {
namespace {

double SecondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

void AccumulateStats(const RunFitStats& s, RunFitStats* total) {
  total->input_points += s.input_points;
  total->reduced_points += s.reduced_points;
  total->hbps += s.hbps;
  total->subsections += s.subsections;
  total->cubic_subsections += s.cubic_subsections;
  total->knots_removed += s.knots_removed;
  total->line_subsections += s.line_subsections;
  total->direct_fallbacks += s.direct_fallbacks;
  total->polyline_subsections += s.polyline_subsections;
  total->smoothing_scaled += s.smoothing_scaled;
  total->smoothed_rejected_fit += s.smoothed_rejected_fit;
  total->smoothed_rejected_points += s.smoothed_rejected_points;
  total->smoothed_rejected_path += s.smoothed_rejected_path;
  total->direct_rejected_fit += s.direct_rejected_fit;
  total->direct_rejected_points += s.direct_rejected_points;
  total->direct_rejected_path += s.direct_rejected_path;
  total->band_refinements += s.band_refinements;
  total->span_rejected_curvature += s.span_rejected_curvature;
  total->span_rejected_backtracking += s.span_rejected_backtracking;
  total->span_hooks_straightened += s.span_hooks_straightened;
  total->span_hooks_kept += s.span_hooks_kept;
  total->span_hooks_to_g1 += s.span_hooks_to_g1;
  total->span_long_lines += s.span_long_lines;
  total->span_joint_refits += s.span_joint_refits;
  total->span_joint_fallbacks += s.span_joint_fallbacks;
  total->span_joint_kinks_kept += s.span_joint_kinks_kept;
  total->path_rescues += s.path_rescues;
  total->blend_rejected_path += s.blend_rejected_path;
  total->soft_breaks += s.soft_breaks;
  total->blends += s.blends;
  total->blend_failures += s.blend_failures;
  total->control_points += s.control_points;
  total->max_g2_position_gap_mm = std::max(total->max_g2_position_gap_mm, s.max_g2_position_gap_mm);
  total->max_g2_tangent_angle_rad =
      std::max(total->max_g2_tangent_angle_rad, s.max_g2_tangent_angle_rad);
  total->max_g2_curvature_relative =
      std::max(total->max_g2_curvature_relative, s.max_g2_curvature_relative);
  total->preprocess_s += s.preprocess_s;
  total->fit_s += s.fit_s;
  total->blend_s += s.blend_s;
}

RunPlan PlanRun(const G1Run& run, const FitPipelineOptions& options) {
  RunPlan plan;
  plan.method = options.method;
  plan.pre = PreprocessRun(run, options.preprocess);
  if (plan.method == FitMethod::kSpan) {
    plan.spans = PlanCornerSpans(plan.pre, run, options);
    plan.max_vertex_curvature_per_mm = MaxVertexCurvature(plan.pre.reduced_points);
    return plan;
  }
  const std::vector<Subsection>& subs = plan.pre.subsections;
  for (std::size_t s = 0; s < subs.size(); ++s) {
    if (s == 0 || subs[s].starts_at_hbp) {
      RunPlan::Span span;
      span.first_subsection = s;
      const std::size_t first_original = plan.pre.hbp.reduced_indices[subs[s].first];
      if (first_original < run.feed_mm_per_min.size()) {
        span.feed_mm_per_min = run.feed_mm_per_min[first_original];
      }
      plan.spans.push_back(span);
    }
    plan.spans.back().last_subsection = s;
  }
  return plan;
}

SpanFitResult FitSpan(const G1Run& run, const RunPlan& plan, std::size_t span_index,
                      const FitPipelineOptions& options, const CurveFitter& c2_fitter) {
  (void)run;
  const auto t0 = std::chrono::steady_clock::now();
  const RunPlan::Span& span = plan.spans[span_index];
  const PreprocessedRun& pre = plan.pre;
  SpanFitResult out;
  if (plan.method == FitMethod::kSpan) {
    out = FitWholeSpan(plan, span, options, c2_fitter);
    out.stats.fit_s = SecondsSince(t0);
    if (options.blend_enabled) {
      const auto tb = std::chrono::steady_clock::now();
      BlendSoftBreaks(options, pre.reduced_points, pre.hbp.reduced_indices, &out.pieces,
                      &out.stats, &out.notes);
      out.stats.blend_s = SecondsSince(tb);
    }
    for (const FittedPiece& p : out.pieces) {
      if (p.curve.degree >= 2) out.stats.control_points += p.curve.control_points.size();
    }
    return out;
  }
  // Tangents at the soft breaks inside the span, shared by both neighbours.
  std::vector<Eigen::Vector3d> tangents;
  for (std::size_t s = span.first_subsection; s < span.last_subsection; ++s) {
    tangents.push_back(options.soft_break_tangent_window > 0
                           ? LeastSquaresTangent(pre.reduced_points, pre.subsections[s].last,
                                              options.soft_break_tangent_window)
                           : Eigen::Vector3d::Zero());
  }
  for (std::size_t s = span.first_subsection; s <= span.last_subsection; ++s) {
    const Subsection& sub = pre.subsections[s];
    SubsectionFitInput input;
    input.original.assign(pre.reduced_points.begin() + sub.first,
                          pre.reduced_points.begin() + sub.last + 1);
    input.smoothed = pre.smoothed[s];
    const std::size_t k = s - span.first_subsection;
    if (s > span.first_subsection && tangents[k - 1].squaredNorm() > 0.0) {
      input.start_tangent = tangents[k - 1];
    }
    if (s < span.last_subsection && tangents[k].squaredNorm() > 0.0) {
      input.end_tangent = tangents[k];
    }
    const SubsectionFitResult fit = FitSubsection(options, c2_fitter, input);
    if (fit.smoothing_scaled) ++out.stats.smoothing_scaled;
    out.stats.smoothed_rejected_fit += fit.smoothed_failed_fit;
    out.stats.smoothed_rejected_points += fit.smoothed_failed_points;
    out.stats.smoothed_rejected_path += fit.smoothed_failed_path;
    out.stats.direct_rejected_fit += fit.direct_failed_fit;
    out.stats.direct_rejected_points += fit.direct_failed_points;
    out.stats.direct_rejected_path += fit.direct_failed_path;
    out.stats.band_refinements += fit.band_refinements;
    FittedPiece piece;
    piece.kind = fit.path == SubsectionFitPath::kPolyline ? FittedPiece::Kind::kPolyline
                                                          : FittedPiece::Kind::kSubsection;
    piece.curve = fit.curve;
    piece.feed_mm_per_min = span.feed_mm_per_min;
    piece.first_point = pre.hbp.reduced_indices[sub.first];
    piece.last_point = pre.hbp.reduced_indices[sub.last];
    switch (fit.path) {
      case SubsectionFitPath::kSmoothedResampled:
        ++out.stats.cubic_subsections;
        break;
      case SubsectionFitPath::kDirect:
        ++out.stats.cubic_subsections;
        ++out.stats.direct_fallbacks;
        out.notes.push_back("points " + std::to_string(piece.first_point) + "-" +
                            std::to_string(piece.last_point) + " fitted directly: " + fit.message);
        break;
      case SubsectionFitPath::kPolyline:
        ++out.stats.polyline_subsections;
        if (sub.num_points() > 2) {
          out.notes.push_back("points " + std::to_string(piece.first_point) + "-" +
                              std::to_string(piece.last_point) + " kept as G1: " + fit.message);
        }
        break;
    }
    out.pieces.push_back(std::move(piece));
  }
  out.stats.soft_breaks = span.last_subsection - span.first_subsection;
  out.stats.fit_s = SecondsSince(t0);
  if (options.blend_enabled) {
    const auto tb = std::chrono::steady_clock::now();
    BlendSoftBreaks(options, pre.reduced_points, pre.hbp.reduced_indices, &out.pieces, &out.stats,
                    &out.notes);
    out.stats.blend_s = SecondsSince(tb);
  }
  for (const FittedPiece& p : out.pieces) {
    if (p.curve.degree >= 2) out.stats.control_points += p.curve.control_points.size();
  }
  return out;
}

RunFitResult AssembleRun(const G1Run& run, const RunPlan& plan, std::vector<SpanFitResult> spans) {
  RunFitResult result;
  result.stats.input_points = run.points_mm.size();
  result.stats.reduced_points = plan.pre.reduced_points.size();
  if (plan.method == FitMethod::kPaper) {
    result.stats.hbps = plan.pre.hbp.hbp_positions.size();
    result.stats.subsections = plan.pre.subsections.size();
    result.hbp_indices = plan.pre.hbp.hbp_indices;
  } else {
    result.stats.hbps = plan.spans.size() + 1;  // corners, feed changes, both run ends
    for (const RunPlan::Span& span : plan.spans) {
      result.hbp_indices.push_back(plan.pre.hbp.reduced_indices[span.first_point]);
    }
    if (!plan.spans.empty()) {
      result.hbp_indices.push_back(plan.pre.hbp.reduced_indices[plan.spans.back().last_point]);
    }
  }
  result.stats.preprocess_s = plan.pre.stats.hbp_time_s + plan.pre.stats.subsection_time_s +
                              plan.pre.stats.smoothing_time_s;
  for (SpanFitResult& s : spans) {
    AccumulateStats(s.stats, &result.stats);
    for (FittedPiece& p : s.pieces) result.pieces.push_back(std::move(p));
    for (std::string& n : s.notes) result.notes.push_back(std::move(n));
  }
  return result;
}

RunFitResult FitRun(const G1Run& run, const FitPipelineOptions& options,
                    const CurveFitter& c2_fitter) {
  const RunPlan plan = PlanRun(run, options);
  std::vector<SpanFitResult> spans;
  for (std::size_t s = 0; s < plan.spans.size(); ++s) {
    spans.push_back(FitSpan(run, plan, s, options, c2_fitter));
  }
  return AssembleRun(run, plan, std::move(spans));
}

}  // namespace tpfit
