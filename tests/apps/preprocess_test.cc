// End-to-end test of `tpfit preprocess` on a small corpus file.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

namespace {

std::string Slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t CountLines(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

int RunPreprocess(const std::string& args, const std::filesystem::path& log) {
  const std::string command =
      std::string(TPFIT_BINARY) + " preprocess " + args + " > " + log.string() + " 2>&1";
  return std::system(command.c_str());
}

TEST(PreprocessCommand, WritesBreaksSubsectionsSmoothedPointsAndFigures) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("tpfit_preprocess_test_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const std::string input =
      std::string(TPFIT_DATA_DIR) + "/gcode/ledfloor_fusion360_small_contour.nc";
  ASSERT_EQ(RunPreprocess(input + " --out " + dir.string(), dir.string() + ".log"), 0)
      << Slurp(dir.string() + ".log");
  const std::string points = Slurp(dir / "points.csv");
  const std::string hbps = Slurp(dir / "hbps.csv");
  const std::string subs = Slurp(dir / "subsections.csv");
  const std::string json = Slurp(dir / "summary.json");
  ASSERT_GT(CountLines(points), 10u);
  EXPECT_EQ(points.rfind("run,pos,index,x_mm", 0), 0u);
  EXPECT_GT(CountLines(hbps), 2u);  // header + at least the two ends of a run
  EXPECT_GT(CountLines(subs), 1u);
  // The options under their registry keys.
  EXPECT_NE(json.find("\"preprocess.smoothing.method\":\"exact\""), std::string::npos);
  EXPECT_NE(json.find("\"preprocess.smoothing.mu\":0.8"), std::string::npos);
  EXPECT_NE(json.find("\"unusable_smoothings\":0"), std::string::npos);
  EXPECT_GT(CountLines(Slurp(dir / "mu_sweep.csv")), 1u);
  for (const char* fig : {"preprocess_path.png", "preprocess_path.svg", "preprocess_mu.png",
                          "preprocess_mu.svg"}) {
    EXPECT_GT(std::filesystem::file_size(dir / fig), 1000u) << fig;
  }
  std::filesystem::remove_all(dir);
}

TEST(PreprocessCommand, RejectsBadOptionsWithUsageError) {
  const std::string input =
      std::string(TPFIT_DATA_DIR) + "/gcode/ledfloor_fusion360_small_contour.nc";
  const std::filesystem::path log = std::filesystem::temp_directory_path() /
                                    ("tpfit_preprocess_bad_" + std::to_string(::getpid()));
  EXPECT_NE(RunPreprocess(input + " --smoothing_method sqp --figures=false", log), 0);
  EXPECT_NE(Slurp(log).find("smoothing_method"), std::string::npos);
  EXPECT_NE(RunPreprocess(input + " --subsection_min_points 20 --figures=false", log), 0);
  std::filesystem::remove(log);
}

}  // namespace
