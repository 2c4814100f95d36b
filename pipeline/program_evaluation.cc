#include "pipeline/program_evaluation.h"

#include <glog/logging.h>

#include "base/parallel_for.h"
#include "pipeline/hbp_identification.h"
#include "pipeline/subsection_fit.h"

namespace tpfit {

std::vector<std::vector<std::size_t>> InputShapeCorners(const ToolPath& path, int threads) {
  const HbpOptions hbp = FitPipelineOptions().preprocess.hbp;
  std::vector<std::vector<std::size_t>> out(path.runs.size());
  ParallelFor(path.runs.size(), threads, [&](std::size_t r) {
    const G1Run& run = path.runs[r];
    if (run.points_mm.empty()) return;
    const bool feeds = run.feed_mm_per_min.size() + 1 == run.points_mm.size();
    out[r] = IdentifyHardBreaks(run.points_mm, feeds ? run.feed_mm_per_min : std::vector<double>(),
                                hbp)
                 .hbp_indices;
  });
  return out;
}

std::vector<SplinePiece> PassThroughPieces(const G1Run& run, std::size_t run_index) {
  std::vector<SplinePiece> out;
  std::vector<Eigen::Vector3d> points;
  double feed = 0.0;
  auto flush = [&]() {
    if (points.size() >= 2) out.push_back({PolylineCurve(points), feed, run_index});
    points.clear();
  };
  for (std::size_t k = 0; k + 1 < run.points_mm.size(); ++k) {
    const double f = k < run.feed_mm_per_min.size() ? run.feed_mm_per_min[k] : 0.0;
    if (!(f > 0.0)) continue;  // no feed, no cut to judge (the reader refuses it elsewhere)
    if (f != feed && !points.empty()) {
      const Eigen::Vector3d last = points.back();
      flush();
      points.push_back(last);
    }
    feed = f;
    if (points.empty()) points.push_back(run.points_mm[k]);
    if (run.points_mm[k + 1] != points.back()) points.push_back(run.points_mm[k + 1]);
  }
  flush();
  return out;
}

PathEvaluation EvaluateFittedOutput(const ToolPath& toolpath, const ToolPathFitResult& fit,
                                    const std::vector<bool>& replaced,
                                    const FitPipelineOptions& options,
                                    const std::vector<std::vector<std::size_t>>& input_corners,
                                    const PathEvaluation& before) {
  CHECK_EQ(fit.runs.size(), toolpath.runs.size());
  CHECK_EQ(replaced.size(), toolpath.runs.size());
  CHECK_EQ(input_corners.size(), toolpath.runs.size());
  std::vector<SplinePiece> pieces;
  std::vector<std::vector<Eigen::Vector3d>> output_corners;
  for (std::size_t r = 0; r < fit.runs.size(); ++r) {
    const G1Run& run = toolpath.runs[r];
    std::vector<Eigen::Vector3d> corners;
    if (replaced[r]) {
      for (const FittedPiece& p : fit.runs[r].pieces) {
        pieces.push_back({p.curve, p.feed_mm_per_min, r});
      }
      for (std::size_t i : fit.runs[r].hbp_indices) corners.push_back(run.points_mm[i]);
    } else {
      const std::vector<SplinePiece> same = PassThroughPieces(run, r);
      if (same.empty()) continue;
      pieces.insert(pieces.end(), same.begin(), same.end());
      for (std::size_t i : input_corners[r]) corners.push_back(run.points_mm[i]);
    }
    output_corners.push_back(std::move(corners));
  }
  EvaluationOptions output_options = options.EvaluationFor();
  output_options.station_spacing_mm = before.station_spacing_mm;
  output_options.station_chordal_tolerance_mm = before.station_chordal_tolerance_mm;
  return EvaluateSplinePath(pieces, output_options, options.machine, toolpath.source_name,
                            nullptr, &output_corners, &before);
}

ProgramEvaluation EvaluateFittedProgram(const ToolPath& toolpath, const ToolPathFitResult& fit,
                                        const std::vector<bool>& replaced,
                                        const FitPipelineOptions& options) {
  const std::vector<std::vector<std::size_t>> input_corners =
      InputShapeCorners(toolpath, options.threads);
  ProgramEvaluation out;
  out.before = EvaluateToolPath(toolpath, options.EvaluationFor(), options.machine, &input_corners);
  out.after = EvaluateFittedOutput(toolpath, fit, replaced, options, input_corners, out.before);
  for (bool r : replaced) out.replaced_runs += r ? 1 : 0;
  return out;
}

}  // namespace tpfit
