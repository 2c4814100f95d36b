#include "evaluation/path_evaluation.h"

#include <glog/logging.h>

#include <algorithm>
#include <cmath>
#include <mutex>

#include "base/parallel_for.h"
#include "evaluation/polyline_differentials.h"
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

// Index of the station whose arc length is closest to s_mm.
std::size_t NearestStation(const std::vector<double>& s, double s_mm) {
  CHECK(!s.empty());
  const auto it = std::lower_bound(s.begin(), s.end(), s_mm);
  std::size_t i = static_cast<std::size_t>(it - s.begin());
  if (i == s.size()) return s.size() - 1;
  if (i > 0 && s_mm - s[i - 1] < s[i] - s_mm) --i;
  return i;
}

}  // namespace

void ClassifyRun(const EvaluationOptions& options, const InflexionThresholds& thresholds,
                 const std::vector<std::size_t>& extra_corners, EvaluatedRun* run) {
  const DifferentialSamples& s = run->samples;
  run->flags.assign(s.size(), 0);
  for (std::size_t i : FindCornersByTurningAngle(s.points_mm, options.corner_angle_rad)) {
    run->flags[i] |= kFeatureCorner;
  }
  for (std::size_t i : extra_corners) {
    CHECK_LT(i, s.size());
    run->flags[i] |= kFeatureCorner;
  }
  for (std::size_t i : FindC2Discontinuities(s.dkds_per_mm2, options)) {
    run->flags[i] |= kFeatureC2Discontinuity;
  }
  run->inflexions = FindInflexions(s, options, thresholds);
  for (const Inflexion& inf : run->inflexions) {
    run->flags[inf.index] |= kFeatureInflexionMath;
    if (inf.engineering) run->flags[inf.index] |= kFeatureInflexionEngineering;
  }
  const double cycle_time_s = run->metrics.cycle_time_s;
  run->metrics = ComputeDifferentialMetrics(s, options);
  run->metrics.cycle_time_s = cycle_time_s;
  CountFeatures(run->flags, &run->metrics);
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
  if (!run->knot_jumps.empty()) {
    for (const KnotJump& j : run->knot_jumps) {
      if (j.curvature_vector_jump_per_mm <= options.knot_curvature_jump_per_mm) continue;
      run->flags[NearestStation(s.s_mm, j.s_mm)] |= kFeatureC2Discontinuity;
    }
    run->metrics.num_c2_discontinuities = 0;
    for (std::uint8_t f : run->flags) {
      if (f & kFeatureC2Discontinuity) ++run->metrics.num_c2_discontinuities;
    }
  }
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
  out.runs.resize(path.runs.size());
  ProgressCounter counter(progress, path.runs.size());
  ParallelFor(path.runs.size(), options.threads, [&](std::size_t r) {
    const G1Run& run = path.runs[r];
    EvaluatedRun& ev = out.runs[r];
    ev.run_index = r;
    const std::vector<std::size_t> kept = ReducePoints(run.points_mm, options.merge_distance_mm);
    ev.samples = ComputePolylineDifferentials(Gather(run.points_mm, kept), options.min_curvature_per_mm);
    for (std::size_t i = 0; i < kept.size(); ++i) ev.samples.source_index[i] = kept[i];
    // Extra corners: each original index goes to the last kept point at or before it.
    std::vector<std::size_t> extra;
    if (corner_points != nullptr && r < corner_points->size()) {
      for (std::size_t c : (*corner_points)[r]) {
        const auto it = std::upper_bound(kept.begin(), kept.end(), c);
        if (it != kept.begin()) extra.push_back(static_cast<std::size_t>(it - kept.begin()) - 1);
      }
    }
    ev.metrics.cycle_time_s = EstimatePolylineCycleTime(run.points_mm, run.feed_mm_per_min, limits);
    ClassifyRun(options, out.thresholds, extra, &ev);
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
                                  const EvaluationProgress& progress) {
  CheckValid(options, limits);
  PathEvaluation out;
  out.kind = PathEvaluation::Kind::kSpline;
  out.source_name = source_name;
  out.options = options;
  out.limits = limits;
  Box box;  // of the samples, filled below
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
    ev.samples = ComputeSplineDifferentials(curves, options);
    for (std::size_t& c : ev.samples.source_index) c += begin;
    for (const Eigen::Vector3d& p : ev.samples.points_mm) boxes[g].Add(p);
    ev.knot_jumps = MeasureKnotJumps(curves);
    for (KnotJump& j : ev.knot_jumps) j.curve += begin;
    ev.metrics.cycle_time_s = EstimateSplineCycleTime(curves, feeds, limits);
  });
  for (const Box& b : boxes) box.Merge(b);
  out.bounding_box_diagonal_mm = Diagonal(box.lo, box.hi);
  out.thresholds = DeriveInflexionThresholds(options, out.bounding_box_diagonal_mm);
  ProgressCounter counter(progress, out.runs.size());
  ParallelFor(out.runs.size(), options.threads, [&](std::size_t r) {
    ClassifyRun(options, out.thresholds, {}, &out.runs[r]);
    counter.OneDone();
  });
  std::vector<PathMetrics> metrics;
  for (const EvaluatedRun& ev : out.runs) metrics.push_back(ev.metrics);
  out.total = CombineMetrics(metrics);
  return out;
}

}  // namespace tpfit
