#include "pipeline/fit_report.h"

#include <cstdio>
#include <sstream>

#include "base/json_writer.h"

namespace tpfit {
namespace {

void WriteCheck(const ToleranceCheck& c, JsonWriter* w) {
  w->BeginObject();
  w->Field("tolerance_mm", c.tolerance_mm);
  w->Field("points_checked", c.points_checked);
  w->Field("violations", c.violations);
  w->Field("max_deviation_mm", c.max_deviation_mm);
  w->Field("mean_deviation_mm", c.mean_deviation_mm);
  w->Field("curves_checked", c.curves_checked);
  w->Field("path_violations", c.path_violations);
  w->Field("path_max_deviation_mm", c.path_max_deviation_mm);
  w->EndObject();
}

void WriteStats(const RunFitStats& s, JsonWriter* w) {
  w->BeginObject();
  w->Field("input_points", s.input_points).Field("reduced_points", s.reduced_points);
  w->Field("hbps", s.hbps).Field("subsections", s.subsections);
  w->Field("cubic_subsections", s.cubic_subsections).Field("direct_fallbacks", s.direct_fallbacks);
  w->Field("polyline_subsections", s.polyline_subsections);
  w->Field("smoothing_scaled", s.smoothing_scaled);
  w->Field("smoothed_rejected_fit", s.smoothed_rejected_fit);
  w->Field("smoothed_rejected_points", s.smoothed_rejected_points);
  w->Field("smoothed_rejected_path", s.smoothed_rejected_path);
  w->Field("direct_rejected_fit", s.direct_rejected_fit);
  w->Field("direct_rejected_points", s.direct_rejected_points);
  w->Field("direct_rejected_path", s.direct_rejected_path);
  w->Field("band_refinements", s.band_refinements);
  w->Field("blend_rejected_path", s.blend_rejected_path);
  w->Field("soft_breaks", s.soft_breaks).Field("blends", s.blends);
  w->Field("blend_failures", s.blend_failures).Field("control_points", s.control_points);
  w->Field("max_g2_position_gap_mm", s.max_g2_position_gap_mm);
  w->Field("max_g2_tangent_angle_rad", s.max_g2_tangent_angle_rad);
  w->Field("max_g2_curvature_relative", s.max_g2_curvature_relative);
  w->Field("preprocess_s", s.preprocess_s).Field("fit_s", s.fit_s).Field("blend_s", s.blend_s);
  w->EndObject();
}

std::string Number(double v, const char* format = "%.6g") {
  char buf[48];
  std::snprintf(buf, sizeof(buf), format, v);
  return buf;
}

}  // namespace

std::string FitReportJson(const FitReportInput& r) {
  JsonWriter w;
  w.BeginObject();
  w.Field("schema", kFitReportSchema).Field("schema_version", kFitReportSchemaVersion);
  w.Field("software_version", r.software_version);
  w.Field("input_file", r.input_file).Field("output_file", r.output_file);
  w.Field("dialect", r.dialect).Field("tolerance_mm", r.tolerance_mm);
  w.Key("options").Raw(r.options_json.empty() ? "{}" : r.options_json);
  w.Key("certificate");
  WriteCheck(r.total_check, &w);
  w.Field("violations_allowed", r.violations_allowed);
  w.Field("input_g1_moves", r.input_g1_moves).Field("output_lines", r.output_lines);
  w.Field("wall_s", r.fit->seconds);
  w.Key("totals");
  WriteStats(r.fit->totals, &w);
  w.Key("runs").BeginArray();
  for (std::size_t i = 0; i < r.fit->runs.size(); ++i) {
    w.BeginObject();
    w.Field("run", i).Field("replaced", static_cast<bool>(r.run_replaced[i]));
    w.Key("certificate");
    WriteCheck(r.run_checks[i], &w);
    w.Key("stats");
    WriteStats(r.fit->runs[i].stats, &w);
    w.Key("notes").BeginArray();
    for (const std::string& n : r.fit->runs[i].notes) w.Value(n);
    w.EndArray();
    w.EndObject();
  }
  w.EndArray();
  if (!r.input_evaluation_json.empty()) w.Key("input_evaluation").Raw(r.input_evaluation_json);
  if (!r.output_evaluation_json.empty()) w.Key("output_evaluation").Raw(r.output_evaluation_json);
  w.EndObject();
  return w.str() + "\n";
}

std::string FitSummaryMarkdown(const FitReportInput& r, double input_cycle_time_s,
                               double output_cycle_time_s, double input_max_curvature,
                               double output_max_curvature) {
  const RunFitStats& t = r.fit->totals;
  std::ostringstream md;
  md << "# tpfit fit: " << r.input_file << "\n\n";
  md << "tolerance " << r.tolerance_mm << " mm, dialect " << r.dialect << ", software "
     << r.software_version << "\n\n";
  md << "| quantity | input | output |\n|---|---|---|\n";
  md << "| G1 points / control points | " << t.input_points << " | " << t.control_points << " |\n";
  md << "| max deviation, input points to output path (mm) | - | "
     << Number(r.total_check.max_deviation_mm) << " |\n";
  md << "| max deviation, output path to input polyline (mm, proven bound) | - | "
     << Number(r.total_check.path_max_deviation_mm) << " |\n";
  md << "| mean deviation (mm) | - | " << Number(r.total_check.mean_deviation_mm) << " |\n";
  md << "| tolerance violations: input points / output curves | - | "
     << r.total_check.violations << " / " << r.total_check.path_violations << " |\n";
  md << "| max curvature (1/mm) | " << Number(input_max_curvature) << " | "
     << Number(output_max_curvature) << " |\n";
  md << "| cycle-time estimate (s) | " << Number(input_cycle_time_s) << " | "
     << Number(output_cycle_time_s) << " |\n";
  md << "| hard breaks / subsections / blends | - | " << t.hbps << " / " << t.subsections << " / "
     << t.blends << " |\n";
  md << "| fallbacks: direct / polyline / blend failures | - | " << t.direct_fallbacks << " / "
     << t.polyline_subsections << " / " << t.blend_failures << " |\n";
  md << "| fit wall time (s) | - | " << Number(r.fit->seconds, "%.3f") << " |\n";
  return md.str();
}

}  // namespace tpfit
