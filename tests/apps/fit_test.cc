// End-to-end tests of `tpfit fit`, the main job, on real corpus files: exit
// status, certificate, pass-through, and LinuxCNC's rs274 reading the fitted
// fine-G1 output back, its points within the tolerance of our splines.

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "geometry/bspline_curve.h"
#include "geometry/curve_distance_query.h"
#include "tests/io/rs274_canon_support.h"
#include "tests/apps/command_test_support.h"

namespace tpfit {
namespace {

using tpfit::test::ReadAll;
const auto& RunTpfit = tpfit::test::RunTpfitCommand;

constexpr double kTolerance = 0.01;  // mm

// An empty directory of this process's own (EmptiedTempPath, created).
std::filesystem::path FreshDirectory(const std::string& name) {
  const std::filesystem::path dir = tpfit::test::EmptiedTempPath(name);
  std::filesystem::create_directories(dir);
  return dir;
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) {
    if (!l.empty() && l.back() == '\r') l.pop_back();
    lines.push_back(l);
  }
  return lines;
}

std::vector<BSplineCurve> ReadSplines(const std::filesystem::path& path) {
  const YAML::Node doc = YAML::LoadFile(path.string());
  std::vector<BSplineCurve> curves;
  for (const YAML::Node& p : doc["pieces"]) {
    BSplineCurve c;
    c.degree = p["degree"].as<int>();
    c.knots = p["knots"].as<std::vector<double>>();
    for (const YAML::Node& cp : p["control_points"]) {
      c.control_points.emplace_back(cp[0].as<double>(), cp[1].as<double>(), cp[2].as<double>());
    }
    curves.push_back(c);
  }
  return curves;
}

class FitCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = FreshDirectory("tpfit_fit_test");
    input_ = std::string(TPFIT_DATA_DIR) + "/gcode/ledfloor_fusion360_wall_contour_pocket.nc";
    output_ = dir_ / "fitted.nc";
    ASSERT_EQ(RunTpfit("fit " + input_ + " --tolerance 0.01 -o " + output_.string() + " --out " +
                      (dir_ / "report").string() + " --figures=false",
                  dir_ / "log"),
              0)
        << ReadAll(dir_ / "log");
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::filesystem::path dir_;
  std::string input_;
  std::filesystem::path output_;
};

TEST_F(FitCommand, WritesTheCertificateInTheHeaderAndTheReport) {
  const std::vector<std::string> out = Lines(ReadAll(output_));
  ASSERT_FALSE(out.empty());
  EXPECT_EQ(out[0].rfind("(tpfit ", 0), 0u) << out[0];
  EXPECT_NE(out[0].find("violations 0)"), std::string::npos) << out[0];
  const YAML::Node report = YAML::LoadFile((dir_ / "report" / "fit.json").string());
  EXPECT_EQ(report["schema"].as<std::string>(), "tpfit.fit.report");
  EXPECT_EQ(report["certificate"]["violations"].as<int>(), 0);
  EXPECT_LE(report["certificate"]["max_deviation_mm"].as<double>(), kTolerance);
  EXPECT_GT(report["certificate"]["points_checked"].as<int>(), 1000);
  EXPECT_GT(report["totals"]["control_points"].as<int>(), 0);
}

TEST_F(FitCommand, EveryInputLineThatIsNotAFittedRunIsKeptInOrder) {
  const std::vector<std::string> in = Lines(ReadAll(input_));
  const std::vector<std::string> out = Lines(ReadAll(output_));
  // Output lines that also occur in the input must be an order-preserving
  // subsequence of it; the input's non-G1 lines must all be there.
  std::size_t j = 0;
  std::size_t matched = 0;
  for (const std::string& line : out) {
    const auto it = std::find(in.begin() + j, in.end(), line);
    if (it != in.end() && line.rfind("(tpfit", 0) != 0) {
      j = static_cast<std::size_t>(it - in.begin()) + 1;
      ++matched;
    }
  }
  std::size_t non_g1 = 0;
  for (const std::string& line : in) {
    const bool g1ish = line.rfind("G1", 0) == 0 || line.rfind("X", 0) == 0 ||
                       line.rfind("Y", 0) == 0 || line.rfind("Z", 0) == 0;
    if (!g1ish) ++non_g1;
  }
  EXPECT_GE(matched, non_g1);
}

TEST_F(FitCommand, Rs274ReadsTheFittedOutputAndItsPointsLieOnOurSplines) {
  ASSERT_EQ(std::system("command -v rs274 > /dev/null 2>&1"), 0)
      << "rs274 not found: install Debian's linuxcnc-uspace (scripts/install-deps.sh does)";
  const std::string text = ReadAll(output_);
  const std::filesystem::path numbered = dir_ / "numbered.ngc";
  std::ofstream(numbered) << testing::NumberLinesForRs274(text) << "M2\n";
  const std::string canon_path = (dir_ / "canon.txt").string();
  ASSERT_EQ(std::system(("rs274 -g " + numbered.string() + " > " + canon_path + " 2> " +
                         (dir_ / "rs274.err").string())
                            .c_str()),
            0)
      << ReadAll(dir_ / "rs274.err");
  const std::vector<testing::CanonMove> canon = testing::ParseCanon(ReadAll(canon_path));
  // Lines the fit wrote (not in the input) are the fine-G1 chords.
  const std::vector<std::string> in = Lines(ReadAll(input_));
  const std::set<std::string> input_lines(in.begin(), in.end());
  const std::vector<std::string> out = Lines(text);
  const std::vector<BSplineCurve> splines = ReadSplines(dir_ / "report" / "splines.json");
  ASSERT_FALSE(splines.empty());
  std::vector<std::unique_ptr<CurveDistanceQuery>> queries;
  for (const BSplineCurve& c : splines) queries.push_back(std::make_unique<CurveDistanceQuery>(c));
  std::size_t checked = 0;
  double worst = 0.0;
  for (const testing::CanonMove& m : canon) {
    if (m.kind != testing::CanonMove::Kind::kFeed || m.n < 1 ||
        m.n > static_cast<int>(out.size()) || input_lines.count(out[m.n - 1]) > 0) {
      continue;
    }
    double best = 1e300;
    for (const auto& q : queries) best = std::min(best, q->Project(m.end).distance_mm);
    worst = std::max(worst, best);
    ++checked;
  }
  EXPECT_GT(checked, 500u);
  // The chords' corners lie on the splines up to printing (4 decimals) and
  // rs274's own 4-decimal rounding.
  EXPECT_LT(worst, kTolerance);
  EXPECT_LT(worst, 2e-4);
}

TEST(FitCommandErrors, MissingInputAndBadTolerancesFailWithoutOutput) {
  const std::filesystem::path dir = FreshDirectory("tpfit_fit_errors");
  const std::string input = std::string(TPFIT_DATA_DIR) + "/gcode/ledfloor_fusion360_small_contour.nc";
  const std::string out = (dir / "o.nc").string();
  EXPECT_EQ(RunTpfit("fit /no/such/file.nc --tolerance 0.01 -o " + out, dir / "log"), 3);
  EXPECT_NE(ReadAll(dir / "log").find("/no/such/file.nc"), std::string::npos);
  // A bad option on the command line is a usage error (exit 1) naming the flag and key.
  EXPECT_EQ(RunTpfit("fit " + input + " --tolerance 0 -o " + out, dir / "log"), 1);
  EXPECT_NE(ReadAll(dir / "log").find("--tolerance: 'tolerance_mm'"), std::string::npos);
  EXPECT_EQ(RunTpfit("fit " + input + " --tolerance -1 -o " + out, dir / "log"), 1);
  // A band narrower than the printed resolution cannot be met: reported.
  EXPECT_EQ(RunTpfit("fit " + input + " --tolerance 1e-6 -o " + out, dir / "log"), 2);
  EXPECT_NE(ReadAll(dir / "log").find("too small"), std::string::npos) << ReadAll(dir / "log");
  EXPECT_EQ(RunTpfit("fit " + input + " --tolerance 0.01", dir / "log"), 1);  // no -o
  EXPECT_FALSE(std::filesystem::exists(out));
  std::filesystem::remove_all(dir);
}

// gflags keeps only the last of a repeated string flag; tpfit folds every
// --set together, so each is applied, and a key in two of them is refused.
TEST(FitCommandOptions, RepeatedSetFlagsAreAllAppliedAndAKeyInTwoIsRefused) {
  const std::filesystem::path dir = FreshDirectory("tpfit_fit_repeated_set");
  const std::string input = std::string(TPFIT_DATA_DIR) + "/gcode/ledfloor_fusion360_small_contour.nc";
  const std::string out = (dir / "o.nc").string();
  ASSERT_EQ(RunTpfit("fit " + input + " -o " + out + " --out " + (dir / "r").string() +
                         " --figures=false --set method=paper --set=tolerance_mm=0.05 "
                         "-set soft_break_tangent_window=4",
                     dir / "log"),
            0)
      << ReadAll(dir / "log");
  const YAML::Node options = YAML::LoadFile((dir / "r" / "fit.json").string())["options"];
  EXPECT_EQ(options["method"].as<std::string>(), "paper");
  EXPECT_DOUBLE_EQ(options["tolerance_mm"].as<double>(), 0.05);
  EXPECT_EQ(options["soft_break_tangent_window"].as<int>(), 4);

  std::filesystem::remove(out);
  EXPECT_EQ(RunTpfit("fit " + input + " -o " + out + " --set method=paper --set method=span",
                     dir / "log"),
            1);
  EXPECT_NE(ReadAll(dir / "log").find("'method' given twice"), std::string::npos)
      << ReadAll(dir / "log");
  EXPECT_FALSE(std::filesystem::exists(out));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace tpfit
