#include "pipeline/streaming_fit.h"

#include <glog/logging.h>

#include <chrono>

#include "base/parallel_for.h"
#include "pipeline/fit_output.h"
#include "pipeline/fit_toolpath.h"

namespace tpfit {

bool WindowedFitOptions::IsValid(std::string* why) const {
  if (min_run_moves < 0) {
    if (why != nullptr) *why = "min_run_moves < 0";
    return false;
  }
  return true;
}

namespace {

// Fits runs [first, last) of `program` and folds their output into `result`.
Status FitWindow(const Program& program, std::size_t first, std::size_t last,
                 const FitPipelineOptions& options, const SplineDialectOptions& dialect,
                 const WindowedFitOptions& windowed, WindowedFitResult* result) {
  ToolPath window;
  window.source_name = program.toolpath.source_name;
  window.runs.assign(program.toolpath.runs.begin() + first, program.toolpath.runs.begin() + last);
  ToolPathFitResult fit = FitToolPath(window, options);
  window.runs.clear();
  AccumulateStats(fit.totals, &result->totals);
  const std::size_t count = fit.runs.size();
  std::vector<char> replace(count, 0);
  for (std::size_t w = 0; w < count; ++w) {
    replace[w] = ShouldReplaceRun(fit.runs[w], program.toolpath.runs[first + w],
                                  windowed.min_run_moves);
  }
  // Outputs and certificates in parallel; folded in run order below.
  std::vector<RunOutput> outputs(count);
  std::vector<Status> statuses(count);
  ParallelFor(count, options.threads, [&](std::size_t w) {
    if (!replace[w]) return;
    statuses[w] = BuildRunOutput(program, first + w, fit.runs[w], options, dialect, &outputs[w]);
    if (statuses[w].ok() && windowed.keep_input_when_output_longer &&
        dialect.dialect != SplineDialect::kG1) {
      const std::size_t moves = program.toolpath.runs[first + w].num_moves();
      const std::size_t blocks = CountMotionLines(outputs[w].lines);
      if (blocks > moves) {
        replace[w] = 0;
        fit.runs[w].notes.push_back("passed through: " + std::to_string(blocks) +
                                    " output blocks for " + std::to_string(moves) + " G1 moves");
        outputs[w] = RunOutput();
      }
    }
    // Release the pieces as soon as they are written, unless kept.
    if (!windowed.keep_run_fits) std::vector<FittedPiece>().swap(fit.runs[w].pieces);
  });
  for (std::size_t w = 0; w < count; ++w) {
    const std::size_t r = first + w;
    for (const std::string& note : fit.runs[w].notes) {
      result->notes.push_back("run " + std::to_string(r) + ": " + note);
    }
    if (windowed.keep_run_fits) result->run_fits[r] = std::move(fit.runs[w]);
    result->run_replaced[r] = replace[w] != 0;
    result->run_checks[r] = ToleranceCheck{options.tolerance_mm};
    if (!replace[w]) continue;
    if (!statuses[w].ok()) return statuses[w];
    result->run_checks[r] = outputs[w].check;
    MergeToleranceCheck(outputs[w].check, &result->total_check);
    result->output_lines += outputs[w].lines.size();
    result->replacements[r] = std::move(outputs[w].lines);
  }
  ++result->windows;
  return Status::Ok();
}

}  // namespace

Status FitProgramInWindows(const Program& program, const FitPipelineOptions& options,
                           const SplineDialectOptions& dialect,
                           const WindowedFitOptions& windowed, WindowedFitResult* result,
                           const FitProgressFn& progress) {
  std::string why;
  DCHECK(options.IsValid(&why)) << why;   // validated at the boundary
  DCHECK(windowed.IsValid(&why)) << why;  // validated at the boundary
  const auto t0 = std::chrono::steady_clock::now();
  *result = WindowedFitResult();
  const std::vector<G1Run>& runs = program.toolpath.runs;
  result->run_replaced.assign(runs.size(), false);
  result->run_checks.assign(runs.size(), ToleranceCheck{options.tolerance_mm});
  if (windowed.keep_run_fits) result->run_fits.resize(runs.size());
  result->total_check.tolerance_mm = options.tolerance_mm;
  std::size_t total_points = 0;
  for (const G1Run& run : runs) total_points += run.points_mm.size();
  std::size_t first = 0;
  std::size_t points = 0;
  std::size_t done = 0;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    points += runs[r].points_mm.size();
    done += runs[r].points_mm.size();
    const bool full = windowed.window_points > 0 && points >= windowed.window_points;
    if (full || r + 1 == runs.size()) {
      if (Status s = FitWindow(program, first, r + 1, options, dialect, windowed, result);
          !s.ok()) {
        return s;
      }
      first = r + 1;
      points = 0;
      if (progress) progress(done, total_points);
    }
  }
  result->seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return Status::Ok();
}

}  // namespace tpfit
