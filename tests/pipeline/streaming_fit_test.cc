// FitProgramInWindows: the windowed fit gives the same lines and the same
// certificate whatever the window size, and the certificate covers every
// point of every replaced run (an independent recount).

#include "pipeline/streaming_fit.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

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

FitPipelineOptions OptionsAtTolerance() {
  FitPipelineOptions options;
  options.tolerance_mm = kToleranceMm;
  return options;
}

SplineDialectOptions DialectFor(const Program& program, const FitPipelineOptions& options,
                                SplineDialect d) {
  SplineDialectOptions dialect;
  const Status s = MakeDialectOptions(program, options, d, kDecimals, &dialect);
  EXPECT_TRUE(s.ok()) << s.message();
  return dialect;
}

WindowedFitResult Fit(const Program& program, std::size_t window_points, int threads,
                      bool keep_run_fits = false) {
  FitPipelineOptions options;
  options.tolerance_mm = kToleranceMm;
  options.threads = threads;
  SplineDialectOptions dialect;
  const Status d = MakeDialectOptions(program, options, SplineDialect::kG1, kDecimals, &dialect);
  EXPECT_TRUE(d.ok()) << d.message();
  WindowedFitOptions windowed;
  windowed.window_points = window_points;
  windowed.keep_run_fits = keep_run_fits;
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

// What `tpfit fit --out` relies on: the kept pieces are the ones that were
// written (their control points are in the lines), and keeping them changes
// no output.
TEST(StreamingFit, KeptRunFitsAreTheWrittenOnes) {
  const Program program = Torus();
  const WindowedFitResult kept = Fit(program, 0, 2, /*keep_run_fits=*/true);
  const WindowedFitResult plain = Fit(program, 0, 2);
  EXPECT_EQ(kept.replacements, plain.replacements);
  EXPECT_TRUE(plain.run_fits.empty());
  ASSERT_EQ(kept.run_fits.size(), program.toolpath.runs.size());
  std::size_t control_points = 0;
  for (std::size_t r = 0; r < kept.run_fits.size(); ++r) {
    if (kept.run_replaced[r]) {
      EXPECT_FALSE(kept.run_fits[r].pieces.empty()) << r;
    }
    control_points += kept.run_fits[r].stats.control_points;
  }
  EXPECT_EQ(control_points, kept.totals.control_points);
}

TEST(StreamingFit, ProgressReachesEveryPointOncePerWindow) {
  const Program program = Torus();
  const FitPipelineOptions options = OptionsAtTolerance();
  const SplineDialectOptions dialect = DialectFor(program, options, SplineDialect::kG1);
  WindowedFitOptions windowed;
  windowed.window_points = 500;
  std::vector<std::size_t> done;
  std::size_t total = 0;
  WindowedFitResult result;
  ASSERT_TRUE(FitProgramInWindows(program, options, dialect, windowed, &result,
                                  [&](std::size_t d, std::size_t n) {
                                    done.push_back(d);
                                    total = n;
                                  })
                  .ok());
  ASSERT_EQ(done.size(), result.windows);
  for (std::size_t i = 1; i < done.size(); ++i) EXPECT_GT(done[i], done[i - 1]);
  std::size_t points = 0;
  for (const G1Run& run : program.toolpath.runs) points += run.points_mm.size();
  EXPECT_EQ(total, points);
  EXPECT_EQ(done.back(), points);
}

// In a spline dialect a run is replaced only when its output has no more
// motion blocks than it has G1 moves (the torus at 0.01 mm, a tenth of its
// CAM tolerance, has runs where the splines cost more blocks than that).
TEST(StreamingFit, SplineDialectRunsLongerThanTheirInputPassThrough) {
  const Program program = Torus();
  const FitPipelineOptions options = OptionsAtTolerance();
  const SplineDialectOptions dialect = DialectFor(program, options, SplineDialect::kSinumerik);
  auto longest_excess = [&](bool keep_input) {
    WindowedFitOptions windowed;
    windowed.keep_input_when_output_longer = keep_input;
    WindowedFitResult result;
    EXPECT_TRUE(FitProgramInWindows(program, options, dialect, windowed, &result).ok());
    long worst = -1000000;
    std::size_t replaced = 0;
    for (const auto& [r, lines] : result.replacements) {
      ++replaced;
      worst = std::max(worst, static_cast<long>(CountMotionLines(lines)) -
                                  static_cast<long>(program.toolpath.runs[r].num_moves()));
    }
    EXPECT_GT(replaced, 0u);
    return worst;
  };
  EXPECT_GT(longest_excess(false), 0);  // the premise: some run would grow
  EXPECT_LE(longest_excess(true), 0);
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
