#include "pipeline/streaming_fit.h"

#include <glog/logging.h>

#include <chrono>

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
  for (std::size_t w = 0; w < fit.runs.size(); ++w) {
    const std::size_t r = first + w;
    RunFitResult& run_fit = fit.runs[w];
    for (const std::string& note : run_fit.notes) {
      result->notes.push_back("run " + std::to_string(r) + ": " + note);
    }
    bool any_cubic = false;
    for (const FittedPiece& p : run_fit.pieces) any_cubic |= p.curve.degree >= 2;
    const bool replace =
        any_cubic && program.toolpath.runs[r].num_moves() >=
                         static_cast<std::size_t>(windowed.min_run_moves);
    result->run_replaced[r] = replace;
    result->run_checks[r] = ToleranceCheck{options.tolerance_mm};
    if (!replace) continue;
    RunOutput out;
    if (Status s = BuildRunOutput(program, r, run_fit, options, dialect, &out); !s.ok()) return s;
    run_fit = RunFitResult();  // release the pieces as soon as they are written
    result->run_checks[r] = out.check;
    MergeToleranceCheck(out.check, &result->total_check);
    result->output_lines += out.lines.size();
    result->replacements[r] = std::move(out.lines);
  }
  ++result->windows;
  return Status::Ok();
}

}  // namespace

Status FitProgramInWindows(const Program& program, const FitPipelineOptions& options,
                           const SplineDialectOptions& dialect,
                           const WindowedFitOptions& windowed, WindowedFitResult* result) {
  std::string why;
  CHECK(options.IsValid(&why)) << why;
  CHECK(windowed.IsValid(&why)) << why;
  const auto t0 = std::chrono::steady_clock::now();
  *result = WindowedFitResult();
  const std::vector<G1Run>& runs = program.toolpath.runs;
  result->run_replaced.assign(runs.size(), false);
  result->run_checks.assign(runs.size(), ToleranceCheck{options.tolerance_mm});
  result->total_check.tolerance_mm = options.tolerance_mm;
  std::size_t first = 0;
  std::size_t points = 0;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    points += runs[r].points_mm.size();
    const bool full = windowed.window_points > 0 && points >= windowed.window_points;
    if (full || r + 1 == runs.size()) {
      if (Status s = FitWindow(program, first, r + 1, options, dialect, windowed, result);
          !s.ok()) {
        return s;
      }
      first = r + 1;
      points = 0;
    }
  }
  result->seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return Status::Ok();
}

}  // namespace tpfit
