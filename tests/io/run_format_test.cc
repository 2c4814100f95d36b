// Per-run output format (issue 16, item 3): a run keeps the decimals of its
// input and is printed in its own units.
#include "io/dialects/run_format.h"

#include <gtest/gtest.h>

#include "io/gcode_reader.h"

namespace tpfit {
namespace {

Program Read(const std::string& text) {
  Program program;
  const Status s = ReadProgramText(text, "r.nc", &program);
  EXPECT_TRUE(s.ok()) << s.message();
  return program;
}

TEST(RunFormat, DecimalsComeFromTheRunsWordsAndFromAxesSetBeforeIt) {
  // Z is set before the run at 6 decimals; the run's own words have 2.
  const Program p = Read("G21 G90\nG0 X0 Y0 Z-1.123456\nG1 X1.5 F100\nX2.25\nX3.1\nM2\n");
  ASSERT_EQ(p.toolpath.runs.size(), 1u);
  EXPECT_EQ(RunInputDecimals(p, p.toolpath.runs[0]), 6);
  const Program coarse = Read("G21 G90\nG0 X0 Y0 Z-1\nG1 X1.5 F100\nX2.25\nX3.1\nM2\n");
  EXPECT_EQ(RunInputDecimals(coarse, coarse.toolpath.runs[0]), 2);
  GcodeFormat mm;
  EXPECT_EQ(RunOutputFormat(coarse, coarse.toolpath.runs[0], mm).coordinate_decimals, 4);
  EXPECT_EQ(RunOutputFormat(p, p.toolpath.runs[0], mm).coordinate_decimals, 6);
}

TEST(RunFormat, InchRunOfAMillimetreProgramGetsItsOwnUnitsAndTwoMoreDecimals) {
  const Program p =
      Read("G21 G90\nG0 X0 Y0 Z0\nG1 X1 F100\nX2\nX3\nG20\nX0.2 Y0.1\nX0.3 Y0.2\nX0.4\nM2\n");
  ASSERT_EQ(p.toolpath.runs.size(), 2u);
  GcodeFormat mm;  // the program's format: mm, 4 decimals
  const GcodeFormat inch = RunOutputFormat(p, p.toolpath.runs[1], mm);
  EXPECT_EQ(inch.units, LengthUnits::kInch);
  EXPECT_EQ(inch.coordinate_decimals, 6);
  const GcodeFormat first = RunOutputFormat(p, p.toolpath.runs[0], mm);
  EXPECT_EQ(first.units, LengthUnits::kMillimetre);
  EXPECT_EQ(first.coordinate_decimals, 4);
}

}  // namespace
}  // namespace tpfit
