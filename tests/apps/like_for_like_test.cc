// End to end: a circle given as a G01 program, fitted by `tpfit fit` (its
// splines, output/ of --out) and printed by the g1 dialect (evaluated again
// by `tpfit eval` at the input's station spacing) has one curvature on all
// three sides.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "tests/apps/command_test_support.h"

namespace {

using tpfit::test::ReadAll;

constexpr double kRadiusMm = 5.0;
constexpr double kSpacingMm = 0.2;
// The input is printed with 4 decimals: a rounding of 5e-5 mm moves a
// three-point curvature over 0.2 mm chords by up to 4 * 5e-5 / c^2 (2.5 %),
// its mean far less. The fit is printed with 6: the g1 writer leaves chords
// as short as 0.05 mm at span ends, where 4 decimals weigh most.
constexpr double kMeanRelTol = 0.01;
constexpr double kMedianRelTol = 0.01;

// A number field of the "total" object of a summary.json (or a top-level one).
double Field(const std::string& json, const std::string& name, bool in_total) {
  std::size_t from = in_total ? json.find("\"total\":{") : 0;
  EXPECT_NE(from, std::string::npos);
  const std::size_t at = json.find("\"" + name + "\":", from);
  EXPECT_NE(at, std::string::npos) << name;
  return std::strtod(json.c_str() + at + name.size() + 3, nullptr);
}

// Median of the defined station curvatures of a points.csv.
double MedianCurvature(const std::filesystem::path& csv) {
  std::istringstream in(ReadAll(csv));
  std::string line;
  std::getline(in, line);
  std::size_t column = 0;
  for (std::size_t at = 0; line.compare(at, 17, "curvature_per_mm,") != 0; at = line.find(',', at) + 1) {
    ++column;
  }
  std::vector<double> k;
  while (std::getline(in, line)) {
    std::size_t at = 0;
    for (std::size_t c = 0; c < column; ++c) at = line.find(',', at) + 1;
    const double v = std::strtod(line.c_str() + at, nullptr);
    if (std::isfinite(v)) k.push_back(v);
  }
  EXPECT_FALSE(k.empty());
  std::nth_element(k.begin(), k.begin() + k.size() / 2, k.end());
  return k[k.size() / 2];
}

void RunTpfit(const std::string& args, const std::filesystem::path& log) {
  const std::string command = std::string(TPFIT_BINARY) + " " + args + " > " + log.string() + " 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << command << "\n" << ReadAll(log);
}

TEST(LikeForLikeCommand, CircleHasOneCurvatureAsG01AsSplineAndAsPrintedChords) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("tpfit_like_for_like_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const int points = static_cast<int>(std::ceil(2 * M_PI * kRadiusMm / kSpacingMm));
  {
    std::ofstream g(dir / "circle.nc");
    g << "G21 G90 G17\nG0 X" << kRadiusMm << " Y0 Z0\nG1 F1000\n";
    char line[96];
    for (int i = 1; i <= points; ++i) {
      const double t = 2 * M_PI * i / points;
      std::snprintf(line, sizeof(line), "G1 X%.4f Y%.4f\n", kRadiusMm * std::cos(t), kRadiusMm * std::sin(t));
      g << line;
    }
    g << "M2\n";
  }
  const std::string circle = (dir / "circle.nc").string();
  RunTpfit("fit " + circle + " --tolerance 0.01 --decimals 6 -o " + (dir / "fitted.nc").string() + " --out " +
          (dir / "fit").string() + " --figures=false",
      dir / "fit.log");
  const std::string input = ReadAll(dir / "fit/input/summary.json");
  const std::string output = ReadAll(dir / "fit/output/summary.json");
  const double h = Field(input, "station_spacing_mm", false);
  EXPECT_NEAR(Field(output, "station_spacing_mm", false), h, 1e-12);  // the output seen alike
  char spacing[32];
  std::snprintf(spacing, sizeof(spacing), "%.17g", h);
  RunTpfit("eval " + (dir / "fitted.nc").string() + " --station_spacing_mm " + spacing + " --out " +
          (dir / "printed").string() + " --figures=false",
      dir / "eval.log");
  const std::string printed = ReadAll(dir / "printed/summary.json");
  EXPECT_NEAR(Field(printed, "station_spacing_mm", false), h, 1e-12);

  // The maximum is the fit's, not the estimator's: the fitted run's free
  // ends overshoot (k R up to 1.5 near s = 0), and the printed chords see
  // that peak at their own vertices. Mean and median compare the estimators.
  for (const std::string* side : {&input, &output, &printed}) {
    EXPECT_NEAR(Field(*side, "mean_curvature_per_mm", true) * kRadiusMm, 1.0, kMeanRelTol);
    EXPECT_EQ(Field(*side, "num_inflexions_math", true), 0.0);
  }
  for (const char* side : {"fit/input", "fit/output", "printed"}) {
    EXPECT_NEAR(MedianCurvature(dir / side / "points.csv") * kRadiusMm, 1.0, kMedianRelTol) << side;
  }
  std::filesystem::remove_all(dir);
}

// The input side of `tpfit fit --out` is the program as `tpfit eval` sees it,
// whatever the fit did: the same numbers for both fit methods (which break
// at different points and replace different runs), and the same as eval's.
// The sample has runs too short to replace, so passed-through runs count.
TEST(LikeForLikeCommand, InputSideIsTheSameForEveryMethodAndEqualsEval) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("tpfit_input_side_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string file = std::string(TPFIT_DATA_DIR) + "/gcode/gsender_carbidecreate_vcarve.nc";
  RunTpfit("eval " + file + " --tolerance 0.05 --out " + (dir / "eval").string() + " --figures=false",
           dir / "eval.log");
  const std::string eval = ReadAll(dir / "eval/summary.json");
  std::string input[2];
  const char* methods[2] = {"span", "paper"};
  for (int m = 0; m < 2; ++m) {
    const std::filesystem::path out = dir / methods[m];
    RunTpfit("fit " + file + " --tolerance 0.05 --set method=" + methods[m] + " -o " +
                 (dir / (std::string(methods[m]) + ".nc")).string() + " --out " + out.string() +
                 " --figures=false",
             dir / "fit.log");
    input[m] = ReadAll(out / "input/summary.json");
  }
  for (const char* name : {"num_points", "length_mm", "num_corners", "num_hard_breaks",
                           "num_c2_discontinuities", "num_inflexions_math",
                           "num_inflexions_engineering", "max_curvature_per_mm",
                           "integral_abs_dkds_per_mm", "cycle_time_s"}) {
    const double e = Field(eval, name, true);
    EXPECT_EQ(Field(input[0], name, true), e) << name << " (span)";
    EXPECT_EQ(Field(input[1], name, true), e) << name << " (paper)";
  }
  EXPECT_GT(Field(eval, "num_hard_breaks", true), 0.0);
  std::filesystem::remove_all(dir);
}

}  // namespace
