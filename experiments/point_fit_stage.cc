// Stage "fit": the whole pipeline on every G1 run of the data set, the g1
// output certified against every input point, and the evaluation of input
// and output over the whole program (like `tpfit fit --out`).
#include <chrono>

#include "evaluation/evaluation_writer.h"
#include "evaluation/path_evaluation.h"
#include "experiments/point_stages.h"
#include "pipeline/fit_output.h"
#include "pipeline/fit_toolpath.h"
#include "pipeline/program_evaluation.h"

namespace tpfit {
namespace {

// Runs with fewer moves pass through unchanged (as `tpfit fit` by default).
constexpr int kMinRunMoves = 3;

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

}  // namespace

Status RunFitStage(const StageContext& context, PointMetrics* metrics) {
  const Program& program = *context.program;
  const ToolPath& toolpath = program.toolpath;
  const FitPipelineOptions& options = context.options;
  const auto t0 = std::chrono::steady_clock::now();
  const ToolPathFitResult fit = FitToolPath(toolpath, options);
  const double fit_s = Seconds(t0);

  const int decimals =
      context.output_decimals_mm + (program.units == LengthUnits::kInch ? 2 : 0);
  SplineDialectOptions dialect;
  if (Status s = MakeDialectOptions(program, options, SplineDialect::kG1, decimals, &dialect);
      !s.ok()) {
    return s;
  }
  ToleranceCheck total{options.tolerance_mm};
  std::vector<bool> replaced(toolpath.runs.size(), false);
  std::size_t output_lines = 0;
  // The motion blocks of the whole program as a spline dialect (sinumerik:
  // one a control point after the first) prints it: a cubic piece its
  // control points - 1, a G1 piece or a run passed through one a move;
  // against the program's G1 moves. sinumerik_poly prints a cubic piece one
  // block a knot span instead (control points - 3 with simple knots).
  std::size_t spline_blocks = 0, poly_blocks = 0, input_moves = 0;
  for (std::size_t r = 0; r < toolpath.runs.size(); ++r) {
    input_moves += toolpath.runs[r].num_moves();
    replaced[r] = ShouldReplaceRun(fit.runs[r], toolpath.runs[r], kMinRunMoves);
    if (!replaced[r]) {
      spline_blocks += toolpath.runs[r].num_moves();
      poly_blocks += toolpath.runs[r].num_moves();
      continue;
    }
    RunOutput out;
    if (Status s = BuildRunOutput(program, r, fit.runs[r], options, dialect, &out); !s.ok()) {
      return s;
    }
    MergeToleranceCheck(out.check, &total);
    output_lines += out.lines.size();
    for (const FittedPiece& p : fit.runs[r].pieces) {
      const std::size_t moves = static_cast<std::size_t>(p.curve.NumControlPoints() - 1);
      spline_blocks += moves;
      poly_blocks += p.curve.degree >= 2 ? p.curve.Breakpoints().size() - 1 : moves;
    }
  }
  const auto t1 = std::chrono::steady_clock::now();
  // Input and output over the whole program (pipeline/program_evaluation.h),
  // so every point of a sweep is judged on the same input.
  const ProgramEvaluation evaluation = EvaluateFittedProgram(toolpath, fit, replaced, options);
  const PathEvaluation& before = evaluation.before;
  const PathEvaluation& after = evaluation.after;
  const double eval_s = Seconds(t1);

  const RunFitStats& st = fit.totals;
  const double points = static_cast<double>(st.input_points);
  metrics->values = {
      {"input_points", points},
      {"fitted_runs", static_cast<double>(evaluation.replaced_runs)},
      {"control_points", static_cast<double>(st.control_points)},
      {"control_points_per_point", points > 0 ? st.control_points / points : 0.0},
      {"output_lines", static_cast<double>(output_lines)},
      {"input_moves", static_cast<double>(input_moves)},
      {"spline_dialect_blocks", static_cast<double>(spline_blocks)},
      {"poly_dialect_blocks", static_cast<double>(poly_blocks)},
      {"max_deviation_mm", total.max_deviation_mm},
      {"mean_deviation_mm", total.mean_deviation_mm},
      {"violations", static_cast<double>(total.violations)},
      {"path_max_deviation_mm", total.path_max_deviation_mm},
      {"path_violations", static_cast<double>(total.path_violations)},
      {"rejected_points",
       static_cast<double>(st.smoothed_rejected_points + st.direct_rejected_points)},
      {"rejected_path", static_cast<double>(st.smoothed_rejected_path + st.direct_rejected_path)},
      {"integral_abs_dkds_in", before.total.integral_abs_dkds_per_mm},
      {"integral_abs_dkds", after.total.integral_abs_dkds_per_mm},
      {"dkds_sign_changes_in", static_cast<double>(before.total.dkds_sign_changes)},
      {"dkds_sign_changes", static_cast<double>(after.total.dkds_sign_changes)},
      {"max_curvature_in_per_mm", before.total.max_curvature_per_mm},
      {"max_curvature_per_mm", after.total.max_curvature_per_mm},
      {"cycle_time_in_s", before.total.cycle_time_s},
      {"cycle_time_out_s", after.total.cycle_time_s},
      {"hbps", static_cast<double>(st.hbps)},
      {"subsections", static_cast<double>(st.subsections)},
      {"soft_breaks", static_cast<double>(st.soft_breaks)},
      {"blends", static_cast<double>(st.blends)},
      {"blend_failures", static_cast<double>(st.blend_failures)},
      {"polyline_subsections", static_cast<double>(st.polyline_subsections)},
      {"direct_fallbacks", static_cast<double>(st.direct_fallbacks)},
  };
  std::size_t notes = 0;
  for (const RunFitResult& r : fit.runs) {
    if (notes == 0 && !r.notes.empty()) metrics->labels.push_back({"first_note", r.notes.front()});
    notes += r.notes.size();
  }
  metrics->values.push_back({"notes", static_cast<double>(notes)});
  metrics->timings_s = {{"fit", fit_s}, {"evaluation", eval_s}};

  if (context.write_artifacts) {
    if (Status s = WriteEvaluationOutputs(before, context.artifact_dir + "/input"); !s.ok()) {
      return s;
    }
    if (Status s = WriteEvaluationOutputs(after, context.artifact_dir + "/output"); !s.ok()) {
      return s;
    }
  }
  return Status::Ok();
}

}  // namespace tpfit
