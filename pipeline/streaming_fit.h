#pragma once
// Fit, output and certificate of a whole program in bounded windows of G1
// runs: runs are taken in path order until a window holds window_points
// G1 points (a run is never split), the window is fitted in parallel
// (FitToolPath), each of its runs is turned into dialect lines and checked
// against the tolerance (BuildRunOutput, in parallel over the window's
// runs), and only the lines and the checks are kept: the plans, span
// results, pieces and output geometry of a window are released before the
// next one starts. The result does not depend on the window size (runs
// are independent; tested).
//
// What stays in memory for the whole program: the Program (its text and
// blocks) and the replacement lines of every run, which the writer needs.

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "base/status.h"
#include "evaluation/tolerance_check.h"
#include "io/dialects/spline_dialect.h"
#include "io/gcode_writer.h"
#include "io/program.h"
#include "pipeline/fit_pipeline_options.h"
#include "pipeline/fit_toolpath.h"
#include "pipeline/run_fit.h"

namespace tpfit {

struct WindowedFitOptions {
  // G1 points (moves + 1 per run) after which a window is closed; a run
  // longer than this is a window of its own. 0: one window for everything.
  std::size_t window_points = 50000;
  // Runs with fewer G1 moves than this pass through unchanged (count).
  int min_run_moves = 3;
  // Keep every run's RunFitResult (pieces, notes, stats) in
  // WindowedFitResult::run_fits, for reports and the evaluation; memory
  // then grows with the file again.
  bool keep_run_fits = false;
  // In a spline dialect, a run whose written output would have more motion
  // blocks than the run has G1 moves passes through unchanged: a controller
  // gains nothing from more blocks for the same stretch (below the file's
  // own CAM tolerance most pieces stay G1 and the splines cost one block per
  // control point, or per knot span in sinumerik_poly). The fit's totals
  // still count that run's pieces.
  bool keep_input_when_output_longer = true;
  bool IsValid(std::string* why) const;
};

struct WindowedFitResult {
  RunLineReplacements replacements;   // replaced runs only
  std::vector<bool> run_replaced;     // per run of the program
  std::vector<ToleranceCheck> run_checks;  // per run (empty check if not replaced)
  ToleranceCheck total_check;         // over every replaced run
  RunFitStats totals;
  std::vector<std::string> notes;     // "run R: ..." fallbacks and failures
  std::vector<RunFitResult> run_fits;  // per run when keep_run_fits, else empty
  std::size_t windows = 0;
  std::size_t output_lines = 0;
  double seconds = 0.0;               // wall time
};

// `options` and `windowed` must be valid (CHECKed). Errors come from the
// dialect writer.
// `progress`, if set, is called after every window with (G1 points done,
// G1 points in all runs).
[[nodiscard]] Status FitProgramInWindows(
    const Program& program, const FitPipelineOptions& options,
    const SplineDialectOptions& dialect, const WindowedFitOptions& windowed,
    WindowedFitResult* result, const FitProgressFn& progress = nullptr);

}  // namespace tpfit
