// Tool-path layer: G1 runs and pass-through items, in order.
#include "io/toolpath_builder.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "io/gcode_reader.h"

namespace tpfit {
namespace {

Program Read(const std::string& text) {
  Program program;
  const Status status = ReadProgramText(text, "p.ngc", &program);
  EXPECT_TRUE(status.ok()) << status.message();
  return program;
}

// Items cover blocks 0..n-1 in order without gaps or overlap.
void ExpectCoversEveryBlockOnce(const Program& program) {
  const ToolPath& path = program.toolpath;
  ASSERT_EQ(path.num_blocks, program.blocks.size());
  std::size_t next = 0;
  for (const ToolPathItem& item : path.items) {
    ASSERT_EQ(item.first_block, next) << program.source_name;
    ASSERT_LE(item.first_block, item.last_block);
    if (item.kind == ToolPathItem::Kind::kG1Run) {
      const G1Run& run = path.runs.at(item.run_index);
      EXPECT_EQ(run.first_block, item.first_block);
      EXPECT_EQ(run.last_block, item.last_block);
      EXPECT_EQ(run.num_moves(), item.last_block - item.first_block + 1);
      EXPECT_EQ(run.feed_mm_per_min.size(), run.num_moves());
    }
    next = item.last_block + 1;
  }
  EXPECT_EQ(next, program.blocks.size());
}

TEST(ToolPathBuilder, SplitsRunsAtEverythingThatIsNotARefittableG1) {
  const Program p = Read(
      "G21 G90\n"                 // 0 pass
      "G0 X0 Y0 Z1\n"             // 1 pass (rapid)
      "G1 Z-1 F100\n"             // 2 run 0
      "X10\n"                     // 3 run 0 (modal)
      "N40 G1 X10 Y5 F200\n"      // 4 run 0 (feed change, N word)
      "M8\n"                      // 5 pass
      "G1 X20 (inline comment)\n" // 6 pass
      "G1 X30\n"                  // 7 run 1
      "G2 X40 Y5 R5\n"            // 8 pass (arc)
      "G1 X41\n"                  // 9 run 2
      "G1 X42\n");                // 10 run 2
  ExpectCoversEveryBlockOnce(p);
  const ToolPath& t = p.toolpath;
  ASSERT_EQ(t.runs.size(), 3u);
  ASSERT_EQ(t.items.size(), 6u);
  EXPECT_EQ(t.items[0].kind, ToolPathItem::Kind::kPassThrough);
  EXPECT_EQ(t.items[0].last_block, 1u);
  EXPECT_EQ(t.items[1].kind, ToolPathItem::Kind::kG1Run);
  EXPECT_EQ(t.items[2].first_block, 5u);
  EXPECT_EQ(t.items[2].last_block, 6u);
  const G1Run& first = t.runs[0];
  ASSERT_EQ(first.points_mm.size(), 4u);
  EXPECT_EQ(first.points_mm[0], Eigen::Vector3d(0, 0, 1));
  EXPECT_EQ(first.points_mm[3], Eigen::Vector3d(10, 5, -1));
  EXPECT_EQ(first.feed_mm_per_min, (std::vector<double>{100, 100, 200}));
  EXPECT_EQ(t.runs[1].points_mm[0], Eigen::Vector3d(20, 5, -1));
  EXPECT_EQ(t.runs[2].num_moves(), 2u);
  EXPECT_EQ(t.TotalG1Moves(), 6u);
}

TEST(ToolPathBuilder, G1FromUnknownPositionIsPassThrough) {
  const Program p = Read("G1 X1 Y1 F100\nG1 Z0\nG1 X2\nG1 X3\nM2\n");
  ExpectCoversEveryBlockOnce(p);
  ASSERT_EQ(p.toolpath.runs.size(), 1u);
  EXPECT_EQ(p.toolpath.runs[0].first_block, 2u);  // first with a known start
  EXPECT_EQ(p.notes.size(), 2u);
}

TEST(ToolPathBuilder, IncrementalInverseTimeAndCompensatedG1AreNotRefittable) {
  for (const char* text : {"G0 X0 Y0 Z0\nG91 G1 X1 F100\nX1\n",
                           "G0 X0 Y0 Z0\nG93 G1 X1 F2\nX2 F2\n",
                           "G0 X0 Y0 Z0\nG41 D1 G1 X1 F100\nX2\n",
                           "G0 X0 Y0 Z0\nG1 X1 A5 F100\nX2 A6\n",
                           "G0 X0 Y0 Z0\n/G1 X1 F100\n/X2\n"}) {
    const Program p = Read(text);
    ExpectCoversEveryBlockOnce(p);
    EXPECT_TRUE(p.toolpath.runs.empty()) << text;
  }
}

TEST(ToolPathBuilder, G1WithoutFeedIsNotRefittable) {
  const Program p = Read("G0 X0 Y0 Z0\nG1 X1\nG1 X2 F100\n");
  ASSERT_EQ(p.toolpath.runs.size(), 1u);
  EXPECT_EQ(p.toolpath.runs[0].first_block, 2u);
}

TEST(ToolPathBuilder, InchRunRemembersProgramUnits) {
  const Program p = Read("G20 G0 X0 Y0 Z0\nG1 X1 F10\nY1\n");
  ASSERT_EQ(p.toolpath.runs.size(), 1u);
  EXPECT_EQ(p.toolpath.runs[0].units, LengthUnits::kInch);
  EXPECT_EQ(p.toolpath.runs[0].points_mm[2], Eigen::Vector3d(25.4, 25.4, 0));
  EXPECT_EQ(p.units, LengthUnits::kInch);
}

TEST(ToolPathBuilder, EveryCorpusFileIsCoveredBlockByBlock) {
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(TPFIT_DATA_DIR "/gcode")) {
    if (entry.path().extension() == ".md") continue;
    Program program;
    const Status status = ReadProgramFile(entry.path().string(), &program);
    ASSERT_TRUE(status.ok()) << status.message();
    ExpectCoversEveryBlockOnce(program);
    EXPECT_GT(program.toolpath.runs.size(), 0u) << entry.path();
    ++files;
  }
  EXPECT_EQ(files, 14u);
}

}  // namespace
}  // namespace tpfit
