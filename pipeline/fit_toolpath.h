#pragma once
// Fits every G1 run of a tool path. Runs are preprocessed in parallel, then
// all hard-break spans of all runs are fitted in parallel (they are
// independent until blending, which stays inside a span), then assembled in
// path order. Work is handed out by index and results stored by index, so
// the output does not depend on the thread count.

#include <functional>
#include <vector>

#include "pipeline/fit_pipeline_options.h"
#include "pipeline/run_fit.h"
#include "toolpath/toolpath.h"

namespace tpfit {

struct ToolPathFitResult {
  std::vector<RunFitResult> runs;  // one per ToolPath::runs entry
  RunFitStats totals;
  double seconds = 0.0;  // wall time
};

// Called with (done, total) work items, from worker threads (serialised).
using FitProgressFn = std::function<void(std::size_t done, std::size_t total)>;

// `options` must be valid (CHECKed). `runs` selects which runs to fit (all
// when empty).
ToolPathFitResult FitToolPath(const ToolPath& toolpath, const FitPipelineOptions& options,
                              const FitProgressFn& progress = nullptr);

}  // namespace tpfit
