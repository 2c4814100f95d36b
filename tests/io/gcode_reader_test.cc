// The reader end to end (parser + machine state + tool path) on files.
#include "io/gcode_reader.h"

#include <gtest/gtest.h>

namespace tpfit {
namespace {

const std::string kDir = TPFIT_TEST_DATA_DIR "/io/";

TEST(GcodeReader, MissingFileIsAnIoErrorNamingThePath) {
  Program program;
  const Status status = ReadProgramFile(kDir + "no_such_file.ngc", &program);
  EXPECT_EQ(status.code(), StatusCode::kIoError);
  EXPECT_EQ(status.message(), kDir + "no_such_file.ngc: cannot open: No such file or directory");
}

TEST(GcodeReader, ErrorsNameFileLineAndColumn) {
  Program program;
  const Status status = ReadProgramFile(kDir + "errors_radius.ngc", &program);
  EXPECT_EQ(status.code(), StatusCode::kInvalidInput);
  EXPECT_EQ(status.message().rfind(kDir + "errors_radius.ngc:5:1: arc start and end radii differ", 0),
            0u)
      << status.message();
}

TEST(GcodeReader, BadNumberInFileReportsItsColumn) {
  Program program;
  const Status status = ReadProgramFile(kDir + "bad_number.ngc", &program);
  EXPECT_EQ(status.message(), kDir + "bad_number.ngc:4:7: malformed number '2.5.1' after 'Y'");
}

TEST(GcodeReader, PassThroughBlocksKeepTheirOrder) {
  Program program;
  const Status status = ReadProgramFile(kDir + "pass_through.ngc", &program);
  ASSERT_TRUE(status.ok()) << status.message();
  // Collect the raw text of pass-through blocks in item order: it must be the
  // file's non-run lines in file order.
  std::vector<std::string> passed;
  std::size_t run_blocks = 0;
  for (const ToolPathItem& item : program.toolpath.items) {
    for (std::size_t b = item.first_block; b <= item.last_block; ++b) {
      if (item.kind == ToolPathItem::Kind::kPassThrough) {
        passed.emplace_back(program.blocks[b].raw);
      } else {
        ++run_blocks;
      }
    }
  }
  const std::vector<std::string> expected = {
      "%", "(pass_through.ngc: what passes through, in order)", "G21 G90 G17 G94",
      "T1 M6", "S10000 M3", "G0 X0 Y0 Z5", "G4 P0.5", "M8", "G1 X5 (inline comment)",
      "G2 X10 Y0 I2.5 J0", "G91 G1 X1", "G90", "G0 Z5", "M5", "M30", "%"};
  EXPECT_EQ(passed, expected);
  EXPECT_EQ(run_blocks, 5u);
  ASSERT_EQ(program.toolpath.runs.size(), 3u);  // G4 splits the first
  EXPECT_EQ(program.toolpath.runs[2].points_mm.back(), Eigen::Vector3d(10, 2, -1));
}

TEST(GcodeReader, InchFileConvertsToMillimetresAndRemembersInches) {
  Program program;
  ASSERT_TRUE(ReadProgramFile(kDir + "incremental_inch.ngc", &program).ok());
  EXPECT_EQ(program.units, LengthUnits::kInch);
  EXPECT_TRUE(program.mixed_units);  // it ends with a G21 move
  const G1Run& run = program.toolpath.runs.front();
  EXPECT_EQ(run.units, LengthUnits::kInch);
  EXPECT_NEAR(run.points_mm[1].z(), -0.05 * 25.4, 1e-12);
  EXPECT_NEAR(run.feed_mm_per_min[0], 10 * 25.4, 1e-12);
}

}  // namespace
}  // namespace tpfit
