#pragma once
// The --out folder of `tpfit fit`: the report (fit.json, summary.md), the
// splines (splines.json), the evaluation of input and output
// (input/, output/: summary.json + points.csv) and the before/after figures.

#include <string>

#include "base/status.h"
#include "io/program.h"
#include "pipeline/fit_report.h"
#include "pipeline/fit_toolpath.h"

namespace tpfit::apps {

// Fills report->input_evaluation_json / output_evaluation_json on the way.
[[nodiscard]] Status WriteFitArtifacts(const Program& program, const ToolPathFitResult& fit,
                                       const FitPipelineOptions& options, FitReportInput* report,
                                       const std::string& directory, bool figures);

}  // namespace tpfit::apps
