#include "evaluation/cycle_time.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "geometry/test_bspline_curves.h"
#include "geometry/test_curves.h"

namespace tpfit {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kTimeTol = 1e-9;  // s

MachineLimits Unlimited() {
  MachineLimits l;
  l.max_acceleration_mm_per_s2 = kInf;
  l.max_jerk_mm_per_s3 = kInf;
  l.block_rate_per_s = kInf;
  return l;
}

TEST(CycleTime, StraightLineWithInfiniteAccelerationTakesLengthOverFeed) {
  const AnalyticSamples line = StraightLine({0, 0, 0}, {100, 0, 0}, 11);
  const std::vector<double> feeds(10, 600.0);  // 10 mm/s
  EXPECT_NEAR(EstimatePolylineCycleTime(line.points, feeds, Unlimited()), 10.0, kTimeTol);
  const BSplineCurve spline = BSplineFromControlPoints({{0, 0, 0}, {30, 0, 0}, {60, 0, 0}, {100, 0, 0}});
  EXPECT_NEAR(EstimateSplineCycleTime({spline}, {600.0}, Unlimited()), 10.0, 1e-6);
}

TEST(CycleTime, FeedIsCappedByTheMachine) {
  const AnalyticSamples line = StraightLine({0, 0, 0}, {100, 0, 0}, 2);
  MachineLimits l = Unlimited();
  l.max_feed_mm_per_min = 300.0;
  EXPECT_NEAR(EstimatePolylineCycleTime(line.points, {6000.0}, l), 20.0, kTimeTol);
}

TEST(CycleTime, AccelerationAddsTimeAndMoreAccelerationLess) {
  const AnalyticSamples line = StraightLine({0, 0, 0}, {100, 0, 0}, 2);
  MachineLimits l = Unlimited();
  l.max_acceleration_mm_per_s2 = 10.0;
  // Trapezoid: v = 10 mm/s reached after 5 mm; 100 mm take 10 s + v/a = 11 s.
  EXPECT_NEAR(EstimatePolylineCycleTime(line.points, {600.0}, l), 11.0, kTimeTol);
  const AnalyticSamples square = Polygon({{0, 0, 0}, {10, 0, 0}, {10, 10, 0}, {0, 10, 0}}, 1.0);
  const std::vector<double> feeds(square.points.size() - 1, 3000.0);
  double previous = kInf;
  for (double a : {100.0, 500.0, 2000.0, 10000.0}) {
    MachineLimits m;
    m.max_acceleration_mm_per_s2 = a;
    const double t = EstimatePolylineCycleTime(square.points, feeds, m);
    EXPECT_LT(t, previous) << a;
    previous = t;
  }
}

TEST(CycleTime, SquareCornersAreSlowerThanThePerimeterAtFeed) {
  const AnalyticSamples square = Polygon({{0, 0, 0}, {20, 0, 0}, {20, 20, 0}, {0, 20, 0}}, 2.0);
  const std::vector<double> feeds(square.points.size() - 1, 3000.0);  // 50 mm/s
  MachineLimits l;
  l.max_acceleration_mm_per_s2 = 1000.0;
  const double t = EstimatePolylineCycleTime(square.points, feeds, l);
  EXPECT_GT(t, 80.0 / 50.0);
  // The same square with its corners rounded (radius 2) is faster.
  const AnalyticSamples rounded = RoundedRectangle(20, 20, 2, 0.5);
  EXPECT_LT(EstimatePolylineCycleTime(rounded.points, std::vector<double>(rounded.points.size() - 1, 3000.0), l), t);
}

TEST(CycleTime, BlockRateLimitsShortSegments) {
  const AnalyticSamples line = StraightLine({0, 0, 0}, {10, 0, 0}, 1001);  // 0.01 mm moves
  const std::vector<double> feeds(1000, 6000.0);                          // 100 mm/s
  MachineLimits l = Unlimited();
  l.block_rate_per_s = 1000.0;  // at most 10 mm/s on 0.01 mm blocks
  EXPECT_NEAR(EstimatePolylineCycleTime(line.points, feeds, l), 1.0, 1e-6);
}

TEST(CycleTime, SplineCurvatureLimitsSpeed) {
  MachineLimits l = Unlimited();
  l.max_acceleration_mm_per_s2 = 100.0;
  // Radius 1: v <= sqrt(a R) = 10 mm/s, far below the feed; scan accel is
  // finite so the ends add time, hence a lower bound.
  const double t = EstimateSplineCycleTime({BezierCircle(1.0, 32)}, {6000.0}, l);
  EXPECT_GT(t, 2 * M_PI / 10.0);
  EXPECT_LT(t, 2 * M_PI / 10.0 + 0.2);
}

// A dense G01 polyline on a circle runs as that circle does: each corner
// arc must fit on its two moves, so it is the circle itself (R = r cos of
// half the turn). grbl's plain junction deviation would give every vertex
// the arc R ~ 8 d / phi^2 (262 mm here, against r = 2 mm) and run the
// polyline at feed, faster than the circle it approximates.
TEST(CycleTime, ADenseChordedCircleCornersNoFasterThanTheCircle) {
  constexpr double kRadius = 2.0, kAccel = 2000.0, kFeed = 6000.0;
  MachineLimits l = Unlimited();
  l.max_acceleration_mm_per_s2 = kAccel;
  l.junction_deviation_mm = 0.01;
  const int turns = 5;
  const AnalyticSamples circle = CircleArc(kRadius, 2 * M_PI * turns, 180 * turns + 1);  // 2 deg
  const std::vector<double> feeds(circle.points.size() - 1, kFeed);
  const double v = std::sqrt(kAccel * kRadius);  // the circle's speed, 63.2 mm/s < feed
  const double length = 2 * M_PI * kRadius * turns;
  // Cruise at v, plus v / (2 a) for each of the two ramps.
  const double circle_time = length / v + v / kAccel;
  EXPECT_NEAR(EstimatePolylineCycleTime(circle.points, feeds, l), circle_time, 0.01 * circle_time);
  // The same polyline as a degree-1 spline (a G1 fallback) alike.
  EXPECT_NEAR(EstimateSplineCycleTime({BSplineFromControlPoints(circle.points, 1)}, {kFeed}, l),
              circle_time, 0.01 * circle_time);
  l.corner_arc_within_moves = false;
  EXPECT_LT(EstimatePolylineCycleTime(circle.points, feeds, l), 0.7 * circle_time);
}

// With long chords the corner arcs cover the moves end to end (each one's
// tangent length is half a move, its length nearly a move): the polyline
// runs on arcs of radius
// r cos(phi / 2) throughout and may not speed up between vertices, where a
// bound at the vertices alone lets it gain up to v^2 + a L between them
// (measured: 3.8 % faster than the arcs).
TEST(CycleTime, ACoarselyChordedCircleRunsAtTheCircleSpeedBetweenVerticesToo) {
  constexpr double kRadius = 2.0, kAccel = 2000.0, kFeed = 6000.0;
  MachineLimits l = Unlimited();
  l.max_acceleration_mm_per_s2 = kAccel;
  const int turns = 5;
  const AnalyticSamples circle = CircleArc(kRadius, 2 * M_PI * turns, 36 * turns + 1);  // 10 deg
  const std::vector<double> feeds(circle.points.size() - 1, kFeed);
  const double phi = 2 * M_PI / 36;
  const double arc_radius = kRadius * std::cos(phi / 2);
  const double v = std::sqrt(kAccel * arc_radius);
  const double length = (circle.points.size() - 1) * 2 * kRadius * std::sin(phi / 2);
  const double arcs_time = length / v + v / kAccel;
  EXPECT_NEAR(EstimatePolylineCycleTime(circle.points, feeds, l), arcs_time, 0.005 * arcs_time);
}

// At a hairpin the corner arc's radius, and its length, go to 0 (its
// tangent length does not: it tends to the junction deviation): the tool
// stops at the vertex, no slower than grbl's vertex-only junction says.
TEST(CycleTime, AHairpinCostsTheStopAtItsVertexOnly) {
  MachineLimits l;
  const Polyline hairpin = {{0, 0, 0}, {10, 0, 0}, {0, 1e-9, 0}};
  const std::vector<double> feeds(2, 3000.0);
  const double arcs = EstimatePolylineCycleTime(hairpin, feeds, l);
  l.corner_arc_within_moves = false;
  const double vertex_only = EstimatePolylineCycleTime(hairpin, feeds, l);
  EXPECT_NEAR(arcs, vertex_only, 1e-6 * vertex_only);
  // Both stop there: twice the rest-to-rest time of one 10 mm move.
  const double one_move = EstimatePolylineCycleTime({{0, 0, 0}, {10, 0, 0}}, {3000.0}, l);
  EXPECT_NEAR(vertex_only, 2 * one_move, 1e-3 * one_move);
}

TEST(MachineLimits, InvalidValuesAreRejected) {
  std::string why;
  EXPECT_TRUE(MachineLimits().IsValid(&why)) << why;
  EXPECT_TRUE(Unlimited().IsValid(&why)) << why;
  MachineLimits l;
  l.max_acceleration_mm_per_s2 = -1.0;
  EXPECT_FALSE(l.IsValid(&why));
  l.max_acceleration_mm_per_s2 = std::nan("");
  EXPECT_FALSE(l.IsValid(&why));
  l = MachineLimits();
  l.max_feed_mm_per_min = 0.0;
  EXPECT_FALSE(l.IsValid(&why));
}

// 0 is the options' spelling of "no limit": the same time as infinity.
TEST(MachineLimits, ZeroMeansUnlimited) {
  const AnalyticSamples square = Polygon({{0, 0, 0}, {20, 0, 0}, {20, 20, 0}, {0, 20, 0}}, 2.0);
  const std::vector<double> feeds(square.points.size() - 1, 3000.0);
  MachineLimits zero;
  zero.max_acceleration_mm_per_s2 = 0.0;
  zero.max_jerk_mm_per_s3 = 0.0;
  zero.block_rate_per_s = 0.0;
  std::string why;
  ASSERT_TRUE(zero.IsValid(&why)) << why;
  const double t = EstimatePolylineCycleTime(square.points, feeds, zero);
  EXPECT_EQ(t, EstimatePolylineCycleTime(square.points, feeds, Unlimited()));
  EXPECT_LT(t, EstimatePolylineCycleTime(square.points, feeds, MachineLimits()));
}

}  // namespace
}  // namespace tpfit
