#include "pipeline/preprocess.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "io/gcode_reader.h"
#include "tests/pipeline/hbp_test_paths.h"
#include "solvers/smoothing_problem.h"

namespace tpfit {
namespace {

constexpr double kConstraintRelative = 1e-10;

G1Run RunOf(const std::vector<Eigen::Vector3d>& points) {
  G1Run run;
  run.points_mm = points;
  run.feed_mm_per_min.assign(points.size() - 1, 1000.0);
  return run;
}

void ExpectConsistent(const G1Run& run, const PreprocessedRun& pre) {
  const HbpResult& h = pre.hbp;
  ASSERT_FALSE(pre.subsections.empty());
  EXPECT_EQ(pre.subsections.front().first, 0u);
  EXPECT_EQ(pre.subsections.back().last, pre.reduced_points.size() - 1);
  EXPECT_EQ(pre.smoothed.size(), pre.subsections.size());
  for (std::size_t s = 0; s < pre.subsections.size(); ++s) {
    const Subsection& sub = pre.subsections[s];
    if (s > 0) {
      EXPECT_EQ(sub.first, pre.subsections[s - 1].last);
    }
    ASSERT_EQ(pre.smoothed[s].size(), sub.num_points());
    // Ends fixed exactly: neighbouring subsections still join.
    EXPECT_EQ(pre.smoothed[s].front(), run.points_mm[h.reduced_indices[sub.first]]);
    EXPECT_EQ(pre.smoothed[s].back(), run.points_mm[h.reduced_indices[sub.last]]);
    EXPECT_LT(pre.smoothing_reports[s].constraint_violation, kConstraintRelative);
  }
  // Every hard break is a subsection boundary.
  std::vector<bool> boundary(pre.reduced_points.size(), false);
  for (const Subsection& sub : pre.subsections) boundary[sub.first] = boundary[sub.last] = true;
  for (std::size_t pos : h.hbp_positions) EXPECT_TRUE(boundary[pos]) << pos;
}

TEST(PreprocessRun, SyntheticCurveGivesConsistentSubsections) {
  testing::PathWithCorners curve =
      testing::CurveWithTurns(0.05, 0.25, 60.0, {20.0, 40.0}, {0.4, 1.0});
  testing::AddNoise(0.002, 42, &curve.points);
  const G1Run run = RunOf(curve.points);
  const PreprocessedRun pre = PreprocessRun(run, PreprocessOptions());
  ExpectConsistent(run, pre);
  EXPECT_EQ(pre.stats.num_original_points, curve.points.size());
  EXPECT_EQ(pre.stats.num_unusable_smoothings, 0u);
  for (const Subsection& sub : pre.subsections) EXPECT_LE(sub.num_points(), 30u);
}

TEST(PreprocessRun, CorpusFileRunsAreConsistent) {
  Program program;
  const Status s =
      ReadProgramFile(std::string(TPFIT_DATA_DIR) + "/gcode/ledfloor_fusion360_wall_contour_pocket.nc",
                      &program);
  ASSERT_TRUE(s.ok()) << s.message();
  ASSERT_FALSE(program.toolpath.runs.empty());
  std::size_t points = 0, hbps = 0, subs = 0;
  for (const G1Run& run : program.toolpath.runs) {
    const PreprocessedRun pre = PreprocessRun(run, PreprocessOptions());
    ExpectConsistent(run, pre);
    points += pre.stats.num_original_points;
    hbps += pre.stats.num_hbps;
    subs += pre.stats.num_subsections;
  }
  std::printf("[ corpus   ] wall_contour_pocket: %zu runs, %zu points, %zu HBPs, %zu subsections\n",
              program.toolpath.runs.size(), points, hbps, subs);
}

TEST(PreprocessRun, SmoothingDisabledKeepsReducedPoints) {
  const testing::PathWithCorners c = testing::Helix(10, 1, 0.05, 200);
  PreprocessOptions o;
  o.smoothing.enabled = false;
  const G1Run run = RunOf(c.points);
  const PreprocessedRun pre = PreprocessRun(run, o);
  for (std::size_t s = 0; s < pre.subsections.size(); ++s) {
    for (std::size_t k = 0; k < pre.smoothed[s].size(); ++k) {
      EXPECT_EQ(pre.smoothed[s][k], pre.reduced_points[pre.subsections[s].first + k]);
    }
  }
}

}  // namespace
}  // namespace tpfit
