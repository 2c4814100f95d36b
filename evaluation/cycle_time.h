#pragma once
// Kinematic cycle-time estimate of a path under machine limits, for a G01
// polyline and for a list of B-spline curves alike.
//
// Model (stated once here):
// - Speed limits at stations. Program feed capped by max_feed_mm_per_min.
//   G01 vertex with turning angle phi: junction-deviation model (as in grbl):
//   the corner is replaced by an arc tangent to both moves that passes
//   within junction_deviation_mm of the vertex, R = d cos(phi/2)/(1-cos(phi/2)),
//   and v <= sqrt(a_max R) (centripetal acceleration) and
//   v <= cbrt(j_max R^2) (centripetal jerk v^3/R^2). phi = 0 gives no limit.
//   The arc must also fit on the two moves (corner_arc_within_moves): its
//   tangent length R tan(phi/2) at most half the shorter move, so that
//   neighbouring corner arcs do not overlap. Without that, a dense G01
//   polyline on a circle of radius r would corner as if it were a circle of
//   radius 8 d / phi^2, far larger than r for short moves, and run faster than
//   the circle it approximates; with it, it runs as that circle does. The
//   bound then holds along the arc (over half its length R phi either side
//   of the vertex), not at the vertex alone: where the arcs cover the moves
//   end to end the tool cannot speed up between vertices. Without
//   corner_arc_within_moves (grbl) the bound is at the vertex only.
//   Spline station with curvature k: v <= sqrt(a_max / k), v <= cbrt(j_max / k^2),
//   on the sample segments either side of it too (a bound along the curve);
//   spans where that bound may bind are sampled finely
//   (spline_bound_sample_spacing_mm), so the bound's reach is a short step.
//   An interior knot where a curve is only C0 (degree-1 G1 fallbacks) and a
//   join between curves are corners by the junction-deviation model.
// - Block rate: a G01 move of length L is one block: v <= L * block_rate on it;
//   a spline knot span of arc length L is one block in the same way.
// - Bidirectional scan: forward v_{i+1}^2 <= v_i^2 + 2 a L_i, backward the
//   same reversed; the path starts and ends at rest. Each segment then runs a
//   trapezoidal profile (accelerate, cruise at its cap, decelerate), and the
//   time is the sum of segment times (= integral ds / v).
// Jerk enters only through the centripetal bound: tangential accelerations
// are square steps, so the estimate is a lower bound of an S-curve
// controller's time.

#include <string>
#include <vector>

#include "geometry/bspline_curve.h"
#include "geometry/polyline.h"

namespace tpfit {

struct MachineLimits {
  // Feed cap (mm/min): the commanded speed is min(program feed, this).
  double max_feed_mm_per_min = 10000.0;
  // Path acceleration limit (mm/s^2); 0 or +infinity: no limit.
  double max_acceleration_mm_per_s2 = 2000.0;
  // Path jerk limit (mm/s^3); 0 or +infinity: no limit.
  double max_jerk_mm_per_s3 = 50000.0;
  // Controller block processing rate (blocks/s); 0 or +infinity: no limit.
  double block_rate_per_s = 1000.0;
  // Junction deviation of the G01 corner model (mm).
  double junction_deviation_mm = 0.01;
  // The corner arc of the junction model fits on the two moves and bounds the
  // speed along itself (see above); false gives grbl's plain junction deviation.
  bool corner_arc_within_moves = true;
  // With corner_arc_within_moves: the arc's bound holds along the arc, so
  // its traversal takes time (see above); false bounds the vertex only, the
  // estimate before 2026-12-21.
  bool corner_arc_time = true;
  // Spacing of the curvature samples along a spline (mm): each knot span
  // gets one uniform parameter step per this length of its control polygon.
  double spline_sample_spacing_mm = 0.1;
  // Where the curvature bound at a span's samples comes within 2x of the
  // commanded speed, the span is sampled again at this spacing (mm; 0: not).
  // A segment is capped by both its ends' bounds, so each curvature peak
  // holds its low speed over a sample step either side: at 0.1 mm that alone
  // made mb31's fit (0.01 mm) 1.9 s slower than its input, 0.9 s at 0.02 mm,
  // 0.8 s at 0.005 mm (the input's corner arcs are exact). Refining only the
  // spans where the bound may bind keeps the sample count of long paths.
  double spline_bound_sample_spacing_mm = 0.005;

  bool IsValid(std::string* why) const;
};

// The scan itself: segment_length_mm[i] joins stations i and i+1;
// station_limit_mm_per_s[i] bounds the speed at station i and
// segment_cap_mm_per_s[i] the speed on segment i. Returns seconds.
double ScanCycleTime(const std::vector<double>& segment_length_mm,
                     const std::vector<double>& station_limit_mm_per_s,
                     const std::vector<double>& segment_cap_mm_per_s,
                     double max_acceleration_mm_per_s2);

// A G01 polyline; feed_mm_per_min[i] is the feed of the move ending at
// points[i+1] (as G1Run). Zero-length moves are skipped. Seconds.
double EstimatePolylineCycleTime(const Polyline& points, const std::vector<double>& feed_mm_per_min,
                                 const MachineLimits& limits);

// Consecutive B-spline curves traversed in order (a corner between two
// curves is treated like a G01 vertex by its turning angle); feed_mm_per_min[c]
// is the feed of curve c. Seconds.
double EstimateSplineCycleTime(const std::vector<BSplineCurve>& curves,
                               const std::vector<double>& feed_mm_per_min,
                               const MachineLimits& limits);

}  // namespace tpfit
