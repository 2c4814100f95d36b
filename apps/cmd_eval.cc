// tpfit eval FILE [--tolerance MM] [--out DIR]
// Tool-path quality evaluation (paper section 4) of a G-code program's G01
// runs: writes DIR/summary.json, DIR/points.csv and the figures
// DIR/eval.png / eval.svg (scripts/plot_eval.py).

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "apps/command_registry.h"
#include "apps/common_flags.h"
#include "apps/option_flags.h"
#include "base/plot_runner.h"
#include "evaluation/evaluation_writer.h"
#include "evaluation/path_evaluation.h"
#include "io/gcode_reader.h"
#include "pipeline/program_evaluation.h"

// Spellings of registry keys (apps/option_flags.h); the defaults shown are
// the registry's.
DEFINE_double(feed_cap_mm_per_min, 10000.0,
              "eval: machine feed cap; the cycle time uses min(program feed, this) "
              "(= --set machine.max_feed_mm_per_min)");
DEFINE_double(accel_mm_per_s2, 2000.0,
              "eval: machine path acceleration limit, 0 = unlimited "
              "(= --set machine.max_acceleration_mm_per_s2)");
DEFINE_double(jerk_mm_per_s3, 50000.0,
              "eval: machine path jerk limit, 0 = unlimited (= --set machine.max_jerk_mm_per_s3)");
DEFINE_double(block_rate, 1000.0,
              "eval: controller block rate limit, blocks/s, 0 = unlimited "
              "(= --set machine.block_rate_per_s)");
DEFINE_double(junction_deviation_mm, 0.01,
              "eval: corner model junction deviation, mm (= --set machine.junction_deviation_mm)");
DEFINE_double(corner_angle_deg, 30.0,
              "eval: turning angle above which a G01 vertex is a corner, degrees "
              "(= --set evaluation.corner_angle_rad in radians)");
DEFINE_double(c2_factor, 3.0, "eval: K of the C2 discontinuity rule, paper: 3-5 "
                              "(= --set evaluation.c2_factor)");
DEFINE_double(station_spacing_mm, 0.0,
              "eval: station spacing h; 0 = the program's median G01 segment length. Give the "
              "input's h (summary.json station_spacing_mm) to judge a fitted g1 program alike "
              "(= --set evaluation.station_spacing_mm)");

namespace tpfit::apps {
namespace {

constexpr const char* kVerb = "eval";

const std::vector<FlagSpelling>& EvalFlagSpellings() {
  static const std::vector<FlagSpelling> spellings = {
      {"tolerance", "tolerance_mm"},
      {"threads", "threads"},
      {"feed_cap_mm_per_min", "machine.max_feed_mm_per_min"},
      {"accel_mm_per_s2", "machine.max_acceleration_mm_per_s2"},
      {"jerk_mm_per_s3", "machine.max_jerk_mm_per_s3"},
      {"block_rate", "machine.block_rate_per_s"},
      {"junction_deviation_mm", "machine.junction_deviation_mm"},
      {"corner_angle_deg", "evaluation.corner_angle_rad", M_PI / 180.0},
      {"c2_factor", "evaluation.c2_factor"},
      {"station_spacing_mm", "evaluation.station_spacing_mm"}};
  return spellings;
}

int Fail(const Status& s) { return apps::Fail(kVerb, s); }

int RunEval(const std::vector<std::string>& positional) {
  if (positional.size() != 1) return UsageError(kVerb, "expected one G-code FILE");
  // The keys eval reads; any other --set key is refused, not ignored.
  FitPipelineOptions fit_options;
  if (Status s = FitOptionsFromFlags(EvalFlagSpellings(),
                                     {"tolerance_mm", "threads", "evaluation.", "machine."}, kVerb,
                                     &fit_options);
      !s.ok()) {
    return UsageError(kVerb, s.message());
  }
  const EvaluationOptions options = fit_options.EvaluationFor();
  const MachineLimits& limits = fit_options.machine;

  // Without --out the outputs go to ./<file stem>_eval.
  const std::string out_dir =
      !FLAGS_out.empty() ? FLAGS_out
                         : std::filesystem::path(positional[0]).stem().string() + "_eval";
  Program program;
  if (Status s = ReadProgramFile(positional[0], &program); !s.ok()) return Fail(s);
  const std::size_t moves = program.toolpath.TotalG1Moves();
  const bool show_progress = moves > 20000;
  const EvaluationProgress progress = [&](std::size_t done, std::size_t total) {
    if (!show_progress) return;
    if (done == total || done % std::max<std::size_t>(1, total / 10) == 0) {
      std::fprintf(stderr, "tpfit eval: run %zu/%zu\n", done, total);
    }
  };
  const std::vector<std::vector<std::size_t>> corners =
      InputShapeCorners(program.toolpath, options.threads);
  const PathEvaluation evaluation =
      EvaluateToolPath(program.toolpath, options, limits, &corners, progress);
  if (Status s = WriteEvaluationOutputs(evaluation, out_dir); !s.ok()) return Fail(s);
  if (FLAGS_figures) {
    const std::string script = std::string(TPFIT_SCRIPTS_DIR) + "/plot_eval.py";
    if (Status s = RunPlotScript(script, {out_dir + "/points.csv", out_dir + "/summary.json",
                                          out_dir + "/eval"});
        !s.ok()) {
      return Fail(s);
    }
  }
  const PathMetrics& t = evaluation.total;
  std::printf(
      "%s: %zu runs, %zu points, length %.3f mm, max curvature %.4g /mm, corners %zu, "
      "C2 discontinuities %zu, engineering inflexions %zu, cycle time %.3f s\n",
      positional[0].c_str(), evaluation.runs.size(), t.num_points, t.length_mm,
      t.max_curvature_per_mm, t.num_corners, t.num_c2_discontinuities,
      t.num_inflexions_engineering, t.cycle_time_s);
  return 0;
}

}  // namespace

TPFIT_REGISTER_COMMAND({"eval", "tpfit eval FILE [--out DIR] [--tolerance MM] [--figures=false]",
                        "tool-path quality evaluation (curvature, jerk, torsion, C2 breaks, "
                        "inflexions, corners, cycle time) of a G-code program",
                        RunEval});

}  // namespace tpfit::apps
