#include "pipeline/compare_table.h"

#include <cstdio>
#include <functional>

namespace tpfit {
namespace {

struct Column {
  std::string name;
  std::function<std::string(const ComparisonResult&, const MethodComparison&)> value;
};

std::string Num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.6g", v);
  return buf;
}
std::string Count(std::size_t v) { return std::to_string(v); }

const std::vector<Column>& Columns() {
  static const std::vector<Column> columns = {
      {"method", [](const auto&, const auto& m) { return m.method; }},
      {"input_points", [](const auto& r, const auto&) { return Count(r.input_points); }},
      {"subsections", [](const auto& r, const auto&) { return Count(r.subsections); }},
      {"control_points", [](const auto&, const auto& m) { return Count(m.fit.totals.control_points); }},
      {"control_points_per_input_point",
       [](const auto& r, const auto& m) {
         return Num(r.input_points == 0 ? 0.0
                                        : static_cast<double>(m.fit.totals.control_points) /
                                              static_cast<double>(r.input_points));
       }},
      {"cubic_subsections", [](const auto&, const auto& m) { return Count(m.fit.totals.cubic_subsections); }},
      {"direct_fallbacks", [](const auto&, const auto& m) { return Count(m.fit.totals.direct_fallbacks); }},
      {"polyline_subsections",
       [](const auto&, const auto& m) { return Count(m.fit.totals.polyline_subsections); }},
      {"failed_fit_calls", [](const auto&, const auto& m) { return Count(m.failed_fit_calls); }},
      {"max_deviation_mm", [](const auto&, const auto& m) { return Num(m.check.max_deviation_mm); }},
      {"mean_deviation_mm", [](const auto&, const auto& m) { return Num(m.check.mean_deviation_mm); }},
      {"points_checked", [](const auto&, const auto& m) { return Count(m.check.points_checked); }},
      {"violations", [](const auto&, const auto& m) { return Count(m.check.violations); }},
      {"path_max_deviation_mm",
       [](const auto&, const auto& m) { return Num(m.check.path_max_deviation_mm); }},
      {"path_violations", [](const auto&, const auto& m) { return Count(m.check.path_violations); }},
      {"backward_curves", [](const auto&, const auto& m) { return Count(m.check.backward_curves); }},
      {"rejected_points",
       [](const auto&, const auto& m) {
         return Count(m.fit.totals.smoothed_rejected_points + m.fit.totals.direct_rejected_points);
       }},
      {"rejected_path",
       [](const auto&, const auto& m) {
         return Count(m.fit.totals.smoothed_rejected_path + m.fit.totals.direct_rejected_path);
       }},
      {"fit_time_s_median", [](const auto&, const auto& m) { return Num(m.median_fit_seconds); }},
      {"repeats", [](const auto&, const auto& m) { return Count(m.fit_seconds.size()); }},
      {"max_curvature_per_mm", [](const auto&, const auto& m) { return Num(m.metrics.max_curvature_per_mm); }},
      {"integral_abs_dkds_per_mm",
       [](const auto&, const auto& m) { return Num(m.metrics.integral_abs_dkds_per_mm); }},
      {"dkds_sign_changes", [](const auto&, const auto& m) { return Count(m.metrics.dkds_sign_changes); }},
      {"blends", [](const auto&, const auto& m) { return Count(m.fit.totals.blends); }},
      {"blend_failures", [](const auto&, const auto& m) { return Count(m.fit.totals.blend_failures); }},
      {"max_g2_curvature_relative",
       [](const auto&, const auto& m) { return Num(m.fit.totals.max_g2_curvature_relative); }},
      {"max_g2_tangent_angle_rad",
       [](const auto&, const auto& m) { return Num(m.fit.totals.max_g2_tangent_angle_rad); }},
      {"knot_c2_breaks", [](const auto&, const auto& m) { return Count(m.metrics.num_knot_c2_breaks); }},
      {"cycle_time_s", [](const auto&, const auto& m) { return Num(m.metrics.cycle_time_s); }},
      {"c2_discontinuities",
       [](const auto&, const auto& m) { return Count(m.metrics.num_c2_discontinuities); }},
      {"c2_discontinuities_own_bar",
       [](const auto&, const auto& m) { return Count(m.metrics.num_c2_discontinuities_own_bar); }},
      // The same runs as G01, the same on every row: what each method improves on.
      {"input_c2_discontinuities",
       [](const auto& r, const auto&) { return Count(r.input_evaluation.total.num_c2_discontinuities); }},
      {"input_max_curvature_per_mm",
       [](const auto& r, const auto&) { return Num(r.input_evaluation.total.max_curvature_per_mm); }},
      {"input_cycle_time_s",
       [](const auto& r, const auto&) { return Num(r.input_evaluation.total.cycle_time_s); }},
  };
  return columns;
}

std::string Row(const ComparisonResult& r, const MethodComparison& m, const std::string& sep) {
  std::string line;
  for (const Column& c : Columns()) line += (line.empty() ? "" : sep) + c.value(r, m);
  return line;
}

}  // namespace

const std::vector<std::string>& ComparisonColumns() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const Column& c : Columns()) n.push_back(c.name);
    return n;
  }();
  return names;
}

std::string ComparisonCsv(const ComparisonResult& result) {
  std::string text;
  for (const std::string& n : ComparisonColumns()) text += (text.empty() ? "" : ",") + n;
  text += "\n";
  for (const MethodComparison& m : result.methods) text += Row(result, m, ",") + "\n";
  return text;
}

std::string ComparisonMarkdown(const ComparisonResult& result, double tolerance_mm,
                               const std::string& command) {
  std::string md = "# Comparison: " + result.source_name + " at " + Num(tolerance_mm) + " mm\n\n";
  md += "Command: `" + command + "`\n\n";
  md += "Compared " + Count(result.compared_runs.size()) + " of " + Count(result.runs_in_file) +
        " G1 runs (runs with fewer than min_run_moves moves left out)";
  if (result.max_runs > 0 && result.max_runs < result.runs_in_file) {
    md += ", SLICE: only the first " + Count(result.max_runs) + " G1 runs of the file";
  }
  const bool paper = result.fit_method == FitMethod::kPaper;
  md += ", " + Count(result.input_points) + " input points, " + Count(result.subsections) +
        (paper ? " subsections" : " spans between hard breaks") +
        " from one shared preprocessing (" + Num(result.preprocess_seconds) +
        " s, not in the fit times), every fitter inside the " + FitMethodName(result.fit_method) +
        " method's pipeline.\n\n";
  std::string header = "|", rule = "|";
  for (const std::string& n : ComparisonColumns()) {
    header += " " + n + " |";
    rule += "---|";
  }
  md += header + "\n" + rule + "\n";
  for (const MethodComparison& m : result.methods) md += "| " + Row(result, m, " | ") + " |\n";
  const PathMetrics& in = result.input_evaluation.total;
  md += "\nThe input, the same runs as G01: C2 discontinuities " +
        Count(in.num_c2_discontinuities) + ", max curvature " + Num(in.max_curvature_per_mm) +
        " 1/mm, cycle time " + Num(in.cycle_time_s) + " s (the input_* columns).\n";
  md += "\nDeviations: independent check of every original point against the written g1 "
        "output. Curvature metrics: the fitted pieces evaluated as `tpfit fit` evaluates its "
        "output, at the input's stations, with the input run's C2 candidate bar "
        "(c2_discontinuities; against the method's own bar: c2_discontinuities_own_bar). Fit "
        "time: median wall time of the span fits + blends over the repeats.\n";
  for (const MethodComparison& m : result.methods) {
    if (m.failure_messages.empty()) continue;
    md += "\nFailures of " + m.method + " (" + Count(m.failed_fit_calls) +
          " fitter calls per repeat; the pipeline's fallback was taken):\n";
    const std::size_t shown = std::min<std::size_t>(m.failure_messages.size(), 8);
    for (std::size_t i = 0; i < shown; ++i) md += "- " + m.failure_messages[i] + "\n";
    if (shown < m.failure_messages.size()) {
      md += "- ... " + Count(m.failure_messages.size() - shown) + " more distinct messages\n";
    }
  }
  return md;
}

}  // namespace tpfit
