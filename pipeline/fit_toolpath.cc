#include "pipeline/fit_toolpath.h"

#include <glog/logging.h>

#include <algorithm>
#include <chrono>
#include <mutex>

#include "base/parallel_for.h"
#include "pipeline/fitter_factory.h"

namespace tpfit {

ToolPathFitResult FitToolPath(const ToolPath& toolpath, const FitPipelineOptions& options,
                              const FitProgressFn& progress) {
  std::string why;
  DCHECK(options.IsValid(&why)) << why;  // validated at the boundary
  const auto t0 = std::chrono::steady_clock::now();
  const std::unique_ptr<CurveFitter> fitter = MakeFitter(options.fitter, options.C2FitOptions());
  CHECK(fitter != nullptr) << "fitter " << options.fitter << " is not built in";
  const std::size_t num_runs = toolpath.runs.size();

  std::vector<RunPlan> plans(num_runs);
  ParallelFor(num_runs, options.threads,
              [&](std::size_t r) { plans[r] = PlanRun(toolpath.runs[r], options); });

  // Every span of every run is one work item.
  std::vector<std::pair<std::size_t, std::size_t>> items;
  for (std::size_t r = 0; r < num_runs; ++r) {
    for (std::size_t s = 0; s < plans[r].spans.size(); ++s) items.push_back({r, s});
  }
  std::vector<std::vector<SpanFitResult>> spans(num_runs);
  for (std::size_t r = 0; r < num_runs; ++r) spans[r].resize(plans[r].spans.size());
  std::mutex progress_mutex;
  std::size_t done = 0;
  ParallelFor(items.size(), options.threads, [&](std::size_t i) {
    const auto [r, s] = items[i];
    spans[r][s] = FitSpan(toolpath.runs[r], plans[r], s, options, *fitter);
    if (progress) {
      std::lock_guard<std::mutex> lock(progress_mutex);
      progress(++done, items.size());
    }
  });

  ToolPathFitResult result;
  result.runs.resize(num_runs);
  for (std::size_t r = 0; r < num_runs; ++r) {
    result.runs[r] = AssembleRun(toolpath.runs[r], plans[r], std::move(spans[r]));
    AccumulateStats(result.runs[r].stats, &result.totals);
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace tpfit
