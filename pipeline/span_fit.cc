#include "pipeline/span_fit.h"

#include <algorithm>
#include <optional>

#include "geometry/curve_polyline_bound.h"
#include "pipeline/band_fit.h"
#include "pipeline/blend_stage.h"
#include "pipeline/corner_breaks.h"
#include "pipeline/path_tangent.h"
#include "pipeline/subsection_fit.h"

namespace tpfit {
namespace {

struct RangeFitter {
  const RunPlan& plan;
  const FitPipelineOptions& options;
  const CurveFitter& fitter;
  double feed = 0.0;
  SpanFitResult* out = nullptr;

  FittedPiece Piece(FittedPiece::Kind kind, BSplineCurve curve, std::size_t a,
                    std::size_t b) const {
    FittedPiece p;
    p.kind = kind;
    p.curve = std::move(curve);
    p.feed_mm_per_min = feed;
    p.first_point = plan.pre.hbp.reduced_indices[a];
    p.last_point = plan.pre.hbp.reduced_indices[b];
    return p;
  }

  // One C2 fit of points [a, b] inside the band, refined where it leaves it.
  std::optional<BSplineCurve> TryFit(std::size_t a, std::size_t b,
                                     const std::optional<Eigen::Vector3d>& start_tangent,
                                     const std::optional<Eigen::Vector3d>& end_tangent,
                                     std::string* why) {
    const std::vector<Eigen::Vector3d> points(plan.pre.reduced_points.begin() + a,
                                              plan.pre.reduced_points.begin() + b + 1);
    const double tolerance = options.FitToleranceMm();
    const PolylineDistanceField field(points);
    SegmentSampling sampling(points, options.band);
    const int n = static_cast<int>(points.size());
    for (int round = 0;; ++round) {
      FitRequest request;
      request.points = sampling.Samples();
      request.tolerance_mm = tolerance;
      request.start_tangent = start_tangent;
      request.end_tangent = end_tangent;
      request.max_control_points =
          std::max(4, n - 1 + static_cast<int>(sampling.NumAdded()) / 2);
      const FitResult fit = fitter.Fit(request);
      if (!fit.usable || fit.curve.degree < 2) {
        *why = "fit failed (" + fit.message + ")";
        ++out->stats.direct_rejected_fit;
        return std::nullopt;
      }
      const BandDeviation band = MeasureBand(fit.curve, field, tolerance);
      if (band.Within(tolerance)) return fit.curve;
      const bool points_off = band.points_mm > tolerance;
      if (points_off || round >= options.band.max_refinements ||
          !sampling.RefineWhere(fit.curve, band.outside, field)) {
        *why = "off by " + std::to_string(band.points_mm) + " mm (points to curve), " +
               std::to_string(band.path_mm) + " mm (curve to polyline)";
        ++(points_off ? out->stats.direct_rejected_points : out->stats.direct_rejected_path);
        return std::nullopt;
      }
      ++out->stats.band_refinements;
    }
  }

  void FitRange(std::size_t a, std::size_t b, const std::optional<Eigen::Vector3d>& start_tangent,
                const std::optional<Eigen::Vector3d>& end_tangent, int depth) {
    ++out->stats.subsections;
    std::string why = "fewer than 3 points";
    if (b - a >= 2) {
      if (std::optional<BSplineCurve> c = TryFit(a, b, start_tangent, end_tangent, &why)) {
        ++out->stats.cubic_subsections;
        out->pieces.push_back(Piece(FittedPiece::Kind::kSubsection, std::move(*c), a, b));
        return;
      }
      const std::size_t min_points = static_cast<std::size_t>(options.span.min_split_points);
      if (depth < options.span.max_splits && b - a + 1 >= 2 * min_points) {
        --out->stats.subsections;
        ++out->stats.soft_breaks;
        const std::size_t m = a + (b - a) / 2;
        const Eigen::Vector3d t =
            LeastSquaresTangent(plan.pre.reduced_points, m, options.soft_break_tangent_window);
        std::optional<Eigen::Vector3d> mid;
        if (t.squaredNorm() > 0.0) mid = t;
        FitRange(a, m, start_tangent, mid, depth + 1);
        FitRange(m, b, mid, end_tangent, depth + 1);
        return;
      }
    }
    ++out->stats.polyline_subsections;
    const std::vector<Eigen::Vector3d> points(plan.pre.reduced_points.begin() + a,
                                              plan.pre.reduced_points.begin() + b + 1);
    FittedPiece p = Piece(FittedPiece::Kind::kPolyline, PolylineCurve(points), a, b);
    if (b - a >= 2) {
      out->notes.push_back("points " + std::to_string(p.first_point) + "-" +
                           std::to_string(p.last_point) + " kept as G1: span fit " + why);
    }
    out->pieces.push_back(std::move(p));
  }
};

}  // namespace

std::vector<RunPlan::Span> PlanCornerSpans(const PreprocessedRun& pre, const G1Run& run,
                                           const FitPipelineOptions& options) {
  std::vector<std::size_t> feed_changes;
  for (std::size_t i = 0; i < pre.hbp.tags.size(); ++i) {
    if (pre.hbp.tags[i].source == HbpSource::kFeedChange) feed_changes.push_back(i);
  }
  const std::vector<std::size_t> breaks = IdentifyCornerBreaks(
      pre.reduced_points, feed_changes, options.tolerance_mm, options.span.corners);
  std::vector<RunPlan::Span> spans;
  for (std::size_t k = 0; k + 1 < breaks.size(); ++k) {
    RunPlan::Span span;
    span.first_point = breaks[k];
    span.last_point = breaks[k + 1];
    const std::size_t first_original = pre.hbp.reduced_indices[breaks[k]];
    if (first_original < run.feed_mm_per_min.size()) {
      span.feed_mm_per_min = run.feed_mm_per_min[first_original];
    }
    spans.push_back(span);
  }
  return spans;
}

SpanFitResult FitWholeSpan(const RunPlan& plan, const RunPlan::Span& span,
                           const FitPipelineOptions& options, const CurveFitter& fitter) {
  SpanFitResult out;
  RangeFitter f{plan, options, fitter, span.feed_mm_per_min, &out};
  f.FitRange(span.first_point, span.last_point, std::nullopt, std::nullopt, 0);
  return out;
}

}  // namespace tpfit
