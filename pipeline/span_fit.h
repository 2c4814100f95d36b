#pragma once
// The span method (pipeline.method = span, the default): each span between
// real corners (pipeline/corner_breaks.h), run ends and feed changes is
// fitted as ONE C2 cubic through its reduced points, with data samples on
// long segments and knots inserted where the two-sided band fails
// (pipeline/band_fit.h). A span whose fit misses is halved at a shared
// least-squares tangent and each half fitted again, down to max_splits
// levels; the halves are then blended G2 like soft breaks. Pieces that
// still miss stay G1, exactly their points. The paper's subsections,
// smoothing and pre-fit are not used here (pipeline.method = paper keeps
// them).

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <vector>

#include "pipeline/fit_pipeline_options.h"
#include "pipeline/run_fit.h"
#include "solvers/curve_fitter.h"

namespace tpfit {

// The spans of the span method for a preprocessed run: breaks at corners,
// feed changes and run ends (positions into pre.reduced_points).
std::vector<RunPlan::Span> PlanCornerSpans(const PreprocessedRun& pre, const G1Run& run,
                                           const FitPipelineOptions& options);

// The largest discrete curvature 2 sin(theta) / |P_{i+1} - P_{i-1}| at the
// vertices of `points` (the evaluation's estimator on a G01 path).
double MaxVertexCurvature(const std::vector<Eigen::Vector3d>& points);

// The tangents the span's first fit leaves its ends along (span.end_tangents,
// span.leg_min_neighbour_move_ratio); unset where there is none to give.
void SpanEndTangents(const RunPlan& plan, const RunPlan::Span& span,
                     const FitPipelineOptions& options, std::optional<Eigen::Vector3d>* start,
                     std::optional<Eigen::Vector3d>* end);

// Fits span [span.first_point, span.last_point] of the reduced points.
SpanFitResult FitWholeSpan(const RunPlan& plan, const RunPlan::Span& span,
                           const FitPipelineOptions& options, const CurveFitter& fitter);

}  // namespace tpfit
