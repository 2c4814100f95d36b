#include "evaluation/station_sampling.h"

#include <glog/logging.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/bspline_kernel.h"

namespace tpfit {
namespace {

constexpr double kNoParameter = std::numeric_limits<double>::quiet_NaN();
// The arc-length table of a curve is 8 times finer than the stations, so
// that linear interpolation of u in it places stations within a small
// fraction of h of their equal-arc-length targets.
constexpr double kTableRefinement = 8.0;

void CheckRule(const StationRule& rule) {
  CHECK_GT(rule.spacing_mm, 0.0);
  CHECK_GT(rule.long_segment_factor, 1.0);
  CHECK_GT(rule.merge_distance_mm, 0.0);
  CHECK_GE(rule.chordal_tolerance_mm, 0.0);
}

void Add(const Eigen::Vector3d& p, std::size_t source, double u, Stations* out) {
  out->points_mm.push_back(p);
  out->source_index.push_back(source);
  out->u.push_back(u);
}

// The vertices (u[j] their parameters, or NaN) with new points on the long
// segments; vertex j's station index goes to vertex_station[j] (polylines
// only: a curve after the first skips its start, the previous end).
void AddPolyline(const Polyline& vertices, const std::vector<double>& u, std::size_t source_of_curve,
                 bool sources_are_vertices, bool skip_first, const StationRule& rule,
                 Stations* out, std::vector<std::size_t>* vertex_station) {
  for (std::size_t j = 0; j < vertices.size(); ++j) {
    const std::size_t source = sources_are_vertices ? j : source_of_curve;
    if (j > 0) {
      const double length = (vertices[j] - vertices[j - 1]).norm();
      if (length > rule.long_segment_factor * rule.spacing_mm) {
        const int steps = static_cast<int>(std::ceil(length / rule.spacing_mm));
        for (int k = 1; k < steps; ++k) {
          const double t = static_cast<double>(k) / steps;
          Add(vertices[j - 1] + t * (vertices[j] - vertices[j - 1]),
              sources_are_vertices ? j - 1 : source, u[j - 1] + t * (u[j] - u[j - 1]), out);
        }
      }
    }
    if (j == 0 && skip_first) continue;  // the previous curve's end station
    if (vertex_station != nullptr) vertex_station->push_back(out->points_mm.size());
    Add(vertices[j], source, u[j], out);
  }
}

// Curvature of a curve at u (0 where its first derivative vanishes);
// `point`, if given, gets C(u) from the same evaluation.
double CurvatureAt(const BSplineCurve& curve, double u, Eigen::Vector3d* point = nullptr) {
  Eigen::Vector3d d[3];
  curve.EvaluateDerivatives(u, 2, d);
  if (point != nullptr) *point = d[0];
  const double speed = d[1].norm();
  return speed > 0.0 ? d[1].cross(d[2]).norm() / (speed * speed * speed) : 0.0;
}

// Unit direction of a curve at its start or end (by its first derivative;
// zero where that vanishes).
Eigen::Vector3d EndDirection(const BSplineCurve& curve, bool at_end) {
  Eigen::Vector3d d[2];
  curve.EvaluateDerivatives(at_end ? curve.EndParameter() : curve.StartParameter(), 1, d);
  return d[1].norm() > 0.0 ? Eigen::Vector3d(d[1].normalized()) : Eigen::Vector3d::Zero();
}

// Station density (stations per mm) a curve of curvature k calls for: 1/h,
// or a CAM system's chord sqrt(8 eps / k) where that is shorter.
double Density(double k, const StationRule& rule) {
  const double uniform = 1.0 / rule.spacing_mm;
  if (!(rule.chordal_tolerance_mm > 0.0)) return uniform;
  // Never denser than two stations per merge distance, which would merge.
  const double densest = 0.5 / rule.merge_distance_mm;
  return std::max(uniform, std::min(densest, std::sqrt(k / (8.0 * rule.chordal_tolerance_mm))));
}

// Measure table of a curve: per knot span, uniform parameter steps, as many
// as kTableRefinement per station step over the span's control polygon
// (which is at least as long as the span), the step being h or shorter by
// the span's sampled curvature; m accumulates chord length x station
// density (the chord sum is the arc length to a relative
// (step / 8)^2 k^2 / 24).
void MeasureTable(const BSplineCurve& curve, const StationRule& rule, bool start_corner,
                  bool end_corner, std::vector<double>* u, std::vector<double>* m) {
  constexpr int kCurvatureProbes = 5;
  const std::vector<double> breaks = curve.Breakpoints();
  u->assign(1, breaks.front());
  m->assign(1, 0.0);
  Eigen::Vector3d last = curve.Evaluate(breaks.front());
  const Eigen::Vector3d first_point = last;
  const Eigen::Vector3d last_point = curve.Evaluate(breaks.back());
  // Within h of a corner join the steps stay h (see the header).
  const auto near_corner = [&](const Eigen::Vector3d& x) {
    return (start_corner && (x - first_point).norm() < rule.spacing_mm) ||
           (end_corner && (x - last_point).norm() < rule.spacing_mm);
  };
  for (std::size_t j = 0; j + 1 < breaks.size(); ++j) {
    const int span = FindSpan(curve.knots, curve.degree, 0.5 * (breaks[j] + breaks[j + 1]));
    double polygon_mm = 0.0;
    for (int i = span - curve.degree + 1; i <= span; ++i) {
      polygon_mm += (curve.control_points[i] - curve.control_points[i - 1]).norm();
    }
    double density = 1.0 / rule.spacing_mm;
    if (rule.chordal_tolerance_mm > 0.0) {
      for (int k = 0; k <= kCurvatureProbes; ++k) {
        const double t = breaks[j] + (breaks[j + 1] - breaks[j]) * k / kCurvatureProbes;
        density = std::max(density, Density(CurvatureAt(curve, t), rule));
      }
    }
    const int steps =
        std::max(2, static_cast<int>(std::ceil(kTableRefinement * polygon_mm * density)));
    for (int k = 1; k <= steps; ++k) {
      const double t0 = breaks[j] + (breaks[j + 1] - breaks[j]) * (k - 1) / steps;
      const double t = k == steps ? breaks[j + 1] : breaks[j] + (breaks[j + 1] - breaks[j]) * k / steps;
      const Eigen::Vector3d p = curve.Evaluate(t);
      double weight = 1.0 / rule.spacing_mm;
      if (rule.chordal_tolerance_mm > 0.0) {  // one evaluation gives the place and k
        Eigen::Vector3d at_mid;
        const double k_mid = CurvatureAt(curve, 0.5 * (t0 + t), &at_mid);
        if (!near_corner(at_mid)) weight = Density(k_mid, rule);
      }
      u->push_back(t);
      m->push_back(m->back() + (p - last).norm() * weight);
      last = p;
    }
  }
}

// y at x by linear interpolation in the table (xs ascending), clamped to its
// ends: a parameter from a measure, or a measure from a parameter.
double Interpolate(const std::vector<double>& xs, const std::vector<double>& ys, double x) {
  const auto it = std::lower_bound(xs.begin(), xs.end(), x);
  if (it == xs.begin()) return ys.front();
  if (it == xs.end()) return ys.back();
  const std::size_t i = static_cast<std::size_t>(it - xs.begin());
  const double dx = xs[i] - xs[i - 1];
  const double t = dx > 0.0 ? (x - xs[i - 1]) / dx : 0.0;
  return ys[i - 1] + t * (ys[i] - ys[i - 1]);
}

// The parameter of the curve point at chord `h` from its start (from_end
// false) or end, found along the table from that end and bisected; NaN when
// the whole curve lies within h of that end.
double ParameterAtChord(const BSplineCurve& curve, const std::vector<double>& table_u, double h,
                        bool from_end) {
  constexpr int kBisections = 40;
  const double end_u = from_end ? table_u.back() : table_u.front();
  const Eigen::Vector3d end = curve.Evaluate(end_u);
  const std::size_t n = table_u.size();
  double inside = end_u;
  for (std::size_t k = 1; k < n; ++k) {
    const double u = from_end ? table_u[n - 1 - k] : table_u[k];
    if ((curve.Evaluate(u) - end).norm() < h) {
      inside = u;
      continue;
    }
    double lo = inside, hi = u;  // within h at lo, not at hi
    for (int i = 0; i < kBisections; ++i) {
      const double mid = 0.5 * (lo + hi);
      ((curve.Evaluate(mid) - end).norm() < h ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  }
  return kNoParameter;
}

// Steps along a curve of degree >= 2 equally spaced in the measure (equal
// arc-length steps when no chordal tolerance is given), as many as make them
// nearest to the rule's resolution (round, not ceil: ceil(L/h) steps are
// shorter than h by up to half, so a spline output had more stations per mm
// than the G01 input it replaced, and a corner between pieces, whose
// finite-difference curvature is 2 sin(phi) over the chord of its
// neighbours, read up to twice the input's at the same corner). Next to a
// corner join the station sits at chord h from it, as the input's vertex
// sits a move from its corner (equal steps put it up to h / 2 closer or
// farther, and the corner read sharper or gentler for it: mb31 at
// 0.01 mm, a raster turnaround 13.54 /mm on the input, 13.81 on a fit whose
// station there was 0.144 mm away, h 0.15 mm).
void AddCurve(const BSplineCurve& curve, std::size_t source, bool skip_first, bool start_corner,
              bool end_corner, const StationRule& rule, Stations* out) {
  std::vector<double> table_u, table_m;
  MeasureTable(curve, rule, start_corner, end_corner, &table_u, &table_m);
  const double h = rule.spacing_mm;
  double u_first = kNoParameter, u_last = kNoParameter;
  if (start_corner) u_first = ParameterAtChord(curve, table_u, h, /*from_end=*/false);
  if (end_corner) u_last = ParameterAtChord(curve, table_u, h, /*from_end=*/true);
  // Fixed stations only where they leave at least a step between them.
  double lo = 0.0, hi = table_m.back();
  const double m_first = std::isnan(u_first) ? lo : Interpolate(table_u, table_m, u_first);
  const double m_last = std::isnan(u_last) ? hi : Interpolate(table_u, table_m, u_last);
  if (!(m_last - m_first >= 1.0)) {
    u_first = u_last = kNoParameter;  // too short: equal steps end to end
  } else {
    lo = m_first;
    hi = m_last;
  }
  if (!skip_first) Add(curve.Evaluate(table_u.front()), source, table_u.front(), out);
  if (!std::isnan(u_first)) Add(curve.Evaluate(u_first), source, u_first, out);
  const int steps = std::max(1, static_cast<int>(std::lround(hi - lo)));
  for (int k = 1; k < steps; ++k) {
    const double u = Interpolate(table_m, table_u, lo + (hi - lo) * k / steps);
    Add(curve.Evaluate(u), source, u, out);
  }
  if (!std::isnan(u_last)) Add(curve.Evaluate(u_last), source, u_last, out);
  Add(curve.Evaluate(curve.EndParameter()), source, curve.EndParameter(), out);
}

// Merges stations closer than the merge distance; remaps vertex_station.
Stations Merge(const Stations& raw, const StationRule& rule) {
  const std::vector<std::size_t> kept = ReducePoints(raw.points_mm, rule.merge_distance_mm);
  Stations out;
  std::vector<std::size_t> new_index(raw.points_mm.size(), 0);
  std::size_t k = 0;
  for (std::size_t i = 0; i < raw.points_mm.size(); ++i) {
    // A dropped station maps to the last kept one at or before it.
    while (k + 1 < kept.size() && kept[k + 1] <= i) ++k;
    new_index[i] = k;
  }
  for (std::size_t i : kept) Add(raw.points_mm[i], raw.source_index[i], raw.u[i], &out);
  for (std::size_t v : raw.vertex_station) out.vertex_station.push_back(new_index[v]);
  return out;
}

}  // namespace

Stations PolylineStations(const Polyline& points, const StationRule& rule) {
  CheckRule(rule);
  Stations raw;
  const std::vector<double> no_u(points.size(), kNoParameter);
  AddPolyline(points, no_u, 0, /*sources_are_vertices=*/true, /*skip_first=*/false, rule, &raw,
              &raw.vertex_station);
  return Merge(raw, rule);
}

Stations CurveStations(const std::vector<BSplineCurve>& curves, const StationRule& rule) {
  CheckRule(rule);
  Stations raw;
  // corner[c]: the join between curves c - 1 and c turns by more than the
  // corner angle.
  std::vector<bool> corner(curves.size() + 1, false);
  for (std::size_t c = 1; c < curves.size(); ++c) {
    const Eigen::Vector3d in = EndDirection(curves[c - 1], true);
    const Eigen::Vector3d out = EndDirection(curves[c], false);
    corner[c] = in.dot(out) < std::cos(rule.corner_angle_rad);
  }
  for (std::size_t c = 0; c < curves.size(); ++c) {
    const BSplineCurve& curve = curves[c];
    const bool skip_first = !raw.points_mm.empty();
    if (curve.degree == 1) {
      // A clamped degree-1 curve is the polyline of its control points;
      // control point j sits at knot j + 1.
      std::vector<double> u(curve.control_points.size());
      for (std::size_t j = 0; j < u.size(); ++j) u[j] = curve.knots[j + 1];
      AddPolyline(curve.control_points, u, c, /*sources_are_vertices=*/false, skip_first, rule,
                  &raw, nullptr);
    } else {
      AddCurve(curve, c, skip_first, corner[c], corner[c + 1], rule, &raw);
    }
  }
  return Merge(raw, rule);
}

double MedianSegmentLength(const std::vector<Polyline>& reduced_runs) {
  std::vector<double> lengths;
  for (const Polyline& run : reduced_runs) {
    for (std::size_t i = 1; i < run.size(); ++i) lengths.push_back((run[i] - run[i - 1]).norm());
  }
  if (lengths.empty()) return 0.0;
  const auto mid = lengths.begin() + static_cast<std::ptrdiff_t>(lengths.size() / 2);
  std::nth_element(lengths.begin(), mid, lengths.end());
  return *mid;
}

}  // namespace tpfit
