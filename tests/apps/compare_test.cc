// End-to-end test of `tpfit compare` on the small Fusion 360 contour with
// all four methods.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include "tests/apps/command_test_support.h"

namespace {

using tpfit::test::ReadAll;

std::vector<std::string> Split(const std::string& line, char sep) {
  std::vector<std::string> parts;
  std::stringstream in(line);
  for (std::string item; std::getline(in, item, sep);) parts.push_back(item);
  return parts;
}

// Rows of a CSV keyed by column name.
std::vector<std::map<std::string, std::string>> ReadCsv(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = Split(line, ',');
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = Split(line, ',');
    EXPECT_EQ(cells.size(), header.size()) << line;
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < header.size() && i < cells.size(); ++i) row[header[i]] = cells[i];
    rows.push_back(row);
  }
  return rows;
}

TEST(CompareCommand, TableHasEveryMethodAndNoViolationsWhereFitsSucceeded) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("tpfit_compare_test_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const std::string input =
      std::string(TPFIT_DATA_DIR) + "/gcode/ledfloor_fusion360_small_contour.nc";
  const std::string log = dir.string() + ".log";
  const std::string command = std::string(TPFIT_BINARY) + " compare " + input +
                              " --tolerance 0.01 --methods ceres,occ-bsc,occ-var,occ-p2b"
                              " --repeats 2 --out " + dir.string() + " > " + log + " 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << ReadAll(log);

  const auto rows = ReadCsv(dir / "comparison.csv");
  ASSERT_EQ(rows.size(), 4u);
  const std::vector<std::string> methods = {"ceres", "occ-bsc", "occ-var", "occ-p2b"};
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& row = rows[i];
    EXPECT_EQ(row.at("method"), methods[i]);
    for (const char* column :
         {"control_points", "control_points_per_input_point", "max_deviation_mm",
          "mean_deviation_mm", "violations", "fit_time_s_median", "max_curvature_per_mm",
          "integral_abs_dkds_per_mm", "dkds_sign_changes", "blend_failures",
          "max_g2_curvature_relative", "cycle_time_s", "failed_fit_calls"}) {
      ASSERT_EQ(row.count(column), 1u) << column;
      EXPECT_FALSE(row.at(column).empty()) << methods[i] << " " << column;
    }
    EXPECT_EQ(row.at("repeats"), "2");
    // Same input, same subsections for every method.
    EXPECT_EQ(row.at("input_points"), rows[0].at("input_points"));
    EXPECT_EQ(row.at("subsections"), rows[0].at("subsections"));
    EXPECT_EQ(row.at("points_checked"), row.at("input_points"));
    // Whatever failed fell back to geometry that still meets the band.
    EXPECT_EQ(row.at("violations"), "0") << methods[i];
    EXPECT_LE(std::stod(row.at("max_deviation_mm")), 0.01) << methods[i];
    EXPECT_GT(std::stod(row.at("cycle_time_s")), 0.0) << methods[i];
  }
  // Every method fits splines here (occ-var's are degree 5, kept as spline
  // pieces).
  for (std::size_t i : {0u, 1u, 2u, 3u}) {
    EXPECT_GT(std::stoi(rows[i].at("cubic_subsections")), 0) << methods[i];
    EXPECT_GT(std::stoi(rows[i].at("control_points")), 0) << methods[i];
  }
  // A degree-5 spline is not cubic: occ-var's row must still be there, with
  // its (non-cubic) pieces counted as fitted subsections.
  EXPECT_GT(std::stoi(rows[2].at("cubic_subsections")), 0);

  const std::string md = ReadAll(dir / "comparison.md");
  for (const std::string& m : methods) EXPECT_NE(md.find("| " + m + " |"), std::string::npos) << m;
  for (const char* figure : {"compare_curvature.png", "compare_curvature.svg",
                             "compare_topview.png", "compare_topview.svg"}) {
    ASSERT_TRUE(std::filesystem::exists(dir / figure)) << figure;
    EXPECT_GT(std::filesystem::file_size(dir / figure), 1000u) << figure;
  }
  std::filesystem::remove_all(dir);
  std::filesystem::remove(log);
}

TEST(CompareCommand, UnknownMethodIsAUsageFailureNotACrash) {
  const std::string input =
      std::string(TPFIT_DATA_DIR) + "/gcode/ledfloor_fusion360_small_contour.nc";
  const std::string command = std::string(TPFIT_BINARY) + " compare " + input +
                              " --methods ceres,nonsense > /dev/null 2>&1";
  const int rc = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(rc));
  EXPECT_NE(WEXITSTATUS(rc), 0);
  EXPECT_LT(WEXITSTATUS(rc), 128);
}

}  // namespace
