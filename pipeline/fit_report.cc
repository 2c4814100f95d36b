#include "pipeline/fit_report.h"

#include <cmath>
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
  w->Field("backward_curves", c.backward_curves);
  w->EndObject();
}

void WriteStats(const RunFitStats& s, JsonWriter* w) {
  w->BeginObject();
  w->Field("input_points", s.input_points).Field("reduced_points", s.reduced_points);
  w->Field("hbps", s.hbps).Field("subsections", s.subsections);
  w->Field("cubic_subsections", s.cubic_subsections).Field("direct_fallbacks", s.direct_fallbacks);
  w->Field("line_subsections", s.line_subsections).Field("knots_removed", s.knots_removed);
  w->Field("polyline_subsections", s.polyline_subsections);
  w->Field("smoothing_scaled", s.smoothing_scaled);
  w->Field("smoothed_rejected_fit", s.smoothed_rejected_fit);
  w->Field("smoothed_rejected_points", s.smoothed_rejected_points);
  w->Field("smoothed_rejected_path", s.smoothed_rejected_path);
  w->Field("direct_rejected_fit", s.direct_rejected_fit);
  w->Field("direct_rejected_points", s.direct_rejected_points);
  w->Field("direct_rejected_path", s.direct_rejected_path);
  w->Field("band_refinements", s.band_refinements);
  w->Field("span_rejected_curvature", s.span_rejected_curvature);
  w->Field("span_rejected_backtracking", s.span_rejected_backtracking);
  w->Field("span_hooks_straightened", s.span_hooks_straightened);
  w->Field("span_hooks_kept", s.span_hooks_kept);
  w->Field("span_hooks_to_g1", s.span_hooks_to_g1);
  w->Field("span_long_lines", s.span_long_lines);
  w->Field("span_joint_refits", s.span_joint_refits);
  w->Field("span_joint_fallbacks", s.span_joint_fallbacks);
  w->Field("span_joint_kinks_kept", s.span_joint_kinks_kept);
  w->Field("path_rescues", s.path_rescues);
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

// One row of the both-sides table.
void Row(std::ostringstream& md, const char* quantity, const std::string& input,
         const std::string& output) {
  md << "| " << quantity << " | " << input << " | " << output << " |\n";
}

std::string FitSummaryMarkdown(const FitReportInput& r, const PathEvaluation& input,
                               const PathEvaluation& output) {
  const RunFitStats& t = r.fit->totals;
  const PathMetrics& a = input.total;
  const PathMetrics& b = output.total;
  auto n = [](std::size_t v) { return std::to_string(v); };
  std::ostringstream md;
  md << "# tpfit fit: " << r.input_file << "\n\n";
  md << "tolerance " << r.tolerance_mm << " mm, dialect " << r.dialect << ", software "
     << r.software_version << "\n\n";
  md << "Both sides are evaluated alike: the paper's finite differences on stations about h = "
     << Number(output.station_spacing_mm) << " mm apart (the input's median segment length; "
     << "polylines keep their vertices, curves get the steps nearest to h, shortened on bends "
     << "to the chord sqrt(8 eps / k) of the input's CAM tolerance eps = "
     << Number(output.station_chordal_tolerance_mm) << " mm), corners = "
     << "turning angle above " << Number(input.options.corner_angle_rad * 180.0 / M_PI)
     << " deg or a hard break. "
     << "Analytic spline values are a separate row.\n\n";
  md << "| quantity | input | output |\n|---|---|---|\n";
  Row(md, "G1 points / control points", n(t.input_points), n(t.control_points));
  Row(md, "max deviation, input points to output path (mm)", "-",
      Number(r.total_check.max_deviation_mm));
  Row(md, "max deviation, output path to input polyline (mm, proven bound)", "-",
      Number(r.total_check.path_max_deviation_mm));
  Row(md, "mean deviation (mm)", "-", Number(r.total_check.mean_deviation_mm));
  Row(md, "tolerance violations: input points / output curves", "-",
      n(r.total_check.violations) + " / " + n(r.total_check.path_violations));
  Row(md, "output curves running backwards inside the band", "-",
      n(r.total_check.backward_curves));
  Row(md, "stations evaluated", n(a.num_points), n(b.num_points));
  Row(md, "shape corners (of which hard breaks)", n(a.num_corners) + " (" + n(a.num_hard_breaks) + ")",
      n(b.num_corners) + " (" + n(b.num_hard_breaks) + ")");
  Row(md, "C2 discontinuities (the input's bar on both sides)", n(a.num_c2_discontinuities),
      n(b.num_c2_discontinuities));
  Row(md, "C2 discontinuities (each side's own bar)", n(a.num_c2_discontinuities_own_bar),
      n(b.num_c2_discontinuities_own_bar));
  Row(md, "mathematical inflexions", n(a.num_inflexions_math), n(b.num_inflexions_math));
  Row(md, "engineering inflexions", n(a.num_inflexions_engineering), n(b.num_inflexions_engineering));
  Row(md, "max curvature (1/mm)", Number(a.max_curvature_per_mm), Number(b.max_curvature_per_mm));
  Row(md, "mean curvature (1/mm)", Number(a.mean_curvature_per_mm), Number(b.mean_curvature_per_mm));
  Row(md, "integral of k ds (rad)", Number(a.IntegralCurvature()), Number(b.IntegralCurvature()));
  Row(md, "integral of abs(dk/ds) ds (1/mm)", Number(a.integral_abs_dkds_per_mm),
      Number(b.integral_abs_dkds_per_mm));
  Row(md, "dk/ds sign changes", n(a.dkds_sign_changes), n(b.dkds_sign_changes));
  Row(md, "max geometric jerk (1/mm^2)", Number(a.max_jerk_per_mm2), Number(b.max_jerk_per_mm2));
  Row(md, "max abs torsion (1/mm)", Number(a.max_abs_torsion_per_mm), Number(b.max_abs_torsion_per_mm));
  Row(md, "cycle-time estimate (s)", Number(a.cycle_time_s), Number(b.cycle_time_s));
  const PathMetrics& c = output.analytic_total;
  Row(md, "analytic: max curvature / integral abs(dk/ds) (splines)", "-",
      Number(c.max_curvature_per_mm) + " / " + Number(c.integral_abs_dkds_per_mm));
  Row(md, "analytic: knot and join C2 breaks (splines)", "-", n(b.num_knot_c2_breaks));
  md << "| hard breaks / subsections / blends | - | " << t.hbps << " / " << t.subsections << " / "
     << t.blends << " |\n";
  md << "| fallbacks: direct / polyline / blend failures | - | " << t.direct_fallbacks << " / "
     << t.polyline_subsections << " / " << t.blend_failures << " |\n";
  md << "| fit wall time (s) | - | " << Number(r.fit->seconds, "%.3f") << " |\n";
  return md.str();
}

}  // namespace tpfit
