// End-to-end test of `tpfit eval` on a small corpus file.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/apps/command_test_support.h"

namespace {

using tpfit::test::ReadAll;

TEST(EvalCommand, WritesSummaryPointsAndFigures) {
  const std::filesystem::path dir = tpfit::test::EmptiedTempPath("tpfit_eval_test");
  const std::string input = std::string(TPFIT_DATA_DIR) + "/gcode/ledfloor_fusion360_small_contour.nc";
  const std::string command = std::string(TPFIT_BINARY) + " eval " + input + " --tolerance 0.01 --out " +
                              dir.string() + " > " + (dir.string() + ".log") + " 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << ReadAll(dir.string() + ".log");

  const std::string json = ReadAll(dir / "summary.json");
  EXPECT_NE(json.find("\"schema\":\"tpfit.eval.summary\""), std::string::npos);
  EXPECT_NE(json.find("\"schema_version\":4"), std::string::npos);
  EXPECT_NE(json.find("\"path_kind\":\"g01\""), std::string::npos);
  EXPECT_NE(json.find("\"tolerance_mm\":0.01"), std::string::npos);
  for (const char* field : {"\"total\"", "\"runs\"", "\"cycle_time_s\"", "\"max_curvature_per_mm\"",
                            "\"num_corners\"", "\"num_c2_discontinuities\"",
                            "\"num_inflexions_engineering\"", "\"integral_abs_dkds_per_mm\""}) {
    EXPECT_NE(json.find(field), std::string::npos) << field;
  }
  // The contour has G1 moves, so the path has length and takes time.
  EXPECT_EQ(json.find("\"length_mm\":0,"), std::string::npos);
  EXPECT_EQ(json.find("\"cycle_time_s\":0}"), std::string::npos);

  const std::string csv = ReadAll(dir / "points.csv");
  EXPECT_EQ(csv.rfind("run,station,source_index,s_mm,path_s_mm,x_mm,y_mm,z_mm,curvature_per_mm", 0), 0u);
  EXPECT_GT(std::count(csv.begin(), csv.end(), '\n'), 10);
  for (const char* figure : {"eval.png", "eval.svg"}) {
    ASSERT_TRUE(std::filesystem::exists(dir / figure)) << figure;
    EXPECT_GT(std::filesystem::file_size(dir / figure), 1000u) << figure;
  }
  std::filesystem::remove_all(dir);
  std::filesystem::remove(dir.string() + ".log");
}

TEST(EvalCommand, MissingFileFailsWithMessage) {
  const std::filesystem::path dir = tpfit::test::EmptiedTempPath("tpfit_eval_missing");
  const std::string command = std::string(TPFIT_BINARY) + " eval /nonexistent/file.nc --out " +
                              dir.string() + " > " + (dir.string() + ".log") + " 2>&1";
  EXPECT_NE(std::system(command.c_str()), 0);
  EXPECT_NE(ReadAll(dir.string() + ".log").find("nonexistent"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir / "summary.json"));
  std::filesystem::remove(dir.string() + ".log");
}

}  // namespace
