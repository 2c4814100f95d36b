// FitProgramInWindows: the windowed fit gives the same lines and the same
// certificate whatever the window size, and the certificate covers every
// point of every replaced run (an independent recount).

#include "pipeline/streaming_fit.h"

#include <gtest/gtest.h>

#include <string>

#include "io/gcode_reader.h"
#include "pipeline/fit_output.h"

namespace tpfit {
namespace {

constexpr double kToleranceMm = 0.01;
constexpr int kDecimals = 6;  // an inch program

Program Torus() {
  Program program;
  const std::string path = std::string(TPFIT_DATA_DIR) + "/gcode/linuxcnc_blur_torus_finish_inch.ngc";
  const Status s = ReadProgramFile(path, &program);
  EXPECT_TRUE(s.ok()) << s.message();
  return program;
}

WindowedFitResult Fit(const Program& program, std::size_t window_points, int threads) {
  FitPipelineOptions options;
  options.tolerance_mm = kToleranceMm;
  options.threads = threads;
  SplineDialectOptions dialect;
  const Status d = MakeDialectOptions(program, options, SplineDialect::kG1, kDecimals, &dialect);
  EXPECT_TRUE(d.ok()) << d.message();
  WindowedFitOptions windowed;
  windowed.window_points = window_points;
  WindowedFitResult result;
  const Status s = FitProgramInWindows(program, options, dialect, windowed, &result);
  EXPECT_TRUE(s.ok()) << s.message();
  return result;
}

TEST(StreamingFit, OutputDoesNotDependOnWindowSize) {
  const Program program = Torus();
  ASSERT_GT(program.toolpath.runs.size(), 100u);
  const WindowedFitResult whole = Fit(program, 0, 2);
  const WindowedFitResult small = Fit(program, 40, 2);
  EXPECT_EQ(whole.windows, 1u);
  EXPECT_GT(small.windows, 10u);
  EXPECT_EQ(whole.replacements, small.replacements);
  EXPECT_EQ(whole.run_replaced, small.run_replaced);
  EXPECT_EQ(whole.total_check.points_checked, small.total_check.points_checked);
  EXPECT_EQ(whole.total_check.max_deviation_mm, small.total_check.max_deviation_mm);
  EXPECT_EQ(whole.totals.control_points, small.totals.control_points);
  EXPECT_EQ(whole.output_lines, small.output_lines);
}

TEST(StreamingFit, OneThreadGivesTheSameOutput) {
  const Program program = Torus();
  const WindowedFitResult two = Fit(program, 200, 2);
  const WindowedFitResult one = Fit(program, 200, 1);
  EXPECT_EQ(two.replacements, one.replacements);
  EXPECT_EQ(two.total_check.max_deviation_mm, one.total_check.max_deviation_mm);
}

TEST(StreamingFit, CertificateCoversEveryReplacedRunPoint) {
  const Program program = Torus();
  const WindowedFitResult r = Fit(program, 100, 2);
  std::size_t points = 0;
  std::size_t replaced = 0;
  for (std::size_t i = 0; i < program.toolpath.runs.size(); ++i) {
    if (!r.run_replaced[i]) {
      EXPECT_EQ(r.replacements.count(i), 0u);
      continue;
    }
    ++replaced;
    points += program.toolpath.runs[i].points_mm.size();
    EXPECT_EQ(r.run_checks[i].points_checked, program.toolpath.runs[i].points_mm.size());
    EXPECT_FALSE(r.replacements.at(i).empty());
  }
  EXPECT_GT(replaced, 0u);
  EXPECT_EQ(r.total_check.points_checked, points);
  EXPECT_TRUE(r.total_check.passed()) << r.total_check.max_deviation_mm;
  EXPECT_LE(r.total_check.max_deviation_mm, kToleranceMm);
}

TEST(StreamingFit, RejectsNegativeMinRunMoves) {
  WindowedFitOptions o;
  o.min_run_moves = -1;
  std::string why;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_FALSE(why.empty());
  EXPECT_TRUE(WindowedFitOptions().IsValid(&why));
}

}  // namespace
}  // namespace tpfit
