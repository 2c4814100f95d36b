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
#include "apps/shape_corners.h"
#include "base/plot_runner.h"
#include "evaluation/evaluation_writer.h"
#include "evaluation/path_evaluation.h"
#include "io/gcode_reader.h"

DEFINE_double(feed_cap_mm_per_min, 10000.0,
              "eval: machine feed cap; the cycle time uses min(program feed, this)");
DEFINE_double(accel_mm_per_s2, 2000.0, "eval: machine path acceleration limit (0 = unlimited)");
DEFINE_double(jerk_mm_per_s3, 50000.0, "eval: machine path jerk limit (0 = unlimited)");
DEFINE_double(block_rate, 1000.0, "eval: controller block rate limit, blocks/s (0 = unlimited)");
DEFINE_double(junction_deviation_mm, 0.01, "eval: corner model junction deviation, mm");
DEFINE_double(corner_angle_deg, 30.0, "eval: turning angle above which a G01 vertex is a corner");
DEFINE_double(c2_factor, 3.0, "eval: K of the C2 discontinuity rule (paper: 3-5)");
DEFINE_double(station_spacing_mm, 0.0,
              "eval: station spacing h; 0 = the program's median G01 segment length. Give the "
              "input's h (summary.json station_spacing_mm) to judge a fitted g1 program alike");

namespace tpfit::apps {
namespace {

constexpr const char* kVerb = "eval";

double LimitOrInfinity(double value) { return value == 0.0 ? HUGE_VAL : value; }

int Fail(const Status& s) { return apps::Fail(kVerb, s); }

int RunEval(const std::vector<std::string>& positional) {
  if (positional.size() != 1) return UsageError(kVerb, "expected one G-code FILE");
  EvaluationOptions options;
  options.threads = FLAGS_threads;
  options.tolerance_mm = FLAGS_tolerance;
  options.corner_angle_rad = FLAGS_corner_angle_deg * M_PI / 180.0;
  options.c2_factor = FLAGS_c2_factor;
  options.station_spacing_mm = FLAGS_station_spacing_mm;
  MachineLimits limits;
  limits.max_feed_mm_per_min = FLAGS_feed_cap_mm_per_min;
  limits.max_acceleration_mm_per_s2 = LimitOrInfinity(FLAGS_accel_mm_per_s2);
  limits.max_jerk_mm_per_s3 = LimitOrInfinity(FLAGS_jerk_mm_per_s3);
  limits.block_rate_per_s = LimitOrInfinity(FLAGS_block_rate);
  limits.junction_deviation_mm = FLAGS_junction_deviation_mm;
  std::string why;
  if (!options.IsValid(&why) || !limits.IsValid(&why)) return UsageError(kVerb, why);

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
  const std::vector<std::vector<std::size_t>> corners = InputShapeCorners(program.toolpath, FLAGS_threads);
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
