// The cycle-time estimate against answers found another way: closed forms
// for a straight line under trapezoidal motion and a circle at its
// centripetal limit, and a time-stepped simulation of a zigzag whose
// corner arcs are run at the junction-deviation speed.

#include <gtest/gtest.h>

#include <cmath>
#include <Eigen/Geometry>
#include <limits>

#include "evaluation/cycle_time.h"
#include "geometry/test_bspline_curves.h"
#include "geometry/test_curves.h"

namespace tpfit {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kClosedFormRelTol = 1e-6;
// The simulation steps time by kSimStepS; its error is O(step) per phase.
constexpr double kSimStepS = 1e-6;
constexpr double kSimulationRelTol = 1e-4;

MachineLimits Limits(double accel, double jerk) {
  MachineLimits l;
  l.max_feed_mm_per_min = 20000.0;
  l.max_acceleration_mm_per_s2 = accel;
  l.max_jerk_mm_per_s3 = jerk;
  l.block_rate_per_s = kInf;
  return l;
}

TEST(CycleTimeAnchor, StraightLineTrapezoidMatchesTheClosedForm) {
  constexpr double kLength = 100.0, kSpeed = 100.0, kAccel = 2000.0;  // mm, mm/s, mm/s^2
  // Rest to rest: L / v + v / a when the line is long enough to cruise.
  ASSERT_GT(kLength, kSpeed * kSpeed / kAccel);
  const double expected = kLength / kSpeed + kSpeed / kAccel;
  const MachineLimits l = Limits(kAccel, 50000.0);
  // One move, the same line as 100 collinear moves, and as a cubic.
  EXPECT_NEAR(EstimatePolylineCycleTime(StraightLine({0, 0, 0}, {kLength, 0, 0}, 2).points, {6000.0}, l),
              expected, kClosedFormRelTol * expected);
  const AnalyticSamples fine = StraightLine({0, 0, 0}, {kLength, 0, 0}, 101);
  EXPECT_NEAR(EstimatePolylineCycleTime(fine.points, std::vector<double>(100, 6000.0), l), expected,
              kClosedFormRelTol * expected);
  const BSplineCurve cubic = BSplineFromControlPoints({{0, 0, 0}, {20, 0, 0}, {70, 0, 0}, {kLength, 0, 0}});
  EXPECT_NEAR(EstimateSplineCycleTime({cubic}, {6000.0}, l), expected, kClosedFormRelTol * expected);
}

TEST(CycleTimeAnchor, CircleRunsAtItsCentripetalLimit) {
  constexpr double kRadius = 10.0, kAccel = 2000.0, kJerk = 50000.0;
  const MachineLimits l = Limits(kAccel, kJerk);
  // v^2 / R <= a and v^3 / R^2 <= j; the feed (200 mm/s) is above both.
  const double v = std::min(std::sqrt(kAccel * kRadius), std::cbrt(kJerk * kRadius * kRadius));
  ASSERT_LT(v, 12000.0 / 60.0);
  const double length = 2 * M_PI * kRadius;
  const double expected = length / v + v / kAccel;  // rest to rest
  // The estimate measures the curve by chords of about the sample spacing
  // h, short of the arc by h^2 / (24 R^2) relative.
  const double chord_rel = std::pow(l.spline_sample_spacing_mm / kRadius, 2) / 24.0;
  EXPECT_NEAR(EstimateSplineCycleTime({BezierCircle(kRadius, 64)}, {12000.0}, l), expected,
              chord_rel * expected);
  // With the jerk bound binding instead.
  const MachineLimits soft = Limits(kAccel, 5000.0);
  const double vj = std::cbrt(5000.0 * kRadius * kRadius);
  ASSERT_LT(vj, std::sqrt(kAccel * kRadius));
  EXPECT_NEAR(EstimateSplineCycleTime({BezierCircle(kRadius, 64)}, {12000.0}, soft), length / vj + vj / kAccel,
              chord_rel * (length / vj + vj / kAccel));
}

// Time to run segments of `length` with corner speed `corner` within
// `arc_half_mm` of each vertex between them (0: at the vertex only), cruise
// speed `cruise`, acceleration `accel`, rest to rest, by stepping the motion
// in time: accelerate unless the braking curve to the next corner zone (or
// the end) is reached, never above cruise, never above `corner` inside a zone.
double SimulateZigzag(int segments, double length, double cruise, double corner, double accel,
                      double arc_half_mm) {
  double t = 0.0, x = 0.0, v = 0.0;
  const double total = segments * length;
  while (x < total) {
    double limit = cruise;
    // Braking to every zone ahead and to the end (the nearest binds, but a
    // later one cannot be looser, so the next two suffice).
    const int k = static_cast<int>(x / length);
    for (int vertex = k; vertex <= k + 2 && vertex <= segments; ++vertex) {
      const double p = vertex * length;
      const bool end = vertex == segments;
      const double zone_start = end ? total : p - arc_half_mm;
      const double speed = end ? 0.0 : corner;
      if (vertex > 0 && !end && std::abs(x - p) <= arc_half_mm) limit = std::min(limit, corner);
      if (vertex > 0 && zone_start > x) {
        limit = std::min(limit, std::sqrt(speed * speed + 2.0 * accel * (zone_start - x)));
      }
    }
    const double v_next = std::min(v + accel * kSimStepS, limit);
    const double dx = 0.5 * (v + v_next) * kSimStepS;
    if (dx <= 0.0) break;  // stopped exactly at the end
    x += dx;
    v = v_next;
    t += kSimStepS;
  }
  return t;
}

TEST(CycleTimeAnchor, ZigzagWithJunctionDeviationMatchesASimulation) {
  constexpr int kSegments = 12;
  constexpr double kLength = 5.0, kTurn = M_PI / 3;  // each vertex turns 60 degrees
  constexpr double kAccel = 2000.0, kJerk = 50000.0, kFeed = 6000.0;
  MachineLimits l = Limits(kAccel, kJerk);
  l.junction_deviation_mm = 0.01;
  Polyline zigzag = {{0, 0, 0}};
  for (int i = 0; i < kSegments; ++i) {
    const double a = (i % 2 == 0 ? 0.5 : -0.5) * kTurn;
    zigzag.push_back(zigzag.back() + kLength * Eigen::Vector3d(std::cos(a), std::sin(a), 0));
  }
  // The corner speed of the junction-deviation model (grbl): the arc that
  // passes within d of the vertex, R = d cos(phi/2) / (1 - cos(phi/2)); it
  // is run over its length R phi, centred on the vertex.
  const double r = l.junction_deviation_mm * std::cos(kTurn / 2) / (1 - std::cos(kTurn / 2));
  const double corner = std::min(std::sqrt(kAccel * r), std::cbrt(kJerk * r * r));
  const double arc_half = r * kTurn / 2;
  const std::vector<double> feeds(kSegments, kFeed);
  const double expected = SimulateZigzag(kSegments, kLength, kFeed / 60.0, corner, kAccel, arc_half);
  const double estimate = EstimatePolylineCycleTime(zigzag, feeds, l);
  EXPECT_NEAR(estimate, expected, kSimulationRelTol * expected);
  // The same zigzag as a degree-1 spline (a G1 fallback of the fit) slows
  // at its knots exactly as the G01 program at its vertices.
  EXPECT_NEAR(EstimateSplineCycleTime({BSplineFromControlPoints(zigzag, 1)}, {kFeed}, l), estimate,
              kClosedFormRelTol * estimate);
  // grbl's plain junction (no arc on the moves) holds the speed at the
  // vertex only, and the tool accelerates right after it.
  l.corner_arc_within_moves = false;
  const double plain = SimulateZigzag(kSegments, kLength, kFeed / 60.0, corner, kAccel, 0.0);
  EXPECT_NEAR(EstimatePolylineCycleTime(zigzag, feeds, l), plain, kSimulationRelTol * plain);
  EXPECT_LT(plain, expected);
}

// T = integral ds / v(s) with v(s) = min(feed, cbrt(j / k(s)^2)) (no
// acceleration limit: the speed follows its bound), by Simpson's rule on
// 20,000 parameter steps per span of the curve's own derivatives.
double JerkBoundTimeByQuadrature(const BSplineCurve& curve, double speed, double jerk) {
  constexpr int kSteps = 20000;
  const std::vector<double> breaks = curve.Breakpoints();
  double time_s = 0.0;
  for (std::size_t j = 0; j + 1 < breaks.size(); ++j) {
    const double du = (breaks[j + 1] - breaks[j]) / kSteps;
    for (int i = 0; i <= kSteps; ++i) {
      Eigen::Vector3d d[3];
      curve.EvaluateDerivatives(breaks[j] + i * du, 2, d);
      const double speed_u = d[1].norm();
      const double k = d[1].cross(d[2]).norm() / std::pow(speed_u, 3);
      const double v = k > 0.0 ? std::min(speed, std::cbrt(jerk / (k * k))) : speed;
      const double weight = (i == 0 || i == kSteps) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
      time_s += weight * speed_u / v * du / 3.0;
    }
  }
  return time_s;
}

// A hairpin whose curvature peaks at 7.6 /mm: the jerk bound binds over a
// short stretch around the peak. A segment between samples is capped by
// both its ends' bounds, so with samples 0.1 mm apart the peak's low speed
// holds over a step either side; the spans where the bound may bind are
// sampled finely instead and the estimate meets the integral.
TEST(CycleTimeAnchor, ACurvatureBoundPeakCostsItsOwnLengthNotASampleStep) {
  constexpr double kJerk = 50000.0, kFeed = 12000.0;
  const BSplineCurve hairpin = BSplineFromControlPoints({{0, 0, 0}, {12, 0, 0}, {12, 1.2, 0}, {0, 1.2, 0}});
  MachineLimits l = Limits(0.0, kJerk);
  const double exact = JerkBoundTimeByQuadrature(hairpin, kFeed / 60.0, kJerk);
  const double refined = EstimateSplineCycleTime({hairpin}, {kFeed}, l);
  l.spline_bound_sample_spacing_mm = 0.0;
  const double coarse = EstimateSplineCycleTime({hairpin}, {kFeed}, l);
  // Measured: 0.130983 s by quadrature, 0.131113 refined (+0.10 %: each
  // segment still runs at the lower of its ends' bounds), 0.133632 with the
  // 0.1 mm samples alone (+2.0 %).
  EXPECT_NEAR(refined, exact, 2e-3 * exact);
  EXPECT_GT(coarse - exact, 10.0 * std::abs(refined - exact));
}

}  // namespace
}  // namespace tpfit
