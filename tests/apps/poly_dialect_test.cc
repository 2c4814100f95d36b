// `tpfit fit --dialect sinumerik_poly` on real CAM data: one POLY block per
// knot span of every fitted cubic, certified inside the band both ways, and
// fewer motion blocks than the same file in BSPLINE (a block per control
// point).

#include <gtest/gtest.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "tests/apps/command_test_support.h"

namespace {

using tpfit::test::ReadAll;

struct Written {
  std::size_t motion_blocks = 0;  // lines with an axis word or PO[
  std::size_t poly_blocks = 0;    // lines from a POLY line up to its closing G1
};

Written CountBlocks(const std::filesystem::path& program) {
  Written w;
  std::istringstream in(ReadAll(program));
  bool in_poly = false;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();  // the input's CRLF is kept
    if (line.empty() || line[0] == ';' || line[0] == '(') continue;
    if (line.rfind("POLY ", 0) == 0) in_poly = true;
    if (line == "G1") in_poly = false;
    const bool motion = line.find("PO[") != std::string::npos ||
                        line.find_first_of("XYZ") != std::string::npos;
    w.motion_blocks += motion;
    w.poly_blocks += in_poly && motion;
  }
  return w;
}

// Knot spans of the cubic pieces in splines.json (distinct breakpoints - 1).
std::size_t CubicSpans(const std::filesystem::path& splines, std::size_t* cubics) {
  const YAML::Node doc = YAML::LoadFile(splines.string());
  std::size_t spans = 0;
  *cubics = 0;
  for (const YAML::Node& p : doc["pieces"]) {
    if (p["degree"].as<int>() < 2) continue;
    ++*cubics;
    const std::vector<double> knots = p["knots"].as<std::vector<double>>();
    spans += std::set<double>(knots.begin(), knots.end()).size() - 1;
  }
  return spans;
}

TEST(PolyDialect, OneBlockPerKnotSpanCertifiedAndFewerBlocksThanBSpline) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("tpfit_poly_dialect_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  // The first 2,000 lines of the LinuxCNC ball-nose finishing pass, at twice
  // its CAM tolerance (0.0476 mm): corners every few moves, so many short
  // cubics, where POLY saves the most.
  const std::filesystem::path input = dir / "lhchips_head.ngc";
  {
    std::ifstream in(std::string(TPFIT_DATA_DIR) + "/gcode/linuxcnc_lhchips_ballnose_finish.ngc");
    std::ofstream out(input);
    std::string line;
    for (int i = 0; i < 2000 && std::getline(in, line); ++i) out << line << "\n";
    out << "M2\n";
  }
  const std::string common = "fit " + input.string() + " --tolerance 0.0476 --figures=false";
  for (const char* dialect : {"sinumerik", "sinumerik_poly"}) {
    const std::string d = dialect;
    ASSERT_EQ(tpfit::test::RunTpfitCommand(common + " --dialect " + d + " -o " +
                                               (dir / (d + ".mpf")).string() + " --out " +
                                               (dir / d).string(),
                                           dir / "log"),
              0)
        << ReadAll(dir / "log");
  }
  const YAML::Node report = YAML::LoadFile((dir / "sinumerik_poly" / "fit.json").string());
  EXPECT_EQ(report["dialect"].as<std::string>(), "sinumerik_poly");
  const YAML::Node cert = report["certificate"];
  EXPECT_EQ(cert["violations"].as<int>(), 0);
  EXPECT_EQ(cert["path_violations"].as<int>(), 0);
  EXPECT_LE(cert["path_max_deviation_mm"].as<double>(), 0.0476);

  std::size_t cubics = 0;
  const std::size_t spans = CubicSpans(dir / "sinumerik_poly" / "splines.json", &cubics);
  ASSERT_GT(cubics, 10u);
  const Written poly = CountBlocks(dir / "sinumerik_poly.mpf");
  const Written bspline = CountBlocks(dir / "sinumerik.mpf");
  EXPECT_EQ(poly.poly_blocks, spans);
  // BSPLINE writes n-1 blocks for n control points, POLY n-3 for a cubic:
  // at least one block fewer a cubic even if the two fits differ a little.
  EXPECT_LT(poly.motion_blocks + cubics, bspline.motion_blocks)
      << poly.motion_blocks << " POLY vs " << bspline.motion_blocks << " BSPLINE blocks, "
      << cubics << " cubics";
  std::filesystem::remove_all(dir);
}

}  // namespace
