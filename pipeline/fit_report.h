#pragma once
// The report of a `tpfit fit` run: what was run (options), the tolerance
// certificate, counts and times, per-run statistics and every fallback note.
// JSON schema "tpfit.fit.report", version 1 (documented in README.md), and a
// Markdown summary table for reading.

#include <string>
#include <vector>

#include "evaluation/tolerance_check.h"
#include "pipeline/fit_pipeline_options.h"
#include "pipeline/fit_toolpath.h"

namespace tpfit {

constexpr const char* kFitReportSchema = "tpfit.fit.report";
constexpr int kFitReportSchemaVersion = 2;  // 2: the certificate both ways (path_*), rejections per cause

struct FitReportInput {
  std::string input_file;
  std::string output_file;
  std::string dialect;
  std::string software_version;
  std::string options_json;  // every effective option (experiments/fit_option_table.h)
  double tolerance_mm = 0.0;
  const ToolPathFitResult* fit = nullptr;
  std::vector<ToleranceCheck> run_checks;  // one per run (unfitted runs: 0 points)
  std::vector<bool> run_replaced;          // false: passed through verbatim
  ToleranceCheck total_check;
  bool violations_allowed = false;
  std::size_t input_g1_moves = 0;
  std::size_t output_lines = 0;             // replacement lines written
  // Summary documents of the input and output evaluation (JSON text, may be
  // empty when not evaluated).
  std::string input_evaluation_json;
  std::string output_evaluation_json;
};

std::string FitReportJson(const FitReportInput& report);

// "| quantity | input | output |" rows for README and results folders.
std::string FitSummaryMarkdown(const FitReportInput& report, double input_cycle_time_s,
                               double output_cycle_time_s, double input_max_curvature,
                               double output_max_curvature);

}  // namespace tpfit
