// G2/G3 through the machine state: IJK and R forms, full circles, helices,
// the three planes, and LinuxCNC's radius rule.
#include <gtest/gtest.h>

#include "io/arc_geometry.h"
#include "io/gcode_reader.h"

namespace tpfit {
namespace {

constexpr double kArcMm = 1e-9;

const Move& LastMove(const Program& p) { return p.moves.back(); }

Program Read(const std::string& text) {
  Program program;
  const Status status = ReadProgramText(text, "a.ngc", &program);
  EXPECT_TRUE(status.ok()) << status.message();
  return program;
}

std::string ErrorOf(const std::string& text) {
  Program program;
  const Status status = ReadProgramText(text, "a.ngc", &program);
  EXPECT_FALSE(status.ok()) << "accepted: " << text;
  return status.message();
}

void ExpectPoint(const Eigen::Vector3d& p, double x, double y, double z) {
  EXPECT_NEAR(p.x(), x, kArcMm);
  EXPECT_NEAR(p.y(), y, kArcMm);
  EXPECT_NEAR(p.z(), z, kArcMm);
}

TEST(Arc, IncrementalCentreInXYPlane) {
  const Program p = Read("G0 X12.5 Y7.125 Z-1\nG2 X22.5 Y7.125 I5 J0 F100\n");
  const Move& m = LastMove(p);
  EXPECT_EQ(m.kind, Move::Kind::kArcClockwise);
  ExpectPoint(m.end_mm, 22.5, 7.125, -1);
  ExpectPoint(m.center_mm, 17.5, 7.125, -1);
}

TEST(Arc, AbsoluteCentreModeG901) {
  const Program p = Read("G0 X10 Y0 Z0\nG90.1 G3 X0 Y10 I0 J0 F100\n");
  ExpectPoint(LastMove(p).center_mm, 0, 0, 0);
}

TEST(Arc, RadiusFormShortAndLongWay) {
  // From (0,0) to (10,0) with |R| = 10: centre at 5, +-sqrt(75).
  const double h = std::sqrt(75.0);
  ExpectPoint(LastMove(Read("G0 X0 Y0 Z0\nG2 X10 Y0 R10 F1\n")).center_mm, 5, -h, 0);
  ExpectPoint(LastMove(Read("G0 X0 Y0 Z0\nG3 X10 Y0 R10 F1\n")).center_mm, 5, h, 0);
  ExpectPoint(LastMove(Read("G0 X0 Y0 Z0\nG2 X10 Y0 R-10 F1\n")).center_mm, 5, h, 0);
}

TEST(Arc, FullCircleWithTurnsAndHelix) {
  const Program p = Read("G0 X10 Y0 Z0\nG2 X10 Y0 I-5 J0 P2 F100\nG3 X0 Y0 Z-3 I-5 J0\n");
  ASSERT_EQ(p.moves.size(), 3u);
  EXPECT_EQ(p.moves[1].turns, 2);
  ExpectPoint(p.moves[1].end_mm, 10, 0, 0);
  ExpectPoint(p.moves[1].center_mm, 5, 0, 0);
  ExpectPoint(p.moves[2].end_mm, 0, 0, -3);
}

TEST(Arc, ZXAndYZPlanes) {
  const Program p = Read(
      "G0 X10 Y0 Z0\nG18 G2 X20 Z0 I5 K0 F100\nG19 G3 Y10 Z0 J5 K0\nG18 G3 X10 Z0 Y5 I-5 K0\n");
  ASSERT_EQ(p.moves.size(), 4u);
  EXPECT_EQ(p.moves[1].plane, Plane::kZX);
  ExpectPoint(p.moves[1].center_mm, 15, 0, 0);
  ExpectPoint(p.moves[2].end_mm, 20, 10, 0);
  ExpectPoint(p.moves[2].center_mm, 20, 5, 0);
  ExpectPoint(p.moves[3].end_mm, 10, 5, 0);  // helix along Y in G18
  ExpectPoint(p.moves[3].center_mm, 15, 10, 0);
}

TEST(Arc, RadiusFormInZXPlaneFollowsFirstSecondOrder) {
  // G18 is (Z, X): clockwise seen from +Y. From X1.555 Z-0.375 to X1.43 Z-0.5,
  // G3 R0.125 (inch, from linuxcnc_blur_torus_finish_inch.ngc).
  const Program p = Read("G20 G0 X1.555 Y1.435 Z-0.375\nG18 G3 X1.43 Z-0.5 R0.125 F10\n");
  ExpectPoint(LastMove(p).center_mm, 1.43 * 25.4, 1.435 * 25.4, -0.375 * 25.4);
}

TEST(Arc, RejectsMismatchedRadiiWithLinuxCncRule) {
  EXPECT_EQ(ErrorOf("G0 X1 Y0\nG1 X1 F1\nG2 X11 Y0 I4 J0\n"),
            "a.ngc:3:1: arc start and end radii differ: r_start=4.0000 mm r_end=6.0000 mm, "
            "difference 2.0000 mm exceeds the tolerance (0.028284 mm, and 0.1% of the radius)");
}

TEST(Arc, RadiusToleranceBoundaries) {
  const auto accepted = [](double radius, double end_error) {
    std::string why;
    return !CheckArcRadii(Eigen::Vector2d(radius, 0), Eigen::Vector2d(0, radius + end_error),
                          Eigen::Vector2d(0, 0), kArcRadiusToleranceMm)
                .has_value();
  };
  EXPECT_TRUE(accepted(10, 0.028));     // below the absolute tolerance
  EXPECT_FALSE(accepted(10, 0.029));    // above it and above 0.1 % (0.01)
  EXPECT_TRUE(accepted(100, 0.09));     // above tolerance but below 0.1 % (0.1)
  EXPECT_FALSE(accepted(100, 0.11));
  EXPECT_FALSE(accepted(5000, 2.9));    // below 0.1 % (5) but above 100 tolerances
  // Inch programs use 0.0028284 in.
  EXPECT_NEAR(ArcRadiusToleranceMm(LengthUnits::kInch), 0.0028284271 * 25.4, 1e-9);
}

TEST(Arc, RejectsArcWithoutCentre) {
  EXPECT_EQ(ErrorOf("G0 X0 Y0\nG2 X5 Y5 F1\n"),
            "a.ngc:2:1: arc with no centre: R, I and J words all missing");
  EXPECT_EQ(ErrorOf("G0 X0 Y0 Z0\nG18 G2 X5 Z5 J3 F1\n"),
            "a.ngc:2:5: arc with no centre: R, K and I words all missing");
}

TEST(Arc, RejectsRadiusTooSmallAndFullCircleInRadiusForm) {
  EXPECT_EQ(ErrorOf("G0 X1 Y0\nG2 X30 Y0 R5 F1\n"),
            "a.ngc:2:11: arc radius 5.0000 mm too small to reach the end point (half chord "
            "14.5000 mm)");
  EXPECT_EQ(ErrorOf("G0 X1 Y0\nG2 X1 Y0 R5 F1\n"),
            "a.ngc:2:10: an R-form arc cannot be a full circle (its end equals its start)");
}

}  // namespace
}  // namespace tpfit
