#include "apps/fit_artifacts.h"

#include <iostream>

#include "base/atomic_file.h"
#include "base/plot_runner.h"
#include "evaluation/evaluation_writer.h"
#include "evaluation/path_evaluation.h"
#include "io/dialects/spline_json.h"

namespace tpfit::apps {

Status WriteFitArtifacts(const Program& program, const ToolPathFitResult& fit,
                         const FitPipelineOptions& options, FitReportInput* report,
                         const std::string& directory, bool figures) {
  if (Status s = MakeDirectories(directory); !s.ok()) return s;
  const ToolPath& toolpath = program.toolpath;
  EvaluationOptions eval_options;
  eval_options.tolerance_mm = options.tolerance_mm;
  eval_options.threads = options.threads;
  const MachineLimits limits;

  // Input and output are evaluated on the same runs: the replaced ones (runs
  // passed through unchanged are the same before and after). Run k of both
  // evaluations is the k-th replaced run.
  ToolPath replaced;
  replaced.source_name = toolpath.source_name;
  // The hard breaks are the shape corners of both sides: by index on the
  // input, by position (kept exactly by the pieces) on the output.
  std::vector<SplinePiece> pieces;
  std::vector<SourceBlockRange> sources;
  std::vector<std::vector<std::size_t>> input_corners;
  std::vector<std::vector<Eigen::Vector3d>> output_corners;
  for (std::size_t r = 0; r < fit.runs.size(); ++r) {
    if (!report->run_replaced[r]) continue;
    for (const FittedPiece& p : fit.runs[r].pieces) {
      pieces.push_back({p.curve, p.feed_mm_per_min, replaced.runs.size()});
      sources.push_back({toolpath.runs[r].first_block, toolpath.runs[r].last_block});
    }
    input_corners.push_back(fit.runs[r].hbp_indices);
    output_corners.emplace_back();
    for (std::size_t i : fit.runs[r].hbp_indices) {
      output_corners.back().push_back(toolpath.runs[r].points_mm[i]);
    }
    replaced.runs.push_back(toolpath.runs[r]);
  }
  std::cerr << "tpfit fit: evaluating input and output (" << replaced.runs.size()
            << " fitted runs)\n";
  const PathEvaluation before = EvaluateToolPath(replaced, eval_options, limits, &input_corners);
  // The output is seen at the input's station spacing.
  EvaluationOptions output_options = eval_options;
  output_options.station_spacing_mm = before.station_spacing_mm;
  const PathEvaluation after = EvaluateSplinePath(pieces, output_options, limits,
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
