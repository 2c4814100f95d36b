#include "apps/fit_artifacts.h"

#include <iostream>

#include "apps/shape_corners.h"
#include "base/atomic_file.h"
#include "base/plot_runner.h"
#include "evaluation/evaluation_writer.h"
#include "evaluation/path_evaluation.h"
#include "io/dialects/spline_json.h"
#include "pipeline/subsection_fit.h"

namespace tpfit::apps {
namespace {

// A run passed through unchanged, as degree-1 pieces (one per stretch of
// equal feed, repeated points left out): what the output does there.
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
    if (!(f > 0.0)) continue;  // no feed, no cut to judge (a reader error elsewhere)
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

}  // namespace

Status WriteFitArtifacts(const Program& program, const ToolPathFitResult& fit,
                         const FitPipelineOptions& options, FitReportInput* report,
                         const std::string& directory, bool figures) {
  if (Status s = MakeDirectories(directory); !s.ok()) return s;
  const ToolPath& toolpath = program.toolpath;
  const EvaluationOptions eval_options = options.EvaluationFor();
  const MachineLimits& limits = options.machine;

  // Input and output are evaluated on every run of the program, so the
  // input's numbers are those of `tpfit eval FILE` whatever the fit did: a
  // replaced run is its pieces on the output side, a run passed through is
  // its own G1 moves on both. The input's shape corners are fixed
  // (apps/shape_corners.h); the output's are where it really breaks: the
  // fit's hard breaks on a replaced run (kept exactly by the pieces), the
  // input's corners on a run passed through.
  const std::vector<std::vector<std::size_t>> input_corners =
      InputShapeCorners(toolpath, options.threads);
  std::vector<SplinePiece> pieces;
  std::vector<SourceBlockRange> sources;  // of the replaced runs' pieces (splines.json)
  std::vector<SplinePiece> output_pieces;
  std::vector<std::vector<Eigen::Vector3d>> output_corners;
  std::size_t replaced_runs = 0;
  for (std::size_t r = 0; r < fit.runs.size(); ++r) {
    const G1Run& run = toolpath.runs[r];
    std::vector<Eigen::Vector3d> corners;
    if (report->run_replaced[r]) {
      ++replaced_runs;
      for (const FittedPiece& p : fit.runs[r].pieces) {
        pieces.push_back({p.curve, p.feed_mm_per_min, r});
        sources.push_back({run.first_block, run.last_block});
        output_pieces.push_back(pieces.back());
      }
      for (std::size_t i : fit.runs[r].hbp_indices) corners.push_back(run.points_mm[i]);
    } else {
      const std::vector<SplinePiece> same = PassThroughPieces(run, r);
      if (same.empty()) continue;
      output_pieces.insert(output_pieces.end(), same.begin(), same.end());
      for (std::size_t i : input_corners[r]) corners.push_back(run.points_mm[i]);
    }
    output_corners.push_back(std::move(corners));
  }
  std::cerr << "tpfit fit: evaluating input and output (" << fit.runs.size() << " runs, "
            << replaced_runs << " replaced)\n";
  const PathEvaluation before = EvaluateToolPath(toolpath, eval_options, limits, &input_corners);
  // The output is seen at the input's station spacing.
  EvaluationOptions output_options = eval_options;
  output_options.station_spacing_mm = before.station_spacing_mm;
  const PathEvaluation after = EvaluateSplinePath(output_pieces, output_options, limits,
                                                  toolpath.source_name, nullptr, &output_corners);
  if (Status s = WriteEvaluationOutputs(before, directory + "/input"); !s.ok()) return s;
  if (Status s = WriteEvaluationOutputs(after, directory + "/output"); !s.ok()) return s;
  report->input_evaluation_json = EvaluationSummaryJson(before);
  report->output_evaluation_json = EvaluationSummaryJson(after);

  if (Status s = WriteFileAtomically(directory + "/fit.json", FitReportJson(*report)); !s.ok()) {
    return s;
  }
  if (Status s = WriteFileAtomically(directory + "/splines.json",
                                     SplinePiecesToJson(pieces, sources, program.units));
      !s.ok()) {
    return s;
  }
  const std::string md = FitSummaryMarkdown(*report, before, after);
  if (Status s = WriteFileAtomically(directory + "/summary.md", md); !s.ok()) return s;
  if (figures) {
    if (Status s = RunPlotScript(std::string(TPFIT_SCRIPTS_DIR) + "/plot_fit.py",
                                 {directory + "/input/points.csv", directory + "/output/points.csv",
                                  directory + "/curvature_before_after"});
        !s.ok()) {
      return s;
    }
  }
  return Status::Ok();
}

}  // namespace tpfit::apps
