#include "evaluation/evaluation_writer.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "base/atomic_file.h"
#include "base/json_writer.h"
#include "base/parallel_for.h"

namespace tpfit {
namespace {

void WriteMetrics(const PathMetrics& m, JsonWriter* w) {
  w->Field("num_points", m.num_points)
      .Field("length_mm", m.length_mm)
      .Field("max_curvature_per_mm", m.max_curvature_per_mm)
      .Field("mean_curvature_per_mm", m.mean_curvature_per_mm)
      .Field("integral_curvature_rad", m.IntegralCurvature())
      .Field("integral_abs_dkds_per_mm", m.integral_abs_dkds_per_mm)
      .Field("dkds_sign_changes", m.dkds_sign_changes)
      .Field("max_jerk_per_mm2", m.max_jerk_per_mm2)
      .Field("max_abs_torsion_per_mm", m.max_abs_torsion_per_mm)
      .Field("num_corners", m.num_corners)
      .Field("num_hard_breaks", m.num_hard_breaks)
      .Field("num_c2_discontinuities", m.num_c2_discontinuities)
      .Field("num_c2_discontinuities_own_bar", m.num_c2_discontinuities_own_bar)
      .Field("num_inflexions_math", m.num_inflexions_math)
      .Field("num_inflexions_engineering", m.num_inflexions_engineering)
      .Field("num_knot_c2_breaks", m.num_knot_c2_breaks)
      .Field("max_knot_curvature_jump_per_mm", m.max_knot_curvature_jump_per_mm)
      .Field("cycle_time_s", m.cycle_time_s);
}

// The analytic column carries only the differential metrics.
void WriteAnalyticMetrics(const PathMetrics& m, JsonWriter* w) {
  w->BeginObject()
      .Field("max_curvature_per_mm", m.max_curvature_per_mm)
      .Field("mean_curvature_per_mm", m.mean_curvature_per_mm)
      .Field("integral_abs_dkds_per_mm", m.integral_abs_dkds_per_mm)
      .Field("dkds_sign_changes", m.dkds_sign_changes)
      .Field("max_jerk_per_mm2", m.max_jerk_per_mm2)
      .Field("max_abs_torsion_per_mm", m.max_abs_torsion_per_mm)
      .EndObject();
}

void WriteOptions(const EvaluationOptions& o, JsonWriter* w) {
  w->BeginObject()
      .Field("tolerance_mm", o.tolerance_mm)
      .Field("merge_distance_mm", o.merge_distance_mm)
      .Field("c2_factor", o.c2_factor)
      .Field("c2_half_window_points", o.c2_half_window_points)
      .Field("c2_min_dkds_per_mm2", o.c2_min_dkds_per_mm2)
      .Field("min_curvature_per_mm", o.min_curvature_per_mm)
      .Field("inflexion_window_mm", o.inflexion_window_mm)
      .Field("inflexion_curvature_per_mm", o.inflexion_curvature_per_mm)
      .Field("corner_angle_rad", o.corner_angle_rad)
      .Field("dkds_sign_epsilon_per_mm2", o.dkds_sign_epsilon_per_mm2)
      .Field("station_spacing_mm", o.station_spacing_mm)
      .Field("default_spline_spacing_mm", o.default_spline_spacing_mm)
      .Field("station_chordal_tolerance_mm", o.station_chordal_tolerance_mm)
      .Field("curvature_stations", o.curvature_stations)
      .Field("c2_bar_from_input", o.c2_bar_from_input)
      .Field("long_segment_factor", o.long_segment_factor)
      .Field("knot_curvature_jump_per_mm", o.knot_curvature_jump_per_mm)
      .EndObject();
}

void WriteLimits(const MachineLimits& l, JsonWriter* w) {
  // Infinite limits are written as null (JsonWriter's rule for non-finite).
  w->BeginObject()
      .Field("max_feed_mm_per_min", l.max_feed_mm_per_min)
      .Field("max_acceleration_mm_per_s2", l.max_acceleration_mm_per_s2)
      .Field("max_jerk_mm_per_s3", l.max_jerk_mm_per_s3)
      .Field("block_rate_per_s", l.block_rate_per_s)
      .Field("junction_deviation_mm", l.junction_deviation_mm)
      .Field("corner_arc_within_moves", l.corner_arc_within_moves)
      .Field("corner_arc_time", l.corner_arc_time)
      .Field("spline_sample_spacing_mm", l.spline_sample_spacing_mm)
      .Field("spline_bound_sample_spacing_mm", l.spline_bound_sample_spacing_mm)
      .EndObject();
}

void AppendNumber(double v, std::string* out) {
  if (!std::isfinite(v)) {
    *out += "nan";
    return;
  }
  // Same text as printf's %.10g (the standard defines it so), several
  // times faster: the points file has millions of numbers.
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof(buffer), v, std::chars_format::general, 10);
  out->append(buffer, end.ptr);
}

}  // namespace

std::string EvaluationSummaryJson(const PathEvaluation& e) {
  JsonWriter w;
  w.BeginObject()
      .Field("schema", kEvalSummarySchema)
      .Field("schema_version", kEvalSummarySchemaVersion)
      .Field("source", e.source_name)
      .Field("path_kind", e.kind == PathEvaluation::Kind::kPolyline ? "g01" : "spline")
      .Field("estimator", "finite differences on stations")
      .Field("station_spacing_mm", e.station_spacing_mm)
      .Field("station_chordal_tolerance_mm", e.station_chordal_tolerance_mm);
  w.Key("options");
  WriteOptions(e.options, &w);
  w.Key("machine_limits");
  WriteLimits(e.limits, &w);
  w.Field("bounding_box_diagonal_mm", e.bounding_box_diagonal_mm)
      .Field("inflexion_window_mm", e.thresholds.window_mm)
      .Field("inflexion_curvature_per_mm", e.thresholds.curvature_per_mm)
      .Field("num_runs", e.runs.size());
  w.Key("total").BeginObject();
  WriteMetrics(e.total, &w);
  w.EndObject();
  const bool spline = e.kind == PathEvaluation::Kind::kSpline;
  if (spline) {
    w.Key("analytic_total");
    WriteAnalyticMetrics(e.analytic_total, &w);
  }
  w.Key("runs").BeginArray();
  for (const EvaluatedRun& r : e.runs) {
    w.BeginObject().Field("run", r.run_index);
    WriteMetrics(r.metrics, &w);
    w.Field("c2_candidate_bar_per_mm2", r.c2_candidate_bar_per_mm2);
    if (spline) {
      w.Key("analytic");
      WriteAnalyticMetrics(r.analytic_metrics, &w);
    }
    w.EndObject();
  }
  w.EndArray().EndObject();
  return w.str() + "\n";
}

namespace {

// Rows of one run, appended in place without temporaries (the table has
// millions of cells). `path_offset` is the path length before the run.
void AppendRunRows(const EvaluatedRun& r, double path_offset, std::string* text) {
  std::string& out = *text;
  auto integer = [&out](std::size_t v) {
    char buffer[24];
    const auto end = std::to_chars(buffer, buffer + sizeof(buffer), v);
    out.append(buffer, end.ptr);
    out += ',';
  };
  const DifferentialSamples& s = r.samples;
  const DifferentialSamples& a = r.analytic;
  for (std::size_t i = 0; i < s.size(); ++i) {
    integer(r.run_index);
    integer(i);
    integer(s.source_index[i]);
    const double values[] = {s.s_mm[i] - s.s_mm[0], path_offset + s.s_mm[i] - s.s_mm[0],
                             s.points_mm[i].x(), s.points_mm[i].y(), s.points_mm[i].z(),
                             s.curvature_per_mm[i], s.jerk_per_mm2[i], s.torsion_per_mm[i],
                             s.dkds_per_mm2[i]};
    for (double v : values) {
      AppendNumber(v, &out);
      out += ',';
    }
    const unsigned f = r.flags[i];
    integer(f);
    for (unsigned mask : {kFeatureCorner, kFeatureC2Discontinuity, kFeatureInflexionMath,
                          kFeatureInflexionEngineering, kFeatureHardBreak}) {
      out += (f & mask) ? '1' : '0';
      out += ',';
    }
    const bool has = i < a.size();
    const double analytic[] = {has ? a.curvature_per_mm[i] : kUndefined,
                               has ? a.jerk_per_mm2[i] : kUndefined,
                               has ? a.torsion_per_mm[i] : kUndefined,
                               has ? a.dkds_per_mm2[i] : kUndefined};
    for (std::size_t k = 0; k < 4; ++k) {
      AppendNumber(analytic[k], &out);
      out += k + 1 < 4 ? ',' : '\n';
    }
  }
}

}  // namespace

std::string EvaluationPointsCsv(const PathEvaluation& e) {
  std::string out =
      "run,station,source_index,s_mm,path_s_mm,x_mm,y_mm,z_mm,curvature_per_mm,jerk_per_mm2,"
      "torsion_per_mm,dkds_per_mm2,flags,corner,c2,inflexion_math,inflexion_eng,hard_break,"
      "analytic_curvature_per_mm,analytic_jerk_per_mm2,analytic_torsion_per_mm,"
      "analytic_dkds_per_mm2\n";
  std::vector<double> offsets(e.runs.size() + 1, 0.0);
  for (std::size_t r = 0; r < e.runs.size(); ++r) {
    const DifferentialSamples& s = e.runs[r].samples;
    offsets[r + 1] = offsets[r] + (s.size() > 0 ? s.s_mm.back() - s.s_mm.front() : 0.0);
  }
  // Runs are formatted in parallel in chunks and joined in order.
  constexpr std::size_t kChunks = 64;
  std::vector<std::string> chunks(std::min(kChunks, e.runs.size()));
  ParallelFor(chunks.size(), e.options.threads, [&](std::size_t c) {
    for (std::size_t r = c * e.runs.size() / chunks.size(); r < (c + 1) * e.runs.size() / chunks.size(); ++r) {
      AppendRunRows(e.runs[r], offsets[r], &chunks[c]);
    }
  });
  std::size_t bytes = out.size();
  for (const std::string& c : chunks) bytes += c.size();
  out.reserve(bytes);
  for (const std::string& c : chunks) out += c;
  return out;
}

Status WriteEvaluationOutputs(const PathEvaluation& evaluation, const std::string& directory) {
  Status status = MakeDirectories(directory);
  if (!status.ok()) return status;
  status = WriteFileAtomically(directory + "/summary.json", EvaluationSummaryJson(evaluation));
  if (!status.ok()) return status;
  return WriteFileAtomically(directory + "/points.csv", EvaluationPointsCsv(evaluation));
}

}  // namespace tpfit
