#include "apps/fit_artifacts.h"

#include <iostream>

#include "base/atomic_file.h"
#include "base/plot_runner.h"
#include "evaluation/evaluation_writer.h"
#include "evaluation/path_evaluation.h"
#include "io/dialects/spline_json.h"
#include "pipeline/program_evaluation.h"

namespace tpfit::apps {

Status WriteFitArtifacts(const Program& program, const ToolPathFitResult& fit,
                         const FitPipelineOptions& options, FitReportInput* report,
                         const std::string& directory, bool figures) {
  if (Status s = MakeDirectories(directory); !s.ok()) return s;
  const ToolPath& toolpath = program.toolpath;
  // The pieces of the replaced runs for splines.json, with their blocks.
  std::vector<SplinePiece> pieces;
  std::vector<SourceBlockRange> sources;
  for (std::size_t r = 0; r < fit.runs.size(); ++r) {
    if (!report->run_replaced[r]) continue;
    for (const FittedPiece& p : fit.runs[r].pieces) {
      pieces.push_back({p.curve, p.feed_mm_per_min, r});
      sources.push_back({toolpath.runs[r].first_block, toolpath.runs[r].last_block});
    }
  }
  std::cerr << "tpfit fit: evaluating input and output (" << fit.runs.size() << " runs)\n";
  const ProgramEvaluation evaluation =
      EvaluateFittedProgram(toolpath, fit, report->run_replaced, options);
  const PathEvaluation& before = evaluation.before;
  const PathEvaluation& after = evaluation.after;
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
