// Writer: verbatim round trip and G1 run replacement.
#include "io/gcode_writer.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "base/atomic_file.h"
#include "io/gcode_reader.h"

namespace tpfit {
namespace {

Program Read(const std::string& text) {
  Program program;
  const Status status = ReadProgramText(text, "w.ngc", &program);
  EXPECT_TRUE(status.ok()) << status.message();
  return program;
}

std::string Write(const Program& program, const RunG1Replacements& replacements,
                  const WriterOptions& options = WriterOptions()) {
  std::string out;
  const Status status = WriteProgramToString(program, replacements, options, &out);
  EXPECT_TRUE(status.ok()) << status.message();
  return out;
}

TEST(GcodeWriter, RoundTripReproducesEveryCorpusFileByteForByte) {
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(TPFIT_DATA_DIR "/gcode")) {
    if (entry.path().extension() == ".md") continue;
    std::string original;
    ASSERT_TRUE(ReadFile(entry.path().string(), &original).ok());
    Program program;
    const Status status = ReadProgramText(original, entry.path().string(), &program);
    ASSERT_TRUE(status.ok()) << status.message();
    EXPECT_TRUE(Write(program, {}) == original) << entry.path();
    ++files;
  }
  EXPECT_EQ(files, 14u);
}

TEST(GcodeWriter, RoundTripKeepsMixedEndingsAndMissingFinalNewline) {
  const std::string text = "%\r\nG0 X0 Y0 Z0\nG1 X1 F100\r\n  ; note\n\nG1 X2\n%";
  EXPECT_EQ(Write(Read(text), {}), text);
}

TEST(GcodeWriter, ReplacesRunAndCopiesEverythingElseVerbatim) {
  const Program p = Read("G0 X0 Y0 Z1 (start)\nG1 Z0 F100\nX1\nX2\nM5\n");
  ASSERT_EQ(p.toolpath.runs.size(), 1u);
  G1Replacement r;
  r.points_mm = {Eigen::Vector3d(0.5, 0.25, 0.5), Eigen::Vector3d(2, 0, 0)};
  r.feed_mm_per_min = {100, 150};
  r.header_comments = {"fitted (cubic)"};
  EXPECT_EQ(Write(p, {{0, r}}),
            "G0 X0 Y0 Z1 (start)\n(fitted [cubic])\nG1 X0.5 Y0.25 Z0.5 F100\nX2 Y0 Z0 F150\n"
            "F100\nM5\n");
}

TEST(GcodeWriter, InchProgramsPrintInches) {
  const Program p = Read("G20 G0 X0 Y0 Z0\nG1 X1 F10\nX2");
  G1Replacement r;
  r.points_mm = {Eigen::Vector3d(12.7, 2.54, 0), Eigen::Vector3d(50.8, 0, 0)};
  r.feed_mm_per_min = {254, 254};
  WriterOptions options;
  options.repeat_g1 = true;
  options.omit_unchanged_axes = false;
  // The replaced run ended the file without a newline: so does the output.
  EXPECT_EQ(Write(p, {{0, r}}, options),
            "G20 G0 X0 Y0 Z0\nG1 X0.5 Y0.1 Z0 F10\nG1 X2 Y0 Z0");
}

TEST(GcodeWriter, DecimalsAreConfigurable) {
  const Program p = Read("G0 X0 Y0 Z0\nG1 X1.0000004 Y0.123456 Z-0.00001 F100\n");
  G1Replacement r;
  r.points_mm = {Eigen::Vector3d(1.0000004, 0.123456, -0.00001)};
  r.feed_mm_per_min = {100};
  WriterOptions options;
  options.decimals_mm = 3;
  EXPECT_EQ(Write(p, {{0, r}}, options), "G0 X0 Y0 Z0\nG1 X1 Y0.123 Z0 F100\n");
  options.trim_trailing_zeros = false;
  EXPECT_EQ(Write(p, {{0, r}}, options), "G0 X0 Y0 Z0\nG1 X1.000 Y0.123 Z0.000 F100.0\n");
}

TEST(GcodeWriter, UsesDominantLineEndingForNewLines) {
  const Program p = Read("G0 X0 Y0 Z0\r\nG1 X1 F100\r\nX2\r\nM2\r\n");
  RunLineReplacements lines = {{0, {"G1 X1.5 F100", "X2"}}};
  std::string out;
  ASSERT_TRUE(WriteProgramToString(p, lines, &out).ok());
  EXPECT_EQ(out, "G0 X0 Y0 Z0\r\nG1 X1.5 F100\r\nX2\r\nM2\r\n");
}

TEST(GcodeWriter, RejectsReplacementThatDoesNotEndAtRunEnd) {
  const Program p = Read("G0 X0 Y0 Z0\nG1 X1 F100\n");
  G1Replacement r;
  r.points_mm = {Eigen::Vector3d(1.001, 0, 0)};
  r.feed_mm_per_min = {100};
  std::string out;
  const Status status = WriteProgramToString(p, {{0, r}}, WriterOptions(), &out);
  EXPECT_EQ(status.message(), "G1 run 0: replacement does not end at the run's end point");
  r.feed_mm_per_min.clear();
  EXPECT_FALSE(WriteProgramToString(p, {{0, r}}, WriterOptions(), &out).ok());
  EXPECT_FALSE(WriteProgramToString(p, {{3, r}}, WriterOptions(), &out).ok());
}

TEST(GcodeWriter, FileWrittenAtomicallyReadsBackToTheSamePoints) {
  const Program p = Read("G0 X0 Y0 Z0\nG1 X1 Y1 F100\nX2\nM2\n");
  G1Replacement r;
  r.points_mm = {Eigen::Vector3d(1, 0.5, 0), Eigen::Vector3d(1.5, 1, 0), Eigen::Vector3d(2, 1, 0)};
  r.feed_mm_per_min = {100, 100, 100};
  const std::string path = ::testing::TempDir() + "/writer_test_out.ngc";
  ASSERT_TRUE(WriteProgramFile(p, {{0, r}}, WriterOptions(), path).ok());
  Program back;
  ASSERT_TRUE(ReadProgramFile(path, &back).ok());
  ASSERT_EQ(back.toolpath.runs.size(), 1u);
  EXPECT_EQ(back.toolpath.runs[0].points_mm.size(), 4u);
  EXPECT_EQ(back.toolpath.runs[0].points_mm[2], Eigen::Vector3d(1.5, 1, 0));
  for (const auto& entry : std::filesystem::directory_iterator(::testing::TempDir())) {
    EXPECT_EQ(entry.path().string().find("writer_test_out.ngc.tmp"), std::string::npos);
  }
}

TEST(GcodeWriter, FormatNumberNeverPrintsNegativeZero) {
  EXPECT_EQ(FormatNumber(-0.00001, 4, true), "0");
  EXPECT_EQ(FormatNumber(-0.00001, 4, false), "0.0000");
  EXPECT_EQ(FormatNumber(-1.25, 4, true), "-1.25");
  EXPECT_EQ(FormatNumber(10.0, 0, true), "10");
}

}  // namespace
}  // namespace tpfit
