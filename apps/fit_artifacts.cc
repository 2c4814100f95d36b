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
  std::vector<SplinePiece> pieces;
  std::vector<SourceBlockRange> sources;
  for (std::size_t r = 0; r < fit.runs.size(); ++r) {
    if (!report->run_replaced[r]) continue;
    for (const FittedPiece& p : fit.runs[r].pieces) {
      pieces.push_back({p.curve, p.feed_mm_per_min, replaced.runs.size()});
      sources.push_back({toolpath.runs[r].first_block, toolpath.runs[r].last_block});
    }
    replaced.runs.push_back(toolpath.runs[r]);
  }
  std::cerr << "tpfit fit: evaluating input and output (" << replaced.runs.size()
            << " fitted runs)\n";
  const PathEvaluation before = EvaluateToolPath(replaced, eval_options, limits);
  const PathEvaluation after =
      EvaluateSplinePath(pieces, eval_options, limits, toolpath.source_name);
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
  const std::string md =
      FitSummaryMarkdown(*report, before.total.cycle_time_s, after.total.cycle_time_s,
                         before.total.max_curvature_per_mm, after.total.max_curvature_per_mm);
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
