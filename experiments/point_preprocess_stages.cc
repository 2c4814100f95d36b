// Stages "smooth" and "preprocess": the paper's section 2 on every G1 run,
// without fitting. Both run PreprocessRun with the point's options.
#include <chrono>
#include <cstdarg>
#include <cstdio>
#include <map>

#include "base/atomic_file.h"
#include "experiments/point_stages.h"
#include "pipeline/corner_breaks.h"
#include "pipeline/preprocess.h"

namespace tpfit {
namespace {

void AppendRow(std::string* out, const char* format, ...) __attribute__((format(printf, 2, 3)));
void AppendRow(std::string* out, const char* format, ...) {
  char buf[512];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buf, sizeof(buf), format, args);
  va_end(args);
  *out += buf;
}

double PolylineLength(const std::vector<Eigen::Vector3d>& p, std::size_t first, std::size_t last) {
  double length = 0.0;
  for (std::size_t k = first + 1; k <= last; ++k) length += (p[k] - p[k - 1]).norm();
  return length;
}

// Runs with fewer than 2 points (a single move is 2) are skipped.
std::vector<PreprocessedRun> PreprocessAll(const StageContext& context, double* seconds) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<PreprocessedRun> runs;
  for (const G1Run& run : context.program->toolpath.runs) {
    if (run.points_mm.size() < 2) continue;
    runs.push_back(PreprocessRun(run, context.options.preprocess));
  }
  *seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return runs;
}

}  // namespace

Status RunSmoothStage(const StageContext& context, PointMetrics* metrics) {
  double seconds = 0.0;
  const std::vector<PreprocessedRun> runs = PreprocessAll(context, &seconds);
  double sum = 0.0, max_disp = 0.0, max_violation = 0.0;
  double length_in = 0.0, length_out = 0.0;
  std::size_t moved = 0, reduced = 0, subsections = 0, unusable = 0;
  std::string csv = "run,pos,subsection,x_mm,y_mm,z_mm,sx_mm,sy_mm,sz_mm,displacement_mm\n";
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const PreprocessedRun& pre = runs[r];
    reduced += pre.reduced_points.size();
    subsections += pre.subsections.size();
    unusable += pre.stats.num_unusable_smoothings;
    max_violation = std::max(max_violation, pre.stats.max_constraint_violation);
    for (std::size_t s = 0; s < pre.subsections.size(); ++s) {
      const Subsection& sub = pre.subsections[s];
      const std::vector<Eigen::Vector3d>& sm = pre.smoothed[s];
      length_in += PolylineLength(pre.reduced_points, sub.first, sub.last);
      length_out += PolylineLength(sm, 0, sm.size() - 1);
      // Interior points only: the ends are shared and stay fixed.
      for (std::size_t k = 1; k + 1 < sm.size(); ++k) {
        const Eigen::Vector3d& p = pre.reduced_points[sub.first + k];
        const double d = (sm[k] - p).norm();
        sum += d;
        max_disp = std::max(max_disp, d);
        ++moved;
        if (context.write_artifacts) {
          AppendRow(&csv, "%zu,%zu,%zu,%.6f,%.6f,%.6f,%.9f,%.9f,%.9f,%.6g\n", r, sub.first + k, s,
                    p.x(), p.y(), p.z(), sm[k].x(), sm[k].y(), sm[k].z(), d);
        }
      }
    }
  }
  metrics->values = {
      {"reduced_points", static_cast<double>(reduced)},
      {"subsections", static_cast<double>(subsections)},
      {"smoothed_points", static_cast<double>(moved)},
      {"mean_displacement_mm", moved > 0 ? sum / moved : 0.0},
      {"max_displacement_mm", max_disp},
      {"max_constraint_violation", max_violation},
      {"length_ratio", length_in > 0 ? length_out / length_in : 1.0},
      {"unusable_smoothings", static_cast<double>(unusable)},
  };
  metrics->timings_s = {{"preprocess", seconds}};
  if (context.write_artifacts) {
    return WriteFileAtomically(context.artifact_dir + "/smoothed.csv", csv);
  }
  return Status::Ok();
}

Status RunPreprocessStage(const StageContext& context, PointMetrics* metrics) {
  double seconds = 0.0;
  const std::vector<PreprocessedRun> runs = PreprocessAll(context, &seconds);
  PreprocessStats total;
  std::size_t soft_breaks = 0;
  std::map<std::string, std::size_t> by_source;
  // The span method's hard breaks (corners and feed changes,
  // pipeline/corner_breaks.h) on the same points, beside the paper's classes.
  std::size_t span_breaks = 0;
  std::string csv =
      "run,pos,index,x_mm,y_mm,z_mm,hbp_source,soft_break,subsection,span_break\n";
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const PreprocessedRun& pre = runs[r];
    AccumulatePreprocessStats(pre.stats, &total);
    std::vector<int> soft(pre.reduced_points.size(), 0);
    std::vector<std::size_t> sub_of(pre.reduced_points.size(), 0);
    for (std::size_t s = 0; s < pre.subsections.size(); ++s) {
      const Subsection& sub = pre.subsections[s];
      if (!sub.ends_at_hbp) soft[sub.last] = 1;
      for (std::size_t k = sub.first; k <= sub.last; ++k) sub_of[k] = s;
    }
    std::vector<std::size_t> feed_changes;
    for (std::size_t i = 0; i < pre.hbp.tags.size(); ++i) {
      if (pre.hbp.tags[i].source == HbpSource::kFeedChange) feed_changes.push_back(i);
    }
    std::vector<int> corner(pre.reduced_points.size(), 0);
    const std::vector<std::size_t> breaks =
        IdentifyCornerBreaks(pre.reduced_points, feed_changes, context.options.tolerance_mm,
                             context.options.span.corners);
    for (std::size_t b : breaks) {
      if (b == 0 || b + 1 == pre.reduced_points.size()) continue;  // run ends
      corner[b] = 1;
      ++span_breaks;
    }
    for (std::size_t k = 0; k < pre.reduced_points.size(); ++k) {
      soft_breaks += soft[k];
      const HbpSource source = pre.hbp.tags[k].source;
      if (source != HbpSource::kNone) ++by_source[HbpSourceName(source)];
      if (!context.write_artifacts) continue;
      const Eigen::Vector3d& p = pre.reduced_points[k];
      AppendRow(&csv, "%zu,%zu,%zu,%.6f,%.6f,%.6f,%s,%d,%zu,%d\n", r, k,
                pre.hbp.reduced_indices[k], p.x(), p.y(), p.z(),
                source == HbpSource::kNone ? "" : HbpSourceName(source), soft[k], sub_of[k],
                corner[k]);
    }
  }
  metrics->values = {
      {"runs", static_cast<double>(runs.size())},
      {"input_points", static_cast<double>(total.num_original_points)},
      {"reduced_points", static_cast<double>(total.num_reduced_points)},
      {"simplified_points", static_cast<double>(total.num_simplified_points)},
      {"hbps", static_cast<double>(total.num_hbps)},
      {"soft_breaks", static_cast<double>(soft_breaks)},
      {"subsections", static_cast<double>(total.num_subsections)},
      {"span_breaks", static_cast<double>(span_breaks)},
  };
  for (const auto& [source, n] : by_source) {
    metrics->values.push_back({"hbps_" + source, static_cast<double>(n)});
  }
  metrics->timings_s = {{"preprocess", seconds},
                        {"hbp", total.hbp_time_s},
                        {"subsections", total.subsection_time_s}};
  if (context.write_artifacts) {
    return WriteFileAtomically(context.artifact_dir + "/hbp.csv", csv);
  }
  return Status::Ok();
}

}  // namespace tpfit
