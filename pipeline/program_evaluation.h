#pragma once
// The before/after evaluation of a fitted program, one definition for
// `tpfit fit --out` and the sweeps' fit stage: input and output are judged
// on every run of the program, so the input's numbers are those of `tpfit
// eval FILE` whatever the fit did (its method, options, or which runs it
// replaced). A replaced run is its fitted pieces on the output side; a run
// passed through is its own G1 moves on both sides.
//
// Shape corners (paper section 4: the hard breaks): on the input, the
// paper's identification at its default options (fixed, so they do not
// move with the fit's options); on the output, where it really breaks: the
// fit's own hard breaks on a replaced run (kept exactly by the pieces), the
// input's corners on a run passed through.

#include <cstddef>
#include <vector>

#include "evaluation/path_evaluation.h"
#include "pipeline/fit_pipeline_options.h"
#include "pipeline/fit_toolpath.h"
#include "toolpath/spline_piece.h"
#include "toolpath/toolpath.h"

namespace tpfit {

// Per run of `path`: indices into its points_mm.
std::vector<std::vector<std::size_t>> InputShapeCorners(const ToolPath& path, int threads);

// A run passed through unchanged, as degree-1 pieces (one per stretch of
// equal feed, repeated points left out).
std::vector<SplinePiece> PassThroughPieces(const G1Run& run, std::size_t run_index);

struct ProgramEvaluation {
  PathEvaluation before;  // the input program
  PathEvaluation after;   // the output, at the input's station spacing
  std::size_t replaced_runs = 0;
};

// The output side alone, judged against `before`, the input's evaluation
// with `input_corners` (InputShapeCorners; EvaluateFittedProgram makes both):
// for callers that judge several fits of one input against it.
PathEvaluation EvaluateFittedOutput(const ToolPath& toolpath, const ToolPathFitResult& fit,
                                    const std::vector<bool>& replaced,
                                    const FitPipelineOptions& options,
                                    const std::vector<std::vector<std::size_t>>& input_corners,
                                    const PathEvaluation& before);

// `replaced[r]` says whether run r of `toolpath` is replaced by
// fit.runs[r].pieces (fit.runs and replaced have one entry a run).
ProgramEvaluation EvaluateFittedProgram(const ToolPath& toolpath, const ToolPathFitResult& fit,
                                        const std::vector<bool>& replaced,
                                        const FitPipelineOptions& options);

}  // namespace tpfit
