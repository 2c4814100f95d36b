// What the reader refuses or notes instead of reading a wrong path (issue
// 16): modal save/restore, subprogram calls, a negative feed, coordinates
// out of range, empty and unbounded input, a missing program end, and the
// block delete switch as an explicit assumption.
#include <gtest/gtest.h>

#include "io/gcode_reader.h"

namespace tpfit {
namespace {

Status Read(const std::string& text, Program* program, const ReadOptions& options = {}) {
  return ReadProgramText(text, "p.nc", program, options);
}

void ExpectRefusedAt(const std::string& text, const std::string& where_and_what) {
  Program program;
  const Status s = Read(text, &program);
  EXPECT_EQ(s.code(), StatusCode::kInvalidInput) << text;
  EXPECT_EQ(s.message().rfind(where_and_what, 0), 0u) << s.message();
}

// The program of issue 16: after M72 rs274 is back in G20, so Z-1 and the
// later X/Y are inches; a reader that ignores M72 reads millimetres.
TEST(ReaderRefusals, ModalSaveAndRestoreIsRefusedWithItsLocation) {
  const std::string program =
      "G20 G90 G17 G94 F20\nM70\nG21\nG0 X20 Y0 Z5\nG1 Z-1 F500\nM72\n"
      "X19.9726 Y1.0467\nX19.8904 Y2.0906\nX19.7538 Y3.1287\nM2\n";
  ExpectRefusedAt(program, "p.nc:2:1: M70 (save/restore modal state) is not supported");
  for (const char* m : {"M71", "M72", "M73"}) {
    SCOPED_TRACE(m);
    ExpectRefusedAt(std::string("G21\nG0 X0 Y0 Z0 ") + m + "\nM2\n",
                    std::string("p.nc:2:13: ") + m + " (save/restore");
  }
}

TEST(ReaderRefusals, SubprogramCallsAndDiameterModeAreRefused) {
  ExpectRefusedAt("G21 G90\nG0 X0 Y0 Z0\nM98 P2000\nG1 X1 F100\nM30\nO2000\nG0 X5\nM99\n",
                  "p.nc:3:1: M98 (subprogram call/return) is not supported");
  ExpectRefusedAt("G21\nG0 X0 Y0 Z0\n  M99\n", "p.nc:3:3: M99 (subprogram");
  ExpectRefusedAt("G7 G21\nG0 X0 Y0 Z0\nM2\n", "p.nc:1:1: G7 (lathe diameter mode)");
}

TEST(ReaderRefusals, NegativeFeedIsRefused) {
  ExpectRefusedAt("G21\nG0 X0 Y0 Z0\nG1 X1 F-100\nM2\n", "p.nc:3:7: negative feed 'F-100'");
}

// Found by fuzzing: 8e60 inside a fitted run aborted the number printer.
TEST(ReaderRefusals, CoordinatesOutOfRangeAreRefusedWithTheirLocation) {
  ExpectRefusedAt("G0 X0 Y0 Z1\nG1 Z0 F800\nX8" + std::string(60, '0') + " Y1\nX6.5 Y7.4\nM2\n",
                  "p.nc:3:1: 'X8000");
  // The limit is a length: 1e6 mm, 39371 inches.
  Program program;
  EXPECT_TRUE(Read("G21 G0 X1000000 Y0 Z0\nM2\n", &program).ok());
  ExpectRefusedAt("G21 G0 X1000001 Y0 Z0\nM2\n", "p.nc:1:8: 'X1000001' is out of range");
  ExpectRefusedAt("G20 G0 X40000 Y0 Z0\nM2\n", "p.nc:1:8: 'X40000' is out of range");
  ExpectRefusedAt("G21 G0 X0 Y0 Z0\nG2 X1 Y0 I0 J10000000\nM2\n", "p.nc:2:13: 'J10000000' is out of range");
  ExpectRefusedAt("G21 G0 X0 Y0 Z0\nG1 X1 F100000000\nM2\n", "p.nc:2:7: 'F100000000' is out of range");
}

TEST(ReaderRefusals, EmptyInputIsRefused) {
  for (const char* text : {"", "\n\n", "  \r\n\t\n"}) {
    Program program;
    const Status s = Read(text, &program);
    EXPECT_EQ(s.code(), StatusCode::kInvalidInput);
    EXPECT_EQ(s.message(), "p.nc: empty input (no G-code at all)");
  }
}

TEST(ReaderRefusals, MissingProgramEndIsANoteAndAnErrorWhenChecked) {
  Program program;
  ASSERT_TRUE(Read("G21\nG0 X0 Y0 Z0\nG1 X1 F100\n", &program).ok());
  EXPECT_FALSE(program.has_program_end);
  ASSERT_FALSE(program.notes.empty());
  EXPECT_NE(program.notes.back().find("no program end"), std::string::npos);
  EXPECT_EQ(CheckProgramEnd(program).code(), StatusCode::kInvalidInput);

  ASSERT_TRUE(Read("G21\nG0 X0 Y0 Z0\nG1 X1 F100\nM30\n", &program).ok());
  EXPECT_TRUE(program.has_program_end);
  EXPECT_TRUE(CheckProgramEnd(program).ok());
  EXPECT_TRUE(program.notes.empty());
}

// One note a line would be 11 MB of stderr for a 100k-line G91 program.
TEST(ReaderRefusals, RepeatedNotesAreSummarised) {
  std::string text = "G21 G91\nG1 F100\n";
  for (int i = 0; i < 1000; ++i) text += "X1\n";
  text += "M2\n";
  Program program;
  ReadOptions options;
  options.max_notes_per_kind = 3;
  ASSERT_TRUE(Read(text, &program, options).ok());
  ASSERT_EQ(program.notes.size(), 4u);
  EXPECT_EQ(program.notes[0].rfind("p.nc:2:", 0), 0u) << program.notes[0];
  EXPECT_EQ(program.notes[3].rfind("998 more notes like: feed move from an unknown position", 0),
            0u)
      << program.notes[3];
}

// The block delete switch decides where the run after a '/' move starts.
TEST(ReaderRefusals, BlockDeleteSwitchIsAnExplicitAssumption) {
  const std::string text = "G21 G90\nG0 X0 Y0 Z0\n/G0 X5\nG1 X6 F100\nX7\nX8\nM2\n";
  Program executed, skipped;
  ASSERT_TRUE(Read(text, &executed).ok());
  ReadOptions on;
  on.block_delete = true;
  ASSERT_TRUE(Read(text, &skipped, on).ok());
  ASSERT_EQ(executed.toolpath.runs.size(), 1u);
  ASSERT_EQ(skipped.toolpath.runs.size(), 1u);
  EXPECT_EQ(executed.toolpath.runs[0].points_mm.front(), Eigen::Vector3d(5, 0, 0));
  EXPECT_EQ(skipped.toolpath.runs[0].points_mm.front(), Eigen::Vector3d(0, 0, 0));
}

// A device never ends: the read stops at the limit instead of filling memory.
TEST(ReaderRefusals, InputLargerThanTheLimitIsRefused) {
  Program program;
  ReadOptions options;
  options.max_file_bytes = 1 << 20;
  const Status s = ReadProgramFile("/dev/zero", &program, options);
  EXPECT_EQ(s.code(), StatusCode::kIoError);
  EXPECT_NE(s.message().find("more than the limit of 1048576 bytes"), std::string::npos)
      << s.message();
}

}  // namespace
}  // namespace tpfit
