// The g1 dialect checked by an independent interpreter: LinuxCNC's rs274.

#include <gtest/gtest.h>

#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "io/dialects/g1_dialect.h"
#include "tests/io/dialect_test_support.h"

namespace tpfit {
namespace {

using dialect_test::DenseSamples;
using dialect_test::PointPolylineDistance;

constexpr int kDenseSamplesPerCurve = 100000;
// rs274 prints 4 decimals, and so do we here.
constexpr double kFourDecimalSlackMm = 1e-4;
constexpr int kCommandNotFound = 127;

// The end points of rs274's STRAIGHT_FEED lines, in program units.
std::vector<Eigen::Vector3d> StraightFeeds(const std::string& canon) {
  std::vector<Eigen::Vector3d> points;
  std::istringstream in(canon);
  std::string line;
  while (std::getline(in, line)) {
    const std::size_t at = line.find("STRAIGHT_FEED(");
    if (at == std::string::npos) continue;
    double x, y, z;
    if (std::sscanf(line.c_str() + at, "STRAIGHT_FEED(%lf, %lf, %lf", &x, &y, &z) == 3) {
      points.emplace_back(x, y, z);
    }
  }
  return points;
}

TEST(G1DialectRs274, Rs274AcceptsTheOutputAndItsFeedsFollowTheCurve) {
  for (const double tolerance_mm : {0.001, 0.005}) {
    const BSplineCurve curve = dialect_test::SpatialCubic();
    G1DialectOptions options;
    options.chord_tolerance_mm = tolerance_mm;
    const std::vector<std::string> body = WriteG1Dialect({{curve, 800.0}}, options, GcodeFormat());
    const Eigen::Vector3d start = curve.control_points.front();
    std::ostringstream move;
    move.precision(10);
    move << "G0 X" << start.x() << " Y" << start.y() << " Z" << start.z();
    std::vector<std::string> program = {"G21 G90 G17", move.str()};
    program.insert(program.end(), body.begin(), body.end());
    program.push_back("M2");
    const std::string path = testing::TempDir() + "/dialect_g1_rs274.ngc";
    dialect_test::WriteTextFile(path, program);

    std::string canon;
    const int status = dialect_test::RunCommand("rs274 -g " + path + " 2>/dev/null", &canon);
    ASSERT_NE(status, kCommandNotFound) << "rs274 not found: install linuxcnc-uspace";
    ASSERT_EQ(status, 0) << "rs274 rejected " << path << ":\n" << canon;
    const std::vector<Eigen::Vector3d> feeds = StraightFeeds(canon);
    ASSERT_EQ(feeds.size(), body.size());

    const std::vector<Eigen::Vector3d> dense = DenseSamples(curve, kDenseSamplesPerCurve);
    double worst_point = 0.0;
    for (const Eigen::Vector3d& p : feeds) {
      worst_point = std::max(worst_point, PointPolylineDistance(p, dense));
    }
    EXPECT_LE(worst_point, tolerance_mm + kFourDecimalSlackMm);
    std::vector<Eigen::Vector3d> path_points = {start};
    path_points.insert(path_points.end(), feeds.begin(), feeds.end());
    double worst_curve = 0.0;
    for (const Eigen::Vector3d& p : dense) {
      worst_curve = std::max(worst_curve, PointPolylineDistance(p, path_points));
    }
    EXPECT_LE(worst_curve, tolerance_mm + kFourDecimalSlackMm);
    EXPECT_LE((feeds.back() - curve.control_points.back()).norm(), kFourDecimalSlackMm);
  }
}

}  // namespace
}  // namespace tpfit
