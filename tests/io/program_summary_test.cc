#include "io/program_summary.h"

#include <gtest/gtest.h>

#include "io/gcode_reader.h"

namespace tpfit {
namespace {

TEST(ProgramSummary, CountsMovesRunsAndExtents) {
  Program program;
  ASSERT_TRUE(ReadProgramText("G20\nG0 X0 Y0 Z1\nG1 Z-1 F10\nX2\nG2 X3 Y1 R1\nG28\nM2\n", "s.ngc",
                              &program)
                  .ok());
  const ProgramSummary s = Summarise(program);
  EXPECT_EQ(s.blocks, 7u);
  EXPECT_EQ(s.units, LengthUnits::kInch);
  EXPECT_EQ(s.rapid_moves, 1u);
  EXPECT_EQ(s.linear_moves, 2u);
  EXPECT_EQ(s.arc_moves, 1u);
  EXPECT_EQ(s.other_moves, 1u);
  EXPECT_EQ(s.g1_runs, 1u);
  EXPECT_EQ(s.g1_run_moves, 2u);
  EXPECT_EQ(s.g1_points, 3u);
  EXPECT_EQ(s.pass_through_blocks, 5u);
  EXPECT_EQ(s.min_mm, Eigen::Vector3d(0, 0, -25.4));
  EXPECT_EQ(s.max_mm, Eigen::Vector3d(3 * 25.4, 25.4, 25.4));
}

TEST(ProgramSummary, EmptyProgramHasEmptyExtents) {
  Program program;
  ASSERT_TRUE(ReadProgramText("(nothing)\n", "e.ngc", &program).ok());
  const ProgramSummary s = Summarise(program);
  EXPECT_GT(s.min_mm.x(), s.max_mm.x());
  EXPECT_EQ(s.pass_through_blocks, 1u);
}

}  // namespace
}  // namespace tpfit
