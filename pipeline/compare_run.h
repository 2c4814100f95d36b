#pragma once
// `tpfit compare`: every method on the same input, the same subsections and
// the same checks. Each G1 run is preprocessed ONCE (PlanRun: hard breaks,
// subsections, smoothing); then, per method, every hard-break span is fitted
// with that method as the C2 fitter (FitSpan), assembled, written out
// (BuildRunOutput), certified by the independent tolerance check and
// evaluated against the same runs of the input (EvaluateFittedProgram: the
// input's stations and C2 bar), exactly as `tpfit fit` does for one method.
// A method whose fitter fails on a subsection takes the pipeline's fallback
// (direct fit, then G1 polyline); its failures are counted, never fatal.

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "base/status.h"
#include "evaluation/path_evaluation.h"
#include "evaluation/tolerance_check.h"
#include "io/program.h"
#include "pipeline/fit_pipeline_options.h"
#include "pipeline/fit_toolpath.h"
#include "solvers/curve_fitter.h"

namespace tpfit {

struct CompareOptions {
  // Fit repeats per method; the reported fit time is their median (s).
  int repeats = 3;
  // Compare only the first max_runs G1 runs of the file (0: all runs).
  std::size_t max_runs = 0;
  // G1 runs with fewer moves are left out of the comparison (as `tpfit fit`
  // passes them through unchanged), count.
  int min_run_moves = 3;
  bool IsValid(std::string* why) const;
};

// One method under comparison: a table name and the C2 fitter it uses.
struct CompareMethod {
  std::string name;
  std::shared_ptr<const CurveFitter> fitter;
};

// Methods by name through pipeline/fitter_factory.h; InvalidInput naming the
// first unknown one.
[[nodiscard]] Status MakeCompareMethods(const std::vector<std::string>& names,
                                        const FitPipelineOptions& options,
                                        std::vector<CompareMethod>* methods);

struct MethodComparison {
  std::string method;
  ToolPathFitResult fit;         // of the last repeat (compared runs only)
  std::vector<double> fit_seconds;  // wall time of each repeat (fits + blends)
  double median_fit_seconds = 0.0;
  ToleranceCheck check;          // every original point of the compared runs
  PathMetrics metrics;           // of the compared runs' pieces, judged as `tpfit fit` does
  PathEvaluation evaluation;     // (EvaluateFittedProgram's `after`)
  // Fitter calls (per repeat; up to two per subsection: smoothed, then
  // direct) whose result the pipeline could not use, and the distinct
  // messages given.
  std::size_t failed_fit_calls = 0;
  std::vector<std::string> failure_messages;
};

struct ComparisonResult {
  std::string source_name;
  std::size_t runs_in_file = 0;
  std::size_t max_runs = 0;                // the slice asked for (0: whole file)
  FitMethod fit_method = FitMethod::kSpan;  // the pipeline every fitter ran in
  std::vector<std::size_t> compared_runs;  // ToolPath::runs indices
  std::size_t input_points = 0;            // over compared runs
  std::size_t subsections = 0;             // the shared subsections
  double preprocess_seconds = 0.0;         // the one shared preprocessing, wall
  // The compared runs as G01 (EvaluateFittedProgram's `before`): every
  // method's evaluation uses its station spacing, CAM tolerance and C2 bars.
  PathEvaluation input_evaluation;
  std::vector<MethodComparison> methods;   // in the order asked
};

// `options` and `compare_options` must be valid (CHECKed).
[[nodiscard]] Status RunComparison(const Program& program, const FitPipelineOptions& options,
                                   const CompareOptions& compare_options,
                                   const std::vector<CompareMethod>& methods,
                                   ComparisonResult* result);

// Median of a non-empty list.
double Median(std::vector<double> values);

}  // namespace tpfit
