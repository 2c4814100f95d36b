#include "evaluation/cycle_time.h"

#include <glog/logging.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

#include "geometry/bspline_kernel.h"

namespace tpfit {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kSecondsPerMinute = 60.0;
constexpr std::size_t kNoJunction = std::numeric_limits<std::size_t>::max();

bool Fail(std::string* why, const std::string& message) {
  if (why != nullptr) *why = message;
  return false;
}
bool LimitOrZero(double x) { return !std::isnan(x) && x >= 0.0; }

// The limits with 0 read as "no limit" (the options' spelling of infinity).
MachineLimits EffectiveLimits(const MachineLimits& given) {
  MachineLimits l = given;
  for (double* x : {&l.max_acceleration_mm_per_s2, &l.max_jerk_mm_per_s3, &l.block_rate_per_s}) {
    if (*x == 0.0) *x = kInfinity;
  }
  return l;
}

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

// The corner arc of the junction-deviation model at a vertex: the tool
// runs it at `speed` or less, over `half_length_mm` of path either side of
// the vertex (0: the bound holds at the vertex only). That is half the
// arc's own length R phi, not its tangent length R tan(phi / 2): the path
// length stays the polyline's, and at a hairpin (R -> 0) the tangent
// length tends to the junction deviation while the arc, and its time,
// vanish.
struct CornerArc {
  double speed = kInfinity;
  double half_length_mm = 0.0;
};

// The corner arc for unit directions a (in) and b (out) between moves at
// least `shorter_move_mm` long.
CornerArc JunctionArc(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double shorter_move_mm,
                      const MachineLimits& limits) {
  const double cos_phi = std::clamp(a.dot(b), -1.0, 1.0);
  const double cos_half = std::sqrt(0.5 * (1.0 + cos_phi));  // cos(phi / 2)
  if (cos_half >= 1.0) return {};
  double radius_mm = limits.junction_deviation_mm * cos_half / (1.0 - cos_half);
  CornerArc arc;
  if (limits.corner_arc_within_moves) {
    // Tangent length R tan(phi/2) <= half the shorter move.
    const double sin_half = std::sqrt(std::max(0.0, 1.0 - cos_half * cos_half));
    if (sin_half > 0.0) {
      radius_mm = std::min(radius_mm, 0.5 * shorter_move_mm * cos_half / sin_half);
      if (limits.corner_arc_time) arc.half_length_mm = radius_mm * std::acos(cos_half);  // R phi / 2
    }
  }
  arc.speed = RadiusSpeedLimit(radius_mm, limits);
  return arc;
}

// The speed bound of a corner arc holds along the arc, not only at its
// vertex: the segments within arc.half_length_mm of station i run at most
// arc.speed, and a segment the arc ends inside is split there (a new
// station without a bound of its own). `arcs` has one entry per station.
// Without this a dense polyline would speed up between its vertices where
// the arcs leave no straight part, faster than the circle they run on.
void CoverCornerArcs(const std::vector<CornerArc>& arcs, std::vector<double>* lengths,
                     std::vector<double>* stations, std::vector<double>* caps) {
  const std::size_t m = lengths->size();
  CHECK_EQ(arcs.size(), m + 1);
  struct Cover {
    double length_mm = 0.0;
    double speed = kInfinity;
  };
  std::vector<Cover> head(m), tail(m);  // partial cover from a segment's start / end
  for (std::size_t s = 0; s <= m; ++s) {
    const CornerArc& arc = arcs[s];
    if (!(arc.half_length_mm > 0.0) || !(arc.speed < kInfinity)) continue;
    // Outward from the vertex, one way: whole segments are capped, the one
    // the arc ends inside is covered in part from the vertex's side.
    const auto walk = [&](bool forward, std::vector<Cover>* partial) {
      double rest = arc.half_length_mm;
      for (std::size_t n = 0; rest > 0.0 && (forward ? s + n < m : n < s); ++n) {
        const std::size_t k = forward ? s + n : s - 1 - n;
        if (rest >= (*lengths)[k]) {
          (*caps)[k] = std::min((*caps)[k], arc.speed);
          rest -= (*lengths)[k];
        } else {
          Cover& c = (*partial)[k];
          c = {std::max(c.length_mm, rest), std::min(c.speed, arc.speed)};
          rest = 0.0;
        }
      }
    };
    walk(/*forward=*/true, &head);
    walk(/*forward=*/false, &tail);
  }
  std::vector<double> new_lengths, new_stations = {(*stations)[0]}, new_caps;
  for (std::size_t j = 0; j < m; ++j) {
    const double length = (*lengths)[j], cap = (*caps)[j];
    const double h = head[j].length_mm, t = tail[j].length_mm;
    std::array<std::pair<double, double>, 3> pieces;  // (length, cap) in path order
    std::size_t count = 0;
    if (h + t >= length) {
      pieces[count++] = {length, std::min({cap, head[j].speed, tail[j].speed})};
    } else {
      if (h > 0.0) pieces[count++] = {h, std::min(cap, head[j].speed)};
      pieces[count++] = {length - h - t, cap};
      if (t > 0.0) pieces[count++] = {t, std::min(cap, tail[j].speed)};
    }
    for (std::size_t k = 0; k < count; ++k) {
      if (k > 0) new_stations.push_back(kInfinity);
      new_lengths.push_back(pieces[k].first);
      new_caps.push_back(pieces[k].second);
    }
    new_stations.push_back((*stations)[j + 1]);
  }
  *lengths = std::move(new_lengths);
  *stations = std::move(new_stations);
  *caps = std::move(new_caps);
}

}  // namespace

bool MachineLimits::IsValid(std::string* why) const {
  if (!(std::isfinite(max_feed_mm_per_min) && max_feed_mm_per_min > 0.0)) {
    return Fail(why, "max_feed_mm_per_min must be finite and > 0");
  }
  if (!LimitOrZero(max_acceleration_mm_per_s2)) {
    return Fail(why, "max_acceleration_mm_per_s2 must be >= 0 (0: unlimited)");
  }
  if (!LimitOrZero(max_jerk_mm_per_s3)) {
    return Fail(why, "max_jerk_mm_per_s3 must be >= 0 (0: unlimited)");
  }
  if (!LimitOrZero(block_rate_per_s)) return Fail(why, "block_rate_per_s must be >= 0 (0: unlimited)");
  if (!(std::isfinite(junction_deviation_mm) && junction_deviation_mm >= 0.0)) {
    return Fail(why, "junction_deviation_mm must be >= 0");
  }
  if (!(std::isfinite(spline_sample_spacing_mm) && spline_sample_spacing_mm > 0.0)) {
    return Fail(why, "spline_sample_spacing_mm must be > 0");
  }
  if (!(std::isfinite(spline_bound_sample_spacing_mm) && spline_bound_sample_spacing_mm >= 0.0)) {
    return Fail(why, "spline_bound_sample_spacing_mm must be >= 0 (0: no refinement)");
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
                                 const MachineLimits& given) {
  const MachineLimits limits = EffectiveLimits(given);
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
  std::vector<CornerArc> arcs(lengths.size() + 1);
  for (std::size_t i = 1; i < lengths.size(); ++i) {
    arcs[i] = JunctionArc(directions[i - 1], directions[i], std::min(lengths[i - 1], lengths[i]),
                          limits);
    station[i] = arcs[i].speed;
  }
  CoverCornerArcs(arcs, &lengths, &station, &caps);
  return ScanCycleTime(lengths, station, caps, limits.max_acceleration_mm_per_s2);
}

namespace {

// Whether the curvature bound at one of the span's `steps` + 1 uniform
// samples on [u0, u1] comes within kBoundRefineFactor of `speed`: the span's
// bound may then bind, and a segment capped by its ends' bounds holds the
// low speed over a whole sample step beside a curvature peak.
bool CurvatureBoundNear(const BSplineCurve& curve, int span, double u0, double u1, int steps,
                        double speed, const MachineLimits& limits) {
  constexpr double kBoundRefineFactor = 2.0;
  const Eigen::Vector3d* local = &curve.control_points[span - curve.degree];
  for (int k = 0; k <= steps; ++k) {
    const double u = k == steps ? u1 : u0 + (u1 - u0) * k / steps;
    Eigen::Vector3d d[3];
    EvaluateSpanDerivatives(curve.knots.data(), curve.degree, span, u, local, 2, d);
    const double speed_u = d[1].norm();
    if (!(speed_u > 0.0)) continue;
    const double kappa = d[1].cross(d[2]).norm() / (speed_u * speed_u * speed_u);
    if (kappa > 0.0 && RadiusSpeedLimit(1.0 / kappa, limits) < kBoundRefineFactor * speed) {
      return true;
    }
  }
  return false;
}

}  // namespace

double EstimateSplineCycleTime(const std::vector<BSplineCurve>& curves,
                               const std::vector<double>& feed_mm_per_min,
                               const MachineLimits& given) {
  const MachineLimits limits = EffectiveLimits(given);
  CHECK_EQ(curves.size(), feed_mm_per_min.size());
  std::vector<double> lengths, caps, station;
  Eigen::Vector3d previous_end_tangent = Eigen::Vector3d::Zero();
  double previous_radius_limit = kInfinity;  // curvature bound at the last station
  double previous_span_mm = kInfinity;       // arc length of the last knot span
  std::vector<std::pair<std::size_t, CornerArc>> junction_arcs;  // (station, its arc)
  for (std::size_t c = 0; c < curves.size(); ++c) {
    const BSplineCurve& curve = curves[c];
    const double speed = CommandedSpeed(feed_mm_per_min[c], limits);
    const std::vector<double> breaks = curve.Breakpoints();
    for (std::size_t j = 0; j + 1 < breaks.size(); ++j) {
      const int span = FindSpan(curve.knots, curve.degree, 0.5 * (breaks[j] + breaks[j + 1]));
      const Eigen::Vector3d* local = &curve.control_points[span - curve.degree];
      // Samples: uniform parameter steps, one per spacing of the span's
      // control polygon (at least as long as the span); segment lengths are
      // the chords between samples.
      double polygon_mm = 0.0;
      for (int i = 1; i <= curve.degree; ++i) polygon_mm += (local[i] - local[i - 1]).norm();
      int steps =
          std::max(1, static_cast<int>(std::ceil(polygon_mm / limits.spline_sample_spacing_mm)));
      if (limits.spline_bound_sample_spacing_mm > 0.0) {
        const int fine = std::max(
            1, static_cast<int>(std::ceil(polygon_mm / limits.spline_bound_sample_spacing_mm)));
        if (fine > steps &&
            CurvatureBoundNear(curve, span, breaks[j], breaks[j + 1], steps, speed, limits)) {
          steps = fine;
        }
      }
      const std::size_t first_segment = lengths.size();
      Eigen::Vector3d last_point = Eigen::Vector3d::Zero();
      std::size_t junction_station = kNoJunction;
      Eigen::Vector3d junction_in, junction_out;
      for (int k = 0; k <= steps; ++k) {
        const double u = k == steps ? breaks[j + 1] : breaks[j] + (breaks[j + 1] - breaks[j]) * k / steps;
        Eigen::Vector3d d[3];
        EvaluateSpanDerivatives(curve.knots.data(), curve.degree, span, u, local, 2, d);
        const double speed_u = d[1].norm();
        const double kappa =
            speed_u > 0.0 ? d[1].cross(d[2]).norm() / (speed_u * speed_u * speed_u) : 0.0;
        const double radius_limit = RadiusSpeedLimit(kappa > 0.0 ? 1.0 / kappa : kInfinity, limits);
        const Eigen::Vector3d tangent = speed_u > 0.0 ? Eigen::Vector3d(d[1] / speed_u) : d[1];
        if (k == 0) {
          // The span's start is the previous span's (or curve's) end station:
          // a corner there (a C0 knot of a degree-1 G1 fallback, or a join
          // between curves) is a junction like a G01 vertex, between this
          // span and the last (their lengths are known once this one is
          // sampled, below).
          if (station.empty()) {
            station.push_back(radius_limit);
          } else {
            station.back() = std::min(station.back(), radius_limit);
            junction_station = station.size() - 1;
            junction_in = previous_end_tangent;
            junction_out = tangent;
          }
          previous_radius_limit = std::min(previous_radius_limit, radius_limit);
          last_point = d[0];
          continue;
        }
        const double length = (d[0] - last_point).norm();
        last_point = d[0];
        if (k == steps) previous_end_tangent = tangent;
        if (!(length > 0.0)) {  // a degenerate step: merge into the previous station
          station.back() = std::min(station.back(), radius_limit);
          previous_radius_limit = std::min(previous_radius_limit, radius_limit);
          continue;
        }
        station.push_back(radius_limit);
        lengths.push_back(length);
        // The curvature bound holds along the curve, not only at samples: a
        // segment may not speed up between two samples beyond either one's.
        caps.push_back(std::min({speed, previous_radius_limit, radius_limit}));
        previous_radius_limit = radius_limit;
      }
      // Block rate: the span is one block.
      double span_mm = 0.0;
      for (std::size_t i = first_segment; i < lengths.size(); ++i) span_mm += lengths[i];
      for (std::size_t i = first_segment; i < lengths.size(); ++i) {
        caps[i] = std::min(caps[i], span_mm * limits.block_rate_per_s);
      }
      if (junction_station != kNoJunction) {
        const CornerArc arc =
            JunctionArc(junction_in, junction_out, std::min(previous_span_mm, span_mm), limits);
        station[junction_station] = std::min(station[junction_station], arc.speed);
        junction_arcs.push_back({junction_station, arc});
      }
      previous_span_mm = span_mm;
    }
  }
  if (lengths.empty()) return 0.0;
  std::vector<CornerArc> arcs(station.size());
  for (const auto& [at, arc] : junction_arcs) arcs[at] = arc;
  CoverCornerArcs(arcs, &lengths, &station, &caps);
  return ScanCycleTime(lengths, station, caps, limits.max_acceleration_mm_per_s2);
}

}  // namespace tpfit
