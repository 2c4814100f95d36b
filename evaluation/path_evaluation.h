#pragma once
// Tool-path quality evaluation of a whole path (paper section 4): the G01
// runs of a ToolPath or a list of B-spline pieces. Both are turned into
// stations at a common arc-length spacing (station_sampling.h) and judged by
// the same estimators: the paper's finite differences on the stations, the
// same feature rules. Splines also get their analytic values at the same
// stations, as a second, labelled column. Both give a PathEvaluation that
// evaluation_writer.h writes as summary.json + points.csv.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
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
  DifferentialSamples samples;        // finite differences on the stations
  std::vector<std::uint8_t> flags;    // FeatureFlag bits per station
  std::vector<Inflexion> inflexions;
  std::vector<KnotJump> knot_jumps;   // splines only
  PathMetrics metrics;
  // The C2 rule's candidate bar (1/mm^2) for this run, set before
  // ClassifyRun: the input run's in a before/after comparison (see
  // EvaluateSplinePath), NaN for the run's own mean (the paper's rule).
  // ClassifyRun leaves the bar it used here.
  double c2_candidate_bar_per_mm2 = std::numeric_limits<double>::quiet_NaN();
  // Splines only (empty for G01): analytic values at the same stations and
  // their differential metrics (no features).
  DifferentialSamples analytic;
  PathMetrics analytic_metrics;
};

struct PathEvaluation {
  enum class Kind { kPolyline, kSpline };
  Kind kind = Kind::kPolyline;
  std::string source_name;
  EvaluationOptions options;
  MachineLimits limits;
  double bounding_box_diagonal_mm = 0.0;
  InflexionThresholds thresholds;  // as derived for this path
  double station_spacing_mm = 0.0;  // h used (options.station_spacing_mm or derived)
  // eps of the curves' stations (options.station_chordal_tolerance_mm or
  // derived; 0: equal steps of h).
  double station_chordal_tolerance_mm = 0.0;
  std::vector<EvaluatedRun> runs;
  PathMetrics total;
  PathMetrics analytic_total;  // splines only
};

// Called after each run with (runs done, runs in total).
using EvaluationProgress = std::function<void(std::size_t, std::size_t)>;

// Evaluates every G1 run of `path`. `corner_points` (optional, may be null or
// shorter than runs) lists per run hard-break indices into the run's
// points_mm (the pipeline's HBPs: the paper's shape corners); they are
// mapped onto the stations (a dropped point's corner goes to the kept point
// that replaced it). Options and limits must be valid (CHECKed).
PathEvaluation EvaluateToolPath(const ToolPath& path, const EvaluationOptions& options,
                                const MachineLimits& limits,
                                const std::vector<std::vector<std::size_t>>* corner_points = nullptr,
                                const EvaluationProgress& progress = nullptr);

// Output paths are lists of SplinePiece (toolpath/spline_piece.h);
// consecutive pieces with the same run_index form one run. Degree-1 pieces
// (G1 fallbacks) are polylines and get the polyline station rule.
// `corner_positions` (optional) lists per run, in the order the runs appear in
// `pieces`, hard-break positions (mm) in path order; each marks the first
// station at or after the previous one's that lies within merge_distance_mm.
// `c2_reference` (optional: the input's evaluation in a before/after
// comparison, with options.c2_bar_from_input) gives each run the C2
// candidate bar of the input run with the same run_index, so that both
// sides are judged against one bar; metrics.num_c2_discontinuities_own_bar
// keeps the count against the run's own.
PathEvaluation EvaluateSplinePath(
    const std::vector<SplinePiece>& pieces, const EvaluationOptions& options,
    const MachineLimits& limits, const std::string& source_name = "",
    const EvaluationProgress& progress = nullptr,
    const std::vector<std::vector<Eigen::Vector3d>>* corner_positions = nullptr,
    const PathEvaluation* c2_reference = nullptr);

// Shared by both: features and metrics of one run's samples. `hard_breaks`
// are station indices, flagged as corners (the paper's shape corners are
// the HBPs) besides the turning-angle corners found on the stations.
void ClassifyRun(const EvaluationOptions& options, const InflexionThresholds& thresholds,
                 const std::vector<std::size_t>& hard_breaks, EvaluatedRun* run);

}  // namespace tpfit
