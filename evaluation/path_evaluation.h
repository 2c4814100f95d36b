#pragma once
// Tool-path quality evaluation of a whole path (paper section 4): the G01
// runs of a ToolPath (finite differences after point reduction) or a list of
// B-spline pieces (analytic, densely sampled). Both give a PathEvaluation
// that evaluation_writer.h writes as summary.json + points.csv.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "evaluation/cycle_time.h"
#include "evaluation/differential_samples.h"
#include "evaluation/evaluation_options.h"
#include "evaluation/features.h"
#include "evaluation/path_metrics.h"
#include "evaluation/spline_differentials.h"
#include "geometry/bspline_curve.h"
#include "toolpath/spline_piece.h"
#include "toolpath/toolpath.h"

namespace tpfit {

struct EvaluatedRun {
  std::size_t run_index = 0;
  DifferentialSamples samples;
  std::vector<std::uint8_t> flags;    // FeatureFlag bits per station
  std::vector<Inflexion> inflexions;
  std::vector<KnotJump> knot_jumps;   // splines only
  PathMetrics metrics;
};

struct PathEvaluation {
  enum class Kind { kPolyline, kSpline };
  Kind kind = Kind::kPolyline;
  std::string source_name;
  EvaluationOptions options;
  MachineLimits limits;
  double bounding_box_diagonal_mm = 0.0;
  InflexionThresholds thresholds;  // as derived for this path
  std::vector<EvaluatedRun> runs;
  PathMetrics total;
};

// Called after each run with (runs done, runs in total).
using EvaluationProgress = std::function<void(std::size_t, std::size_t)>;

// Evaluates every G1 run of `path`. `corner_points` (optional, may be null or
// shorter than runs) lists per run extra corner indices into the run's
// points_mm (e.g. HBPs); they are mapped onto the reduced points (a dropped
// point's corner goes to the kept point that replaced it). Options and limits
// must be valid (CHECKed).
PathEvaluation EvaluateToolPath(const ToolPath& path, const EvaluationOptions& options,
                                const MachineLimits& limits,
                                const std::vector<std::vector<std::size_t>>* corner_points = nullptr,
                                const EvaluationProgress& progress = nullptr);

// Output paths are lists of SplinePiece (toolpath/spline_piece.h);
// consecutive pieces with the same run_index form one run.
PathEvaluation EvaluateSplinePath(const std::vector<SplinePiece>& pieces,
                                  const EvaluationOptions& options, const MachineLimits& limits,
                                  const std::string& source_name = "",
                                  const EvaluationProgress& progress = nullptr);

// Shared by both: features and metrics of one run's samples. `extra_corners`
// are station indices. On splines, a station at a knot or join whose
// curvature vector jumps by more than knot_curvature_jump_per_mm is flagged
// as a C2 discontinuity too (the sampled dk/ds cannot see a jump that falls
// exactly on a station).
void ClassifyRun(const EvaluationOptions& options, const InflexionThresholds& thresholds,
                 const std::vector<std::size_t>& extra_corners, EvaluatedRun* run);

}  // namespace tpfit
