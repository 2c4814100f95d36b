#include "geometry/chord_sagitta.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "geometry/test_curves.h"

namespace tpfit {
namespace {

TEST(ChordSagitta, EqualChordsOfACircleGiveTheirExactSagitta) {
  // Chords of angle phi on a circle of radius R: the circumscribed circle of
  // three vertices is the circle itself, so k d^2 / 8 = d^2 / (8 R) with
  // d = 2 R sin(phi / 2). The true sagitta R (1 - cos(phi / 2)) agrees to
  // a relative phi^2 / 16 (2.5e-5 here).
  const double r = 10.0, phi = 0.02;
  const auto arc = CircleArc(r, 40 * phi, 41).points;
  std::vector<double> s;
  AppendVertexSagittas(arc, ChordSagittaOptions(), &s);
  ASSERT_EQ(s.size(), 39u);
  const double d = 2 * r * std::sin(phi / 2);
  for (double v : s) EXPECT_NEAR(v, d * d / (8 * r), 1e-12);
  const double exact = r * (1 - std::cos(phi / 2));
  EXPECT_NEAR(s.front(), exact, 3e-5 * exact);
}

TEST(ChordSagitta, CornersAndStraightSamplesAreSkippedWhenAsked) {
  // A square corner turns 90 degrees (beyond max_turn_angle_rad) and the
  // samples along the straight legs turn by round-off only.
  std::vector<Eigen::Vector3d> p;
  for (int i = 0; i <= 10; ++i) p.push_back({0.1 * i, 0, 0});
  for (int i = 1; i <= 10; ++i) p.push_back({1.0, 0.1 * i, 0});
  std::vector<double> all, turning;
  AppendVertexSagittas(p, ChordSagittaOptions(), &all);
  EXPECT_EQ(all.size(), 18u);  // 19 vertices less the corner, every one 0
  for (double v : all) EXPECT_NEAR(v, 0.0, 1e-15);
  ChordSagittaOptions skip;
  skip.min_turn_angle_rad = 1e-6;
  AppendVertexSagittas(p, skip, &turning);
  EXPECT_TRUE(turning.empty());
}

TEST(ChordSagitta, PercentileIsTheRankedValue) {
  std::vector<double> v = {5, 1, 4, 2, 3, 10, 9, 8, 7, 6};
  EXPECT_EQ(PercentileInPlace(&v, 0.95), 10);
  EXPECT_EQ(PercentileInPlace(&v, 0.5), 5);
  EXPECT_EQ(PercentileInPlace(&v, 0.1), 1);
  std::vector<double> none;
  EXPECT_EQ(PercentileInPlace(&none, 0.95), 0.0);
}

TEST(ChordSagitta, CamChordsOfAnEllipseReadBackTheirSagitta) {
  // The generator cuts every chord just below 0.005 mm of sagitta; the
  // estimate takes the longer chord at each vertex and the circle through
  // three vertices where the curvature changes, so it reads a little high.
  const auto e = EllipseCamChords(20.0, 2.0, 0.005).points;
  std::vector<double> s;
  AppendVertexSagittas(e, ChordSagittaOptions(), &s);
  const double p95 = PercentileInPlace(&s, 0.95);
  EXPECT_GT(p95, 0.004);
  EXPECT_LT(p95, 0.008);
}

}  // namespace
}  // namespace tpfit
