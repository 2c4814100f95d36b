#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "geometry/bezier_span.h"
#include "io/dialects/linuxcnc_dialect.h"
#include "tests/io/dialect_test_support.h"

namespace tpfit {
namespace {

using dialect_test::DenseSamples;
using dialect_test::ParseWords;
using dialect_test::PointPolylineDistance;
using dialect_test::Words;

constexpr int kDenseSamplesPerCurve = 100000;
constexpr int kFineDecimals = 8;
// Reading our own text back: 8 printed decimals, 1e-6 mm allowed.
constexpr double kReadBackToleranceMm = 1e-6;
// LinuxCNC's flattened points vs our curve at 4 printed decimals.
constexpr double kInterpreterToleranceMm = 1e-4;
constexpr int kSamplesPerSegment = 200;
const char kPython[] = "/usr/bin/python3";

// Reads our G5.2 text back: a Bezier curve per G5.2..G5.3 group, control
// point 0 being the current position (the start point we are given).
std::vector<std::vector<Eigen::Vector3d>> ReadBezierGroups(const std::vector<std::string>& lines,
                                                           const Eigen::Vector3d& start,
                                                           int expected_order) {
  std::vector<std::vector<Eigen::Vector3d>> groups;
  Eigen::Vector3d current = start;
  std::vector<Eigen::Vector3d> group;
  bool open = false;
  for (const std::string& line : lines) {
    const Words w = ParseWords(line);
    if (w.Has("G") && w.Get("G") == 5.3) {
      EXPECT_TRUE(open) << line;
      groups.push_back(group);
      current = group.back();
      open = false;
      continue;
    }
    if (w.Has("G") && w.Get("G") == 5.2) {
      EXPECT_FALSE(open) << line;
      EXPECT_EQ(w.Get("L"), expected_order) << line;
      group = {current};
      open = true;
    }
    if (!open) continue;
    EXPECT_FALSE(w.Has("Z")) << "G5.2 may not move Z: " << line;
    EXPECT_EQ(w.Get("P"), 1.0) << line;
    group.emplace_back(w.Get("X"), w.Get("Y"), start.z());
  }
  EXPECT_FALSE(open) << "unterminated G5.2";
  return groups;
}

Eigen::Vector3d EvaluateBezier(std::vector<Eigen::Vector3d> b, double t) {
  for (std::size_t r = 1; r < b.size(); ++r) {
    for (std::size_t j = 0; j + r < b.size(); ++j) b[j] = (1 - t) * b[j] + t * b[j + 1];
  }
  return b[0];
}

TEST(LinuxCncDialect, EmittedBezierSegmentsReproduceTheCurve) {
  GcodeFormat format;
  format.coordinate_decimals = kFineDecimals;
  for (const BSplineCurve& curve : {dialect_test::PlanarCubic(), dialect_test::PlanarQuadratic()}) {
    std::vector<std::string> lines;
    ASSERT_TRUE(AppendLinuxCncPiece({curve, 900.0}, 1e-6, format, &lines).ok());
    EXPECT_NE(lines.front().find(" F900."), std::string::npos) << lines.front();
    const std::vector<double> breaks = curve.Breakpoints();
    const auto groups = ReadBezierGroups(lines, curve.control_points.front(), curve.degree + 1);
    ASSERT_EQ(groups.size() + 1, breaks.size());
    double worst = 0.0;
    for (std::size_t s = 0; s < groups.size(); ++s) {
      ASSERT_EQ(static_cast<int>(groups[s].size()), curve.degree + 1);
      for (int i = 0; i <= kSamplesPerSegment; ++i) {
        const double t = static_cast<double>(i) / kSamplesPerSegment;
        const Eigen::Vector3d ours = curve.Evaluate(breaks[s] + t * (breaks[s + 1] - breaks[s]));
        worst = std::max(worst, (EvaluateBezier(groups[s], t) - ours).norm());
      }
    }
    EXPECT_LE(worst, kReadBackToleranceMm);
  }
}

TEST(LinuxCncDialect, NonPlanarPieceIsAnErrorWithoutFallback) {
  const BSplineCurve curve = dialect_test::SpatialCubic();
  std::vector<std::string> lines = {"(before)"};
  const Status status = AppendLinuxCncPiece({curve, 900.0}, 1e-6, GcodeFormat(), &lines);
  EXPECT_EQ(status.code(), StatusCode::kInvalidInput);
  EXPECT_NE(status.message().find("not in the XY plane"), std::string::npos) << status.message();
  EXPECT_EQ(lines.size(), 1u);  // nothing appended

  LinuxCncDialectOptions options;
  options.fallback_to_g1 = false;
  const Status all = WriteLinuxCncSplines({{dialect_test::PlanarCubic(), 900.0}, {curve, 900.0}},
                                          options, G1DialectOptions(), true, GcodeFormat(), &lines);
  EXPECT_FALSE(all.ok());
  EXPECT_NE(all.message().find("piece 1"), std::string::npos) << all.message();
}

TEST(LinuxCncDialect, NonPlanarPieceFallsBackToG1ByDefault) {
  const BSplineCurve planar = dialect_test::PlanarCubic();
  BSplineCurve spatial = dialect_test::SpatialCubic();
  const Eigen::Vector3d shift = planar.control_points.back() - spatial.control_points.front();
  for (Eigen::Vector3d& p : spatial.control_points) p += shift;
  std::vector<std::string> lines;
  int fallbacks = -1;
  ASSERT_TRUE(WriteLinuxCncSplines({{planar, 900.0}, {spatial, 700.0}}, LinuxCncDialectOptions(),
                                   G1DialectOptions(), true, GcodeFormat(), &lines, &fallbacks)
                  .ok());
  EXPECT_EQ(fallbacks, 1);
  const std::size_t num_spans = planar.Breakpoints().size() - 1;
  const std::size_t spline_lines = 4 * num_spans;  // G5.2 + 2 + G5.3 per span
  ASSERT_GT(lines.size(), spline_lines + 1);
  for (std::size_t k = spline_lines; k + 1 < lines.size(); ++k) {
    EXPECT_EQ(lines[k].rfind("G1 X", 0), 0u) << lines[k];
  }
  EXPECT_NE(lines[spline_lines].find("F700."), std::string::npos);
  EXPECT_EQ(lines.back(), "G1");  // restores the motion mode G5.3 cleared
}

// A program that moves to the curve's start and then runs `body`.
std::vector<std::string> Program(const Eigen::Vector3d& start, const std::vector<std::string>& body) {
  std::ostringstream move;
  move.precision(10);
  move << "G0 X" << start.x() << " Y" << start.y() << " Z" << start.z();
  std::vector<std::string> program = {"G21 G90 G17", move.str()};
  program.insert(program.end(), body.begin(), body.end());
  program.push_back("M2");
  return program;
}

TEST(LinuxCncDialect, LinuxCncInterpreterFlattensOurBlocksOntoTheCurve) {
  const std::string helper = std::string(TPFIT_TEST_DATA_DIR) + "/dialects/flatten_gcode.py";
  const BSplineCurve curve = dialect_test::PlanarCubic();
  std::vector<std::string> body;
  ASSERT_TRUE(WriteLinuxCncSplines({{curve, 900.0}}, LinuxCncDialectOptions(), G1DialectOptions(),
                                   true, GcodeFormat(), &body)
                  .ok());
  const std::string program = testing::TempDir() + "/dialect_linuxcnc_flatten.ngc";
  dialect_test::WriteTextFile(program, Program(curve.control_points.front(), body));
  std::string output;
  const int status = dialect_test::RunCommand(
      std::string(kPython) + " " + helper + " " + program + " 2>/dev/null", &output);
  ASSERT_NE(status, 3) << "LinuxCNC's python module 'gcode' is missing: install linuxcnc-uspace";
  ASSERT_EQ(status, 0) << "LinuxCNC's interpreter (via " << kPython << " " << helper
                       << ") rejected " << program << "\n" << output;
  std::vector<Eigen::Vector3d> flattened;
  std::istringstream in(output);
  std::string kind;
  double x, y, z;
  while (in >> kind >> x >> y >> z) {
    if (kind == "F") flattened.emplace_back(x, y, z);
  }
  // 15 samples per control point of each 4-point NURBS, uniform in t.
  const std::size_t num_spans = curve.Breakpoints().size() - 1;
  ASSERT_GE(flattened.size(), 60 * num_spans);
  const std::vector<Eigen::Vector3d> dense = DenseSamples(curve, kDenseSamplesPerCurve);
  double worst = 0.0;
  for (const Eigen::Vector3d& p : flattened) worst = std::max(worst, PointPolylineDistance(p, dense));
  EXPECT_LE(worst, kInterpreterToleranceMm);
  EXPECT_LE((flattened.back() - curve.control_points.back()).norm(), kInterpreterToleranceMm);
  // The flattened path covers the whole curve: the machine moves from the
  // start through the flattened points, and that path is as close to the
  // curve as the flattening's own chords allow. Those chords are the ones
  // through the curve at t = i / (15 * 4), i = 1..60, of each span.
  std::vector<Eigen::Vector3d> machine_path = {curve.control_points.front()};
  machine_path.insert(machine_path.end(), flattened.begin(), flattened.end());
  std::vector<Eigen::Vector3d> reference = {curve.control_points.front()};
  const std::vector<double> breaks = curve.Breakpoints();
  constexpr int kFlatteningSamples = 60;
  for (std::size_t s = 0; s + 1 < breaks.size(); ++s) {
    for (int i = 1; i <= kFlatteningSamples; ++i) {
      const double t = static_cast<double>(i) / kFlatteningSamples;
      reference.push_back(curve.Evaluate(breaks[s] + t * (breaks[s + 1] - breaks[s])));
    }
  }
  double chord_error_mm = 0.0, gap = 0.0;
  for (std::size_t i = 0; i < dense.size(); i += 37) {
    chord_error_mm = std::max(chord_error_mm, PointPolylineDistance(dense[i], reference));
    gap = std::max(gap, PointPolylineDistance(dense[i], machine_path));
  }
  EXPECT_LE(gap, chord_error_mm + kInterpreterToleranceMm);
}

}  // namespace
}  // namespace tpfit
