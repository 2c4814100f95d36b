#include "pipeline/hbp_three_point_arc.h"

#include <gtest/gtest.h>

#include <cmath>

namespace tpfit {
namespace {

constexpr double kTol = 1e-12;
constexpr double kCollinearSine = 1e-9;

Eigen::Vector3d OnCircle(double radius, double angle) {
  return {radius * std::cos(angle), radius * std::sin(angle), 0.0};
}

TEST(ThreePointArc, TangentsOfACircleAreItsTangents) {
  // Unevenly spaced points on a radius 7 circle (counter-clockwise).
  const double a0 = 0.1, a1 = 0.35, a2 = 0.5, a3 = 0.9, a4 = 1.0;
  const Eigen::Vector3d expected(-std::sin(a2), std::cos(a2), 0.0);
  const Eigen::Vector3d in =
      IncomingArcTangent(OnCircle(7, a0), OnCircle(7, a1), OnCircle(7, a2), kCollinearSine);
  const Eigen::Vector3d out =
      OutgoingArcTangent(OnCircle(7, a2), OnCircle(7, a3), OnCircle(7, a4), kCollinearSine);
  EXPECT_NEAR((in - expected).norm(), 0.0, kTol);
  EXPECT_NEAR((out - expected).norm(), 0.0, kTol);
}

TEST(ThreePointArc, TangentOfTiltedCircleIn3d) {
  // Circle of radius 3 in a tilted plane: orthonormal u, v.
  const Eigen::Vector3d u = Eigen::Vector3d(1, 1, 0).normalized();
  const Eigen::Vector3d v = Eigen::Vector3d(-1, 1, 2).normalized();
  const Eigen::Vector3d c(5, -2, 1);
  auto at = [&](double a) -> Eigen::Vector3d { return c + 3 * (std::cos(a) * u + std::sin(a) * v); };
  const Eigen::Vector3d t = IncomingArcTangent(at(0.0), at(0.4), at(1.1), kCollinearSine);
  const Eigen::Vector3d expected = -std::sin(1.1) * u + std::cos(1.1) * v;
  EXPECT_NEAR((t - expected).norm(), 0.0, kTol);
}

TEST(ThreePointArc, CollinearTripleFallsBackToChord) {
  const Eigen::Vector3d a(0, 0, 0), b(1, 1, 1), c(3, 3, 3);
  const Eigen::Vector3d chord = Eigen::Vector3d(1, 1, 1).normalized();
  EXPECT_NEAR((IncomingArcTangent(a, b, c, kCollinearSine) - chord).norm(), 0.0, kTol);
  EXPECT_NEAR((OutgoingArcTangent(a, b, c, kCollinearSine) - chord).norm(), 0.0, kTol);
}

TEST(ThreePointArc, CornerGivesTheTurningAngleOfTheArcs) {
  // Two straight, collinear-sampled lines meeting at 90 degrees.
  const Eigen::Vector3d p0(-2, 0, 0), p1(-1, 0, 0), p2(0, 0, 0), p3(0, 1, 0), p4(0, 2, 0);
  const double theta = AngleBetween(IncomingArcTangent(p0, p1, p2, kCollinearSine),
                                    OutgoingArcTangent(p2, p3, p4, kCollinearSine));
  EXPECT_NEAR(theta, M_PI / 2, kTol);
}

TEST(ThreePointArc, AngleBetweenIsAccurateNearZeroAndPi) {
  EXPECT_NEAR(AngleBetween({1, 0, 0}, {1, 1e-9, 0}), 1e-9, 1e-20);
  EXPECT_NEAR(AngleBetween({1, 0, 0}, {-1, 1e-9, 0}), M_PI - 1e-9, 1e-15);
}

}  // namespace
}  // namespace tpfit
