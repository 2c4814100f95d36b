#include "evaluation/cycle_time.h"

#include <glog/logging.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "evaluation/spline_sampling.h"
#include "geometry/bspline_kernel.h"

namespace tpfit {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kSecondsPerMinute = 60.0;

bool Fail(std::string* why, const std::string& message) {
  if (why != nullptr) *why = message;
  return false;
}
bool PositiveOrInfinite(double x) { return !std::isnan(x) && x > 0.0; }

// Commanded speed (mm/s): the program feed capped; a missing feed (<= 0 or
// NaN) runs at the cap.
double CommandedSpeed(double feed_mm_per_min, const MachineLimits& limits) {
  const double feed = (std::isfinite(feed_mm_per_min) && feed_mm_per_min > 0.0)
                          ? std::min(feed_mm_per_min, limits.max_feed_mm_per_min)
                          : limits.max_feed_mm_per_min;
  return feed / kSecondsPerMinute;
}

// Speed bound on a path of radius R from acceleration and jerk.
double RadiusSpeedLimit(double radius_mm, const MachineLimits& limits) {
  if (!(radius_mm < kInfinity)) return kInfinity;
  return std::min(std::sqrt(limits.max_acceleration_mm_per_s2 * radius_mm),
                  std::cbrt(limits.max_jerk_mm_per_s3 * radius_mm * radius_mm));
}

// Junction-deviation corner speed for unit directions a (in) and b (out).
double JunctionSpeedLimit(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                          const MachineLimits& limits) {
  const double cos_phi = std::clamp(a.dot(b), -1.0, 1.0);
  const double cos_half = std::sqrt(0.5 * (1.0 + cos_phi));  // cos(phi / 2)
  if (cos_half >= 1.0) return kInfinity;
  const double radius_mm = limits.junction_deviation_mm * cos_half / (1.0 - cos_half);
  return RadiusSpeedLimit(radius_mm, limits);
}

}  // namespace

bool MachineLimits::IsValid(std::string* why) const {
  if (!(std::isfinite(max_feed_mm_per_min) && max_feed_mm_per_min > 0.0)) {
    return Fail(why, "max_feed_mm_per_min must be finite and > 0");
  }
  if (!PositiveOrInfinite(max_acceleration_mm_per_s2)) {
    return Fail(why, "max_acceleration_mm_per_s2 must be > 0");
  }
  if (!PositiveOrInfinite(max_jerk_mm_per_s3)) return Fail(why, "max_jerk_mm_per_s3 must be > 0");
  if (!PositiveOrInfinite(block_rate_per_s)) return Fail(why, "block_rate_per_s must be > 0");
  if (!(std::isfinite(junction_deviation_mm) && junction_deviation_mm >= 0.0)) {
    return Fail(why, "junction_deviation_mm must be >= 0");
  }
  if (!(std::isfinite(spline_sample_spacing_mm) && spline_sample_spacing_mm > 0.0)) {
    return Fail(why, "spline_sample_spacing_mm must be > 0");
  }
  return true;
}

double ScanCycleTime(const std::vector<double>& segment_length_mm,
                     const std::vector<double>& station_limit_mm_per_s,
                     const std::vector<double>& segment_cap_mm_per_s,
                     double max_acceleration_mm_per_s2) {
  const std::size_t m = segment_length_mm.size();
  CHECK_EQ(station_limit_mm_per_s.size(), m + 1);
  CHECK_EQ(segment_cap_mm_per_s.size(), m);
  if (m == 0) return 0.0;
  const double a = max_acceleration_mm_per_s2;
  std::vector<double> v(m + 1);
  for (std::size_t i = 0; i <= m; ++i) {
    double cap = station_limit_mm_per_s[i];
    if (i > 0) cap = std::min(cap, segment_cap_mm_per_s[i - 1]);
    if (i < m) cap = std::min(cap, segment_cap_mm_per_s[i]);
    v[i] = cap;
  }
  v[0] = 0.0;
  v[m] = 0.0;
  for (std::size_t i = 0; i < m; ++i) {
    v[i + 1] = std::min(v[i + 1], std::sqrt(v[i] * v[i] + 2.0 * a * segment_length_mm[i]));
  }
  for (std::size_t i = m; i > 0; --i) {
    v[i - 1] = std::min(v[i - 1], std::sqrt(v[i] * v[i] + 2.0 * a * segment_length_mm[i - 1]));
  }
  double time_s = 0.0;
  for (std::size_t i = 0; i < m; ++i) {
    const double length = segment_length_mm[i];
    const double v0 = v[i], v1 = v[i + 1];
    // Peak of the accelerate-decelerate triangle, limited by the cap.
    const double peak = std::min(segment_cap_mm_per_s[i],
                                 std::sqrt(0.5 * (2.0 * a * length + v0 * v0 + v1 * v1)));
    CHECK_GT(peak, 0.0) << "segment " << i << " cannot be traversed";
    if (!(a < kInfinity)) {
      time_s += length / peak;
      continue;
    }
    const double d_acc = (peak * peak - v0 * v0) / (2.0 * a);
    const double d_dec = (peak * peak - v1 * v1) / (2.0 * a);
    const double cruise = std::max(0.0, length - d_acc - d_dec);
    time_s += (peak - v0) / a + (peak - v1) / a + cruise / peak;
  }
  return time_s;
}

double EstimatePolylineCycleTime(const Polyline& points, const std::vector<double>& feed_mm_per_min,
                                 const MachineLimits& limits) {
  CHECK_EQ(feed_mm_per_min.size() + 1, std::max<std::size_t>(points.size(), 1));
  std::vector<double> lengths, caps;
  std::vector<Eigen::Vector3d> directions;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const Eigen::Vector3d d = points[i + 1] - points[i];
    const double length = d.norm();
    if (length == 0.0) continue;
    lengths.push_back(length);
    directions.push_back(d / length);
    caps.push_back(std::min(CommandedSpeed(feed_mm_per_min[i], limits),
                            length * limits.block_rate_per_s));
  }
  std::vector<double> station(lengths.size() + 1, kInfinity);
  for (std::size_t i = 1; i < lengths.size(); ++i) {
    station[i] = JunctionSpeedLimit(directions[i - 1], directions[i], limits);
  }
  return ScanCycleTime(lengths, station, caps, limits.max_acceleration_mm_per_s2);
}

double EstimateSplineCycleTime(const std::vector<BSplineCurve>& curves,
                               const std::vector<double>& feed_mm_per_min,
                               const MachineLimits& limits) {
  CHECK_EQ(curves.size(), feed_mm_per_min.size());
  std::vector<double> lengths, caps, station;
  Eigen::Vector3d previous_end_tangent = Eigen::Vector3d::Zero();
  double previous_radius_limit = kInfinity;  // curvature bound at the last station
  for (std::size_t c = 0; c < curves.size(); ++c) {
    const SplineStations st = SampleSplineStations(curves[c], /*samples_per_span=*/1,
                                                   limits.spline_sample_spacing_mm);
    if (st.u.size() < 2) continue;
    const double speed = CommandedSpeed(feed_mm_per_min[c], limits);
    for (std::size_t i = 0; i < st.u.size(); ++i) {
      Eigen::Vector3d d[3];
      curves[c].EvaluateDerivatives(st.u[i], 2, d);
      const double speed_u = d[1].norm();
      const double k = speed_u > 0.0 ? d[1].cross(d[2]).norm() / (speed_u * speed_u * speed_u) : 0.0;
      const double radius_limit = RadiusSpeedLimit(k > 0.0 ? 1.0 / k : kInfinity, limits);
      double limit = radius_limit;
      if (i > 0 && i + 1 < st.u.size() && st.span[i + 1] != st.span[i] && speed_u > 0.0) {
        // An interior knot of a curve that is only C0 there (a degree-1 G1
        // fallback) turns like a G01 vertex: junction model with the
        // tangent of the span that ends at the knot.
        const BSplineCurve& curve = curves[c];
        const int span = FindSpan(curve.knots, curve.degree, 0.5 * (st.u[i - 1] + st.u[i]));
        Eigen::Vector3d left[2];
        EvaluateSpanDerivatives(curve.knots.data(), curve.degree, span, st.u[i],
                                &curve.control_points[span - curve.degree], 1, left);
        if (left[1].norm() > 0.0) {
          limit = std::min(limit, JunctionSpeedLimit(left[1].normalized(), d[1] / speed_u, limits));
        }
      }
      if (i == 0) {
        const Eigen::Vector3d t = speed_u > 0.0 ? Eigen::Vector3d(d[1] / speed_u) : d[1];
        if (station.empty()) {
          station.push_back(limit);
        } else {
          // The join with the previous curve: its end station is this one.
          station.back() = std::min({station.back(), limit,
                                     JunctionSpeedLimit(previous_end_tangent, t, limits)});
        }
        previous_radius_limit = std::min(previous_radius_limit, radius_limit);
        continue;
      }
      const double length = st.s_mm[i] - st.s_mm[i - 1];
      if (!(length > 0.0)) {  // a degenerate span: merge into the previous station
        station.back() = std::min(station.back(), limit);
        previous_radius_limit = std::min(previous_radius_limit, radius_limit);
        continue;
      }
      station.push_back(limit);
      lengths.push_back(length);
      // The curvature bound holds along the curve, not only at stations: a
      // segment may not speed up between two stations beyond either one's.
      caps.push_back(std::min({speed, st.span_length_mm[st.span[i - 1]] * limits.block_rate_per_s,
                               previous_radius_limit, radius_limit}));
      previous_radius_limit = radius_limit;
      if (i + 1 == st.u.size()) previous_end_tangent = d[1].normalized();
    }
  }
  if (lengths.empty()) return 0.0;
  return ScanCycleTime(lengths, station, caps, limits.max_acceleration_mm_per_s2);
}

}  // namespace tpfit
