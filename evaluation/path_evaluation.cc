#include "evaluation/path_evaluation.h"

#include <glog/logging.h>

#include <algorithm>
#include <cmath>
#include <mutex>

#include "base/parallel_for.h"
#include "evaluation/polyline_differentials.h"
#include "evaluation/station_sampling.h"
#include "evaluation/tolerance_estimate.h"
#include "geometry/polyline.h"

namespace tpfit {
namespace {

void CheckValid(const EvaluationOptions& options, const MachineLimits& limits) {
  std::string why;
  CHECK(options.IsValid(&why)) << why;
  CHECK(limits.IsValid(&why)) << why;
}

double Diagonal(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  return (hi.array() >= lo.array()).all() ? (hi - lo).norm() : 0.0;
}

struct Box {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(HUGE_VAL);
  Eigen::Vector3d hi = Eigen::Vector3d::Constant(-HUGE_VAL);
  void Add(const Eigen::Vector3d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  void Merge(const Box& other) {  // an empty box (lo > hi) adds nothing
    lo = lo.cwiseMin(other.lo);
    hi = hi.cwiseMax(other.hi);
  }
};

// Reports (done, total) from worker threads, one call at a time.
class ProgressCounter {
 public:
  ProgressCounter(const EvaluationProgress& progress, std::size_t total)
      : progress_(progress), total_(total) {}
  void OneDone() {
    if (!progress_) return;
    std::lock_guard<std::mutex> lock(mutex_);
    progress_(++done_, total_);
  }

 private:
  const EvaluationProgress& progress_;
  const std::size_t total_;
  std::size_t done_ = 0;
  std::mutex mutex_;
};

StationRule RuleOf(const EvaluationOptions& options, double spacing_mm,
                   double chordal_tolerance_mm) {
  StationRule rule;
  rule.spacing_mm = spacing_mm;
  rule.chordal_tolerance_mm = chordal_tolerance_mm;
  rule.corner_angle_rad = options.corner_angle_rad;
  rule.long_segment_factor = options.long_segment_factor;
  rule.merge_distance_mm = options.merge_distance_mm;
  return rule;
}

// Stations of `stations` matching `positions` in order (see the header).
std::vector<std::size_t> MatchPositions(const Polyline& stations,
                                        const std::vector<Eigen::Vector3d>& positions,
                                        double within_mm) {
  std::vector<std::size_t> found;
  std::size_t from = 0;
  for (const Eigen::Vector3d& p : positions) {
    for (std::size_t i = from; i < stations.size(); ++i) {
      if ((stations[i] - p).norm() <= within_mm) {
        found.push_back(i);
        from = i;
        break;
      }
    }
  }
  return found;
}

// The run of `evaluation` with this run_index (runs are in index order,
// each index at most once), or null.
const EvaluatedRun* FindRun(const PathEvaluation& evaluation, std::size_t run_index) {
  const auto it = std::lower_bound(
      evaluation.runs.begin(), evaluation.runs.end(), run_index,
      [](const EvaluatedRun& run, std::size_t index) { return run.run_index < index; });
  return it != evaluation.runs.end() && it->run_index == run_index ? &*it : nullptr;
}

}  // namespace

void ClassifyRun(const EvaluationOptions& options, const InflexionThresholds& thresholds,
                 const std::vector<std::size_t>& hard_breaks, EvaluatedRun* run) {
  const DifferentialSamples& s = run->samples;
  run->flags.assign(s.size(), 0);
  for (std::size_t i : FindCornersByTurningAngle(s.points_mm, options.corner_angle_rad)) {
    run->flags[i] |= kFeatureCorner;
  }
  for (std::size_t i : hard_breaks) {
    CHECK_LT(i, s.size());
    run->flags[i] |= kFeatureCorner | kFeatureHardBreak;
  }
  const double own_bar = C2CandidateBar(s.dkds_per_mm2);
  const std::vector<std::size_t> own_c2 =
      FindC2DiscontinuitiesAbove(s.dkds_per_mm2, options, own_bar);
  const bool given_bar = std::isfinite(run->c2_candidate_bar_per_mm2);
  if (!given_bar) run->c2_candidate_bar_per_mm2 = own_bar;
  const std::vector<std::size_t> c2 =
      given_bar ? FindC2DiscontinuitiesAbove(s.dkds_per_mm2, options, run->c2_candidate_bar_per_mm2)
                : own_c2;
  for (std::size_t i : c2) run->flags[i] |= kFeatureC2Discontinuity;
  run->inflexions = FindInflexions(s, options, thresholds);
  for (const Inflexion& inf : run->inflexions) {
    run->flags[inf.index] |= kFeatureInflexionMath;
    if (inf.engineering) run->flags[inf.index] |= kFeatureInflexionEngineering;
  }
  const double cycle_time_s = run->metrics.cycle_time_s;
  run->metrics = ComputeDifferentialMetrics(s, options);
  run->metrics.cycle_time_s = cycle_time_s;
  CountFeatures(run->flags, &run->metrics);
  run->metrics.num_c2_discontinuities_own_bar = own_c2.size();
  run->metrics.num_inflexions_math = run->inflexions.size();
  run->metrics.num_inflexions_engineering = static_cast<std::size_t>(
      std::count_if(run->inflexions.begin(), run->inflexions.end(),
                    [](const Inflexion& inf) { return inf.engineering; }));
  for (const KnotJump& j : run->knot_jumps) {
    run->metrics.max_knot_curvature_jump_per_mm =
        std::max(run->metrics.max_knot_curvature_jump_per_mm, j.curvature_vector_jump_per_mm);
    if (j.curvature_vector_jump_per_mm > options.knot_curvature_jump_per_mm) {
      ++run->metrics.num_knot_c2_breaks;
    }
  }
  if (run->analytic.size() > 0) run->analytic_metrics = ComputeDifferentialMetrics(run->analytic, options);
}

PathEvaluation EvaluateToolPath(const ToolPath& path, const EvaluationOptions& options,
                                const MachineLimits& limits,
                                const std::vector<std::vector<std::size_t>>* corner_points,
                                const EvaluationProgress& progress) {
  CheckValid(options, limits);
  PathEvaluation out;
  out.kind = PathEvaluation::Kind::kPolyline;
  out.source_name = path.source_name;
  out.options = options;
  out.limits = limits;
  Box box;
  for (const G1Run& run : path.runs) {
    for (const Eigen::Vector3d& p : run.points_mm) box.Add(p);
  }
  out.bounding_box_diagonal_mm = Diagonal(box.lo, box.hi);
  out.thresholds = DeriveInflexionThresholds(options, out.bounding_box_diagonal_mm);
  std::vector<std::vector<std::size_t>> kept(path.runs.size());
  std::vector<Polyline> reduced(path.runs.size());
  ParallelFor(path.runs.size(), options.threads, [&](std::size_t r) {
    const Polyline& points = path.runs[r].points_mm;
    kept[r] = ReducePoints(points, options.merge_distance_mm);
    // A run of zero-length moves only (its ends kept, both at one place) is
    // one point: no length, nothing to difference.
    if (kept[r].size() == 2 &&
        (points[kept[r][1]] - points[kept[r][0]]).norm() < options.merge_distance_mm) {
      kept[r].pop_back();
    }
    reduced[r] = Gather(points, kept[r]);
  });
  out.station_spacing_mm = options.station_spacing_mm;
  if (out.station_spacing_mm == 0.0) {
    // Never finer than two merge distances, which would merge stations away.
    const double median = MedianSegmentLength(reduced);
    out.station_spacing_mm = median > 0.0 ? std::max(median, 2.0 * options.merge_distance_mm)
                                          : options.default_spline_spacing_mm;
  }
  if (options.curvature_stations) {
    out.station_chordal_tolerance_mm = options.station_chordal_tolerance_mm > 0.0
                                           ? options.station_chordal_tolerance_mm
                                           : EstimateToleranceFromG01(path).estimated_tolerance_mm;
  }
  // A polyline's stations are its vertices: eps only matters for curves.
  const StationRule rule =
      RuleOf(options, out.station_spacing_mm, out.station_chordal_tolerance_mm);
  out.runs.resize(path.runs.size());
  ProgressCounter counter(progress, path.runs.size());
  ParallelFor(path.runs.size(), options.threads, [&](std::size_t r) {
    const G1Run& run = path.runs[r];
    EvaluatedRun& ev = out.runs[r];
    ev.run_index = r;
    const Stations st = PolylineStations(reduced[r], rule);
    ev.samples = ComputePolylineDifferentials(st.points_mm, options.min_curvature_per_mm);
    for (std::size_t i = 0; i < st.points_mm.size(); ++i) {
      ev.samples.source_index[i] = kept[r][st.source_index[i]];
    }
    // Hard breaks: each original index goes to the last kept point at or
    // before it, then to that point's station.
    std::vector<std::size_t> hard_breaks;
    if (corner_points != nullptr && r < corner_points->size()) {
      for (std::size_t c : (*corner_points)[r]) {
        const auto it = std::upper_bound(kept[r].begin(), kept[r].end(), c);
        if (it == kept[r].begin()) continue;
        hard_breaks.push_back(st.vertex_station[static_cast<std::size_t>(it - kept[r].begin()) - 1]);
      }
    }
    ev.metrics.cycle_time_s = EstimatePolylineCycleTime(run.points_mm, run.feed_mm_per_min, limits);
    ClassifyRun(options, out.thresholds, hard_breaks, &ev);
    counter.OneDone();
  });
  std::vector<PathMetrics> metrics;
  for (const EvaluatedRun& ev : out.runs) metrics.push_back(ev.metrics);
  out.total = CombineMetrics(metrics);
  return out;
}

PathEvaluation EvaluateSplinePath(const std::vector<SplinePiece>& pieces,
                                  const EvaluationOptions& options, const MachineLimits& limits,
                                  const std::string& source_name,
                                  const EvaluationProgress& progress,
                                  const std::vector<std::vector<Eigen::Vector3d>>* corner_positions,
                                  const PathEvaluation* c2_reference) {
  CheckValid(options, limits);
  PathEvaluation out;
  out.kind = PathEvaluation::Kind::kSpline;
  out.source_name = source_name;
  out.options = options;
  out.limits = limits;
  out.station_spacing_mm = options.station_spacing_mm > 0.0 ? options.station_spacing_mm
                                                             : options.default_spline_spacing_mm;
  if (options.curvature_stations) {
    out.station_chordal_tolerance_mm = options.station_chordal_tolerance_mm;
  }
  const StationRule rule =
      RuleOf(options, out.station_spacing_mm, out.station_chordal_tolerance_mm);
  Box box;  // of the stations, filled below
  for (const SplinePiece& piece : pieces) {
    std::string why;
    CHECK(piece.curve.IsValid(&why)) << why;
  }
  // Group consecutive pieces by run index.
  std::vector<std::pair<std::size_t, std::size_t>> groups;  // [begin, end)
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    if (i == 0 || pieces[i].run_index != pieces[i - 1].run_index) groups.push_back({i, i});
    groups.back().second = i + 1;
  }
  out.runs.resize(groups.size());
  std::vector<Box> boxes(groups.size());
  std::vector<std::vector<std::size_t>> hard_breaks(groups.size());
  ParallelFor(groups.size(), options.threads, [&](std::size_t g) {
    const auto [begin, end] = groups[g];
    EvaluatedRun& ev = out.runs[g];
    ev.run_index = pieces[begin].run_index;
    std::vector<BSplineCurve> curves;
    std::vector<double> feeds;
    for (std::size_t i = begin; i < end; ++i) {
      curves.push_back(pieces[i].curve);
      feeds.push_back(pieces[i].feed_mm_per_min);
    }
    const Stations st = CurveStations(curves, rule);
    ev.samples = ComputePolylineDifferentials(st.points_mm, options.min_curvature_per_mm);
    ev.analytic = ComputeSplineDifferentials(curves, st, options);
    for (std::size_t i = 0; i < st.points_mm.size(); ++i) {
      ev.samples.source_index[i] = ev.analytic.source_index[i] = begin + st.source_index[i];
    }
    for (const Eigen::Vector3d& p : st.points_mm) boxes[g].Add(p);
    if (corner_positions != nullptr && g < corner_positions->size()) {
      hard_breaks[g] = MatchPositions(st.points_mm, (*corner_positions)[g], options.merge_distance_mm);
    }
    ev.knot_jumps = MeasureKnotJumps(curves);
    for (KnotJump& j : ev.knot_jumps) j.curve += begin;
    ev.metrics.cycle_time_s = EstimateSplineCycleTime(curves, feeds, limits);
  });
  for (const Box& b : boxes) box.Merge(b);
  out.bounding_box_diagonal_mm = Diagonal(box.lo, box.hi);
  out.thresholds = DeriveInflexionThresholds(options, out.bounding_box_diagonal_mm);
  if (c2_reference != nullptr && options.c2_bar_from_input) {
    for (EvaluatedRun& ev : out.runs) {
      const EvaluatedRun* input = FindRun(*c2_reference, ev.run_index);
      if (input != nullptr) ev.c2_candidate_bar_per_mm2 = input->c2_candidate_bar_per_mm2;
    }
  }
  ProgressCounter counter(progress, out.runs.size());
  ParallelFor(out.runs.size(), options.threads, [&](std::size_t r) {
    ClassifyRun(options, out.thresholds, hard_breaks[r], &out.runs[r]);
    counter.OneDone();
  });
  std::vector<PathMetrics> metrics, analytic;
  for (const EvaluatedRun& ev : out.runs) {
    metrics.push_back(ev.metrics);
    analytic.push_back(ev.analytic_metrics);
  }
  out.total = CombineMetrics(metrics);
  out.analytic_total = CombineMetrics(analytic);
  return out;
}

}  // namespace tpfit
