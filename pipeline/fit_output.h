#pragma once
// Turns the fitted pieces of each run into G-code lines in the chosen
// dialect and builds the geometry the machine will actually follow (for the
// g1 dialect, the printed chord polyline; otherwise the splines with their
// printed control points), on which the tolerance certificate is computed.

#include <string>
#include <vector>

#include "evaluation/tolerance_check.h"
#include "io/dialects/spline_dialect.h"
#include "io/program.h"
#include "pipeline/fit_pipeline_options.h"
#include "pipeline/run_fit.h"

namespace tpfit {

struct RunOutput {
  std::vector<std::string> lines;            // replacement text for the run
  std::vector<BSplineCurve> output_geometry;  // what the lines describe, in order
  ToleranceCheck check;                      // every original run point vs output_geometry
};

// The dialect options for `program` (its units) with the g1 chord tolerance
// taken from the pipeline's chord share, less the printing round-off.
[[nodiscard]] Status MakeDialectOptions(const Program& program, const FitPipelineOptions& options,
                                        SplineDialect dialect, int coordinate_decimals,
                                        SplineDialectOptions* out);

// Largest distance printing moves a point of a spline written in `dialect`
// (mm): half a unit of the last decimal on each axis for a point, and for
// the control points of a BSPLINE or NURBS block (its basis functions sum
// to one); sinumerik_poly rounds end points and coefficients, at most
// kSinumerikPolyRoundingFactor times that. In another unit system a run may
// round coarser, hence callers keep a margin.
double SplinePrintingErrorMm(SplineDialect dialect, const GcodeFormat& format);

// Whether a fitted run replaces its G1 blocks: it has at least one fitted
// piece (a spline of degree >= 2, any fitter's, or a straight span written
// as one move) and at least `min_run_moves` moves.
// Otherwise it passes through unchanged.
bool ShouldReplaceRun(const RunFitResult& fit, const G1Run& run, int min_run_moves);

// Lines of written G-code that command motion: an axis word X, Y or Z, or
// a polynomial PO[X], PO[Y] or PO[Z], outside comments (a BSPLINE control
// point, a POLY span, a G1 move, a NURBS block).
std::size_t CountMotionLines(const std::vector<std::string>& lines);

// Writes the pieces of run `run_index`; polyline pieces (degree 1) always go
// out as G1 moves (exactly their points), cubic pieces in the dialect.
[[nodiscard]] Status BuildRunOutput(const Program& program, std::size_t run_index,
                                    const RunFitResult& fit, const FitPipelineOptions& options,
                                    const SplineDialectOptions& dialect, RunOutput* out);

}  // namespace tpfit
