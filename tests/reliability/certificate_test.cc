// The tolerance certificate of `tpfit fit`: what the header comment and
// fit.json claim is re-checked here, independently of the fitter and of
// evaluation/tolerance_check.h, by an exact point-to-segment distance from
// every input G1 point to the written (and re-read) output polyline.

#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <string>

#include "evaluation/tolerance_check.h"
#include "geometry/polyline.h"
#include "io/gcode_reader.h"
#include "tests/reliability/fit_output_support.h"

namespace tpfit {
namespace {

namespace fs = std::filesystem;

constexpr double kToleranceMm = 0.01;
constexpr double kReportSlackMm = 1e-9;  // the header prints %.6g

struct Certificate {
  double max_deviation_mm = -1.0;
  long violations = -1;
};

Certificate FromHeader(const std::string& text) {
  std::smatch m;
  Certificate c;
  static const std::regex re("max deviation ([-0-9.eE+]+) mm.*violations ([0-9]+)\\)");
  if (std::regex_search(text, m, re)) {
    c.max_deviation_mm = std::stod(m[1]);
    c.violations = std::stol(m[2]);
  }
  return c;
}

Certificate FromFitJson(const std::string& json) {
  Certificate c;
  const std::size_t at = json.find("\"certificate\":{");
  if (at == std::string::npos) return c;
  const std::string body = json.substr(at, json.find('}', at) - at);
  std::smatch m;
  if (std::regex_search(body, m, std::regex("\"violations\":([0-9]+)"))) c.violations = std::stol(m[1]);
  if (std::regex_search(body, m, std::regex("\"max_deviation_mm\":([-0-9.eE+]+)"))) {
    c.max_deviation_mm = std::stod(m[1]);
  }
  return c;
}

// A degree-1 B-spline through `points` (chord-length knots).
BSplineCurve PolylineCurve(const std::vector<Eigen::Vector3d>& points) {
  BSplineCurve c;
  c.degree = 1;
  c.control_points = points;
  const std::vector<double> t = ChordLengthParameters(points);
  c.knots.push_back(t.front());
  c.knots.insert(c.knots.end(), t.begin(), t.end());
  c.knots.push_back(t.back());
  return c;
}

class Certified : public ::testing::TestWithParam<const char*> {};

TEST_P(Certified, HeaderAndJsonAgreeWithAnIndependentExactRecheck) {
  const fs::path input = fs::path(TPFIT_DATA_DIR) / "gcode" / GetParam();
  const fs::path dir = testing::FreshTempDir("certificate");
  const testing::ChildResult r = testing::FitWithBinary(
      input, kToleranceMm, dir / "out.nc", {"--out", (dir / "art").string(), "--figures=false"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string text = testing::ReadWholeFile(dir / "out.nc");
  const Certificate header = FromHeader(text.substr(0, text.find('\n', text.find("(tpfit"))));
  const Certificate json = FromFitJson(testing::ReadWholeFile(dir / "art" / "fit.json"));
  EXPECT_EQ(header.violations, 0);
  EXPECT_EQ(json.violations, 0);
  ASSERT_GE(header.max_deviation_mm, 0.0);
  // The header prints %.6g: up to half a unit in the 6th significant digit,
  // 5e-6 relative.
  EXPECT_NEAR(header.max_deviation_mm, json.max_deviation_mm, 5e-6 * json.max_deviation_mm);
  EXPECT_LE(json.max_deviation_mm, kToleranceMm);

  Program in, out;
  ASSERT_TRUE(ReadProgramFile(input.string(), &in).ok());
  ASSERT_TRUE(ReadProgramFile((dir / "out.nc").string(), &out).ok());
  ASSERT_EQ(in.toolpath.runs.size(), out.toolpath.runs.size());
  double worst = 0.0;
  std::size_t checked = 0;
  for (std::size_t k = 0; k < in.toolpath.runs.size(); ++k) {
    for (const Eigen::Vector3d& p : in.toolpath.runs[k].points_mm) {
      const double d = testing::PointPolylineDistance(p, out.toolpath.runs[k].points_mm);
      ASSERT_LE(d, kToleranceMm) << "run " << k << " point " << p.transpose();
      worst = std::max(worst, d);
      ++checked;
    }
  }
  EXPECT_GT(checked, 0u);
  // The certificate measures the very polyline that was printed, so it can
  // be no smaller than the exact distance (within printing of %.17g).
  EXPECT_GE(json.max_deviation_mm + kReportSlackMm, worst);
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(SmallCorpus, Certified,
                         ::testing::Values("ledfloor_fusion360_small_contour.nc",
                                           "linuxcnc_blur_torus_finish_inch.ngc",
                                           "gsender_carbidecreate_vcarve.nc"));

// The CLI's own guards (chord share, printing round-off vs tolerance,
// polyline fallback pieces) stop every attempt to make `tpfit fit` emit a
// violating fit (measured: --decimals 0/1 is refused up front, chord_share
// 0.9 still fits). So the refusal rests on CheckTolerance seeing a
// violation; this checks that it does, on output moved out of the band.
TEST(Certificate, CheckToleranceCountsEveryPointOutsideTheBand) {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i <= 50; ++i) points.emplace_back(0.2 * i, 0.05 * std::sin(0.3 * i), 0.0);
  const BSplineCurve exact = PolylineCurve(points);
  const ToleranceCheck pass = CheckTolerance({exact}, points, kToleranceMm);
  EXPECT_EQ(pass.violations, 0u);
  EXPECT_LE(pass.max_deviation_mm, 1e-12);

  constexpr double kShiftMm = 3.0 * kToleranceMm;
  std::vector<Eigen::Vector3d> moved = points;
  for (Eigen::Vector3d& p : moved) p.z() += kShiftMm;
  const ToleranceCheck fail = CheckTolerance({PolylineCurve(moved)}, points, kToleranceMm);
  EXPECT_EQ(fail.violations, points.size());
  EXPECT_NEAR(fail.max_deviation_mm, kShiftMm, 1e-9);

  // One point pushed out: exactly one violation, found even though the
  // neighbours pass.
  moved = points;
  moved[25].y() += kShiftMm * 10;
  const ToleranceCheck one = CheckTolerance({PolylineCurve(moved)}, points, kToleranceMm);
  EXPECT_EQ(one.violations, 1u);
  EXPECT_EQ(one.worst_point, 25u);
}

// A curve that loops on the input line itself holds the band both ways and
// is counted as running backwards; the polyline curve of the same points is
// not, nor is a smooth curve that only leans inside the band.
TEST(Certificate, ACurveLoopingInsideTheBandIsCountedAsRunningBackwards) {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i <= 20; ++i) points.emplace_back(0.5 * i, 0.0, 0.0);
  BSplineCurve loop;
  loop.degree = 3;
  loop.control_points = {{0, 0, 0}, {4, 0, 0}, {6, 0, 0}, {2, 0, 0}, {8, 0, 0}, {10, 0, 0}};
  loop.knots = {0, 0, 0, 0, 1.0 / 3, 2.0 / 3, 1, 1, 1, 1};
  // Independently: x' < 0 somewhere on the loop.
  bool goes_back = false;
  Eigen::Vector3d d[2];
  for (double u = 0.0; u <= 1.0; u += 1e-3) {
    loop.EvaluateDerivatives(u, 1, d);
    goes_back = goes_back || d[1].x() < 0.0;
  }
  ASSERT_TRUE(goes_back);
  const ToleranceCheck looped = CheckTolerance({loop}, points, kToleranceMm);
  EXPECT_TRUE(looped.passed());
  EXPECT_EQ(looped.backward_curves, 1u);
  const ToleranceCheck straight = CheckTolerance({PolylineCurve(points)}, points, kToleranceMm);
  EXPECT_EQ(straight.backward_curves, 0u);
  BSplineCurve lean = loop;
  lean.control_points = {{0, 0, 0}, {2, 0.5 * kToleranceMm, 0}, {4, 0, 0}, {6, -0.5 * kToleranceMm, 0},
                         {8, 0, 0}, {10, 0, 0}};
  const ToleranceCheck leaning = CheckTolerance({lean}, points, kToleranceMm);
  EXPECT_TRUE(leaning.passed());
  EXPECT_EQ(leaning.backward_curves, 0u);
}

}  // namespace
}  // namespace tpfit
