#include "pipeline/preprocess.h"

#include <glog/logging.h>

#include <algorithm>
#include <chrono>
#include <string>

#include "geometry/polyline.h"
#include "solvers/smoothing_problem.h"

namespace tpfit {
namespace {

double SecondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

PreprocessedRun PreprocessRun(const G1Run& run, const PreprocessOptions& options) {
  std::string why;
  DCHECK(options.IsValid(&why)) << why;  // validated at the boundary
  PreprocessedRun out;
  PreprocessStats& st = out.stats;
  st.num_original_points = run.points_mm.size();
  if (run.points_mm.empty()) return out;

  auto t0 = std::chrono::steady_clock::now();
  const std::vector<double>& feed =
      run.feed_mm_per_min.size() + 1 == run.points_mm.size() ? run.feed_mm_per_min
                                                             : std::vector<double>();
  out.hbp = IdentifyHardBreaks(run.points_mm, feed, options.hbp);
  out.reduced_points = Gather(run.points_mm, out.hbp.reduced_indices);
  st.hbp_time_s = SecondsSince(t0);
  st.num_reduced_points = out.reduced_points.size();
  st.num_simplified_points = out.hbp.simplified_positions.size();
  st.num_hbps = out.hbp.hbp_positions.size();

  t0 = std::chrono::steady_clock::now();
  out.subsections =
      DivideIntoSubsections(out.hbp.hbp_positions, out.hbp.compound, options.subsections);
  st.subsection_time_s = SecondsSince(t0);
  st.num_subsections = out.subsections.size();

  t0 = std::chrono::steady_clock::now();
  out.smoothed.reserve(out.subsections.size());
  out.smoothing_reports.reserve(out.subsections.size());
  for (const Subsection& s : out.subsections) {
    const std::vector<Eigen::Vector3d> pts(out.reduced_points.begin() + s.first,
                                           out.reduced_points.begin() + s.last + 1);
    SmoothingResult r = SmoothPoints(pts, options.smoothing);
    if (pts.size() >= 3 && options.smoothing.enabled) {
      ++st.num_smoothed_subsections;
      if (!r.report.usable) ++st.num_unusable_smoothings;
      st.max_constraint_violation =
          std::max(st.max_constraint_violation, r.report.constraint_violation);
    }
    out.smoothed.push_back(std::move(r.points));
    out.smoothing_reports.push_back(r.report);
  }
  st.smoothing_time_s = SecondsSince(t0);
  return out;
}

void AccumulatePreprocessStats(const PreprocessStats& st, PreprocessStats* total) {
  total->num_original_points += st.num_original_points;
  total->num_reduced_points += st.num_reduced_points;
  total->num_simplified_points += st.num_simplified_points;
  total->num_hbps += st.num_hbps;
  total->num_subsections += st.num_subsections;
  total->num_smoothed_subsections += st.num_smoothed_subsections;
  total->num_unusable_smoothings += st.num_unusable_smoothings;
  total->max_constraint_violation =
      std::max(total->max_constraint_violation, st.max_constraint_violation);
  total->hbp_time_s += st.hbp_time_s;
  total->subsection_time_s += st.subsection_time_s;
  total->smoothing_time_s += st.smoothing_time_s;
}

}  // namespace tpfit
