// RunComparison: one preprocessing shared by every method, the independent
// check on each, and a throwing OCC baseline reported as failures, not a crash.

#include "pipeline/compare_run.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "evaluation/features.h"
#include "io/gcode_reader.h"
#include "pipeline/compare_table.h"
#include "solvers/ceres_curve_fitter.h"
#include "solvers/occ/occ_variational_fitter.h"

namespace tpfit {
namespace {

constexpr double kToleranceMm = 0.01;

Program SmallContour() {
  Program program;
  const std::string path = std::string(TPFIT_DATA_DIR) + "/gcode/ledfloor_fusion360_small_contour.nc";
  const Status s = ReadProgramFile(path, &program);
  EXPECT_TRUE(s.ok()) << s.message();
  return program;
}

// The paper method: its subsections are the units every method shares.
FitPipelineOptions Options() {
  FitPipelineOptions options;
  options.method = FitMethod::kPaper;
  options.tolerance_mm = kToleranceMm;
  options.threads = 2;
  return options;
}

// AppDef_Variational at degree 3 with C2 throws Standard_OutOfRange (see
// solvers/occ/occ_variational_fitter.h): the pipeline must take its fallback.
std::shared_ptr<const CurveFitter> ThrowingVariational() {
  OccVariationalOptions o;
  o.max_degree = 3;
  o.continuity = 2;
  return std::make_shared<OccVariationalFitter>(o);
}

TEST(CompareRun, OccExceptionIsReportedAsFailedFitsNotACrash) {
  const Program program = SmallContour();
  const FitPipelineOptions options = Options();
  CompareOptions compare;
  compare.repeats = 1;
  const std::vector<CompareMethod> methods = {
      {"ceres", std::make_shared<CeresCurveFitter>(options.c2_fit)},
      {"occ-var-deg3", ThrowingVariational()}};
  ComparisonResult result;
  ASSERT_TRUE(RunComparison(program, options, compare, methods, &result).ok());
  ASSERT_EQ(result.methods.size(), 2u);
  const MethodComparison& occ = result.methods[1];
  EXPECT_EQ(occ.method, "occ-var-deg3");
  // Every subsection with enough points called the fitter twice (smoothed,
  // then direct) and both failed.
  EXPECT_GT(occ.failed_fit_calls, 0u);
  ASSERT_FALSE(occ.failure_messages.empty());
  EXPECT_NE(occ.failure_messages.front().find("occ-var"), std::string::npos)
      << occ.failure_messages.front();
  EXPECT_EQ(occ.fit.totals.cubic_subsections, 0u);
  EXPECT_EQ(occ.fit.totals.polyline_subsections, result.subsections);
  // The fallback polylines pass through the original points: still certified.
  EXPECT_EQ(occ.check.violations, 0u);
  EXPECT_EQ(occ.check.points_checked, result.input_points);
  // The working method is unaffected.
  const MethodComparison& ceres = result.methods[0];
  // (A Ceres miss, e.g. a control-point cap hit, may still send a
  // subsection to its fallback; what it must not do is throw.)
  for (const std::string& m : ceres.failure_messages) {
    EXPECT_EQ(m.find("exception"), std::string::npos) << m;
    EXPECT_EQ(m.find("Standard_"), std::string::npos) << m;
  }
  EXPECT_GT(ceres.fit.totals.cubic_subsections, 0u);
  EXPECT_EQ(ceres.check.violations, 0u);
  // The Markdown names the failure.
  const std::string md = ComparisonMarkdown(result, kToleranceMm, "test");
  EXPECT_NE(md.find("Failures of occ-var-deg3"), std::string::npos);
}

TEST(CompareRun, EveryMethodAndRepeatSeesTheSamePoints) {
  const Program program = SmallContour();
  const FitPipelineOptions options = Options();
  CompareOptions compare;
  compare.repeats = 2;
  std::vector<CompareMethod> methods;
  ASSERT_TRUE(MakeCompareMethods({"ceres", "occ-bsc"}, options, &methods).ok());
  ComparisonResult result;
  ASSERT_TRUE(RunComparison(program, options, compare, methods, &result).ok());
  ASSERT_GT(result.subsections, 0u);
  ASSERT_EQ(result.methods.size(), 2u);
  for (const MethodComparison& m : result.methods) {
    EXPECT_EQ(m.fit.totals.subsections, result.subsections) << m.method;
    EXPECT_EQ(m.fit.totals.input_points, result.input_points) << m.method;
    EXPECT_EQ(m.check.points_checked, result.input_points) << m.method;
    EXPECT_EQ(m.fit_seconds.size(), 2u) << m.method;
    EXPECT_GT(m.metrics.length_mm, 0.0) << m.method;
  }
  // Both traverse the same path: lengths agree to the tolerance scale.
  EXPECT_NEAR(result.methods[0].metrics.length_mm, result.methods[1].metrics.length_mm,
              0.01 * result.methods[0].metrics.length_mm);
}

// Like `tpfit fit`: the input side is the compared runs as G01, and each
// method's runs are judged with the C2 candidate bar of the same input run
// (not their own mean), so a C2 count means the same on both sides.
TEST(CompareRun, EveryMethodIsJudgedByTheInputRunsOwnC2Bar) {
  const Program program = SmallContour();
  const FitPipelineOptions options = Options();
  CompareOptions compare;
  compare.repeats = 1;
  std::vector<CompareMethod> methods;
  ASSERT_TRUE(MakeCompareMethods({"ceres", "occ-bsc"}, options, &methods).ok());
  ComparisonResult result;
  ASSERT_TRUE(RunComparison(program, options, compare, methods, &result).ok());
  const PathEvaluation& input = result.input_evaluation;
  ASSERT_EQ(input.runs.size(), result.compared_runs.size());
  std::size_t input_points = 0;
  for (std::size_t k = 0; k < input.runs.size(); ++k) {
    EXPECT_EQ(input.runs[k].run_index, k);
    input_points += program.toolpath.runs[result.compared_runs[k]].points_mm.size();
  }
  EXPECT_EQ(input_points, result.input_points);
  // Runs where a method's own mean differs from the input's bar: there the
  // shared bar is what the count was judged by.
  std::size_t own_bar_differs = 0;
  for (const MethodComparison& m : result.methods) {
    ASSERT_EQ(m.evaluation.runs.size(), input.runs.size()) << m.method;
    EXPECT_DOUBLE_EQ(m.evaluation.station_spacing_mm, input.station_spacing_mm) << m.method;
    for (std::size_t k = 0; k < input.runs.size(); ++k) {
      const double bar = input.runs[k].c2_candidate_bar_per_mm2;
      ASSERT_TRUE(std::isfinite(bar)) << k;
      EXPECT_DOUBLE_EQ(m.evaluation.runs[k].c2_candidate_bar_per_mm2, bar) << m.method << " " << k;
      const double own = C2CandidateBar(m.evaluation.runs[k].samples.dkds_per_mm2);
      if (std::abs(own - bar) > 1e-9 * std::max(1.0, bar)) ++own_bar_differs;
    }
  }
  EXPECT_GT(own_bar_differs, 0u);
  const std::string md = ComparisonMarkdown(result, kToleranceMm, "test");
  EXPECT_NE(md.find("The input, the same runs as G01: C2 discontinuities " +
                    std::to_string(input.total.num_c2_discontinuities)),
            std::string::npos);
}

TEST(CompareRun, MaxRunsComparesOnlyTheSlice) {
  const Program program = SmallContour();
  ASSERT_GT(program.toolpath.runs.size(), 1u);
  const FitPipelineOptions options = Options();
  CompareOptions compare;
  compare.repeats = 1;
  compare.max_runs = 1;
  compare.min_run_moves = 1;
  std::vector<CompareMethod> methods;
  ASSERT_TRUE(MakeCompareMethods({"ceres"}, options, &methods).ok());
  ComparisonResult result;
  ASSERT_TRUE(RunComparison(program, options, compare, methods, &result).ok());
  ASSERT_EQ(result.compared_runs.size(), 1u);
  EXPECT_EQ(result.compared_runs[0], 0u);
  EXPECT_EQ(result.input_points, program.toolpath.runs[0].points_mm.size());
}

TEST(CompareRun, UnknownMethodIsInvalidInput) {
  std::vector<CompareMethod> methods;
  const Status s = MakeCompareMethods({"ceres", "spline-magic"}, Options(), &methods);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("spline-magic"), std::string::npos);
}

TEST(CompareRun, MedianOfOddAndEvenCounts) {
  EXPECT_DOUBLE_EQ(Median({3.0, 1.0, 2.0}), 2.0);
  EXPECT_DOUBLE_EQ(Median({4.0, 1.0, 3.0, 2.0}), 2.5);
}

TEST(CompareTable, CsvHasOneRowPerMethodAndEveryColumn) {
  ComparisonResult result;
  result.input_points = 10;
  for (const char* name : {"a", "b", "c"}) {
    MethodComparison m;
    m.method = name;
    m.fit.totals.control_points = 5;
    m.fit_seconds = {1.0};
    result.methods.push_back(m);
  }
  const std::string csv = ComparisonCsv(result);
  const std::size_t lines = std::count(csv.begin(), csv.end(), '\n');
  EXPECT_EQ(lines, 4u);
  const std::size_t columns = ComparisonColumns().size();
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_EQ(static_cast<std::size_t>(std::count(header.begin(), header.end(), ',')), columns - 1);
  EXPECT_NE(csv.find("\na,10,0,5,0.5,"), std::string::npos) << csv;
}

}  // namespace
}  // namespace tpfit
