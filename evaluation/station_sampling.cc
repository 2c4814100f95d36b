#include "evaluation/station_sampling.h"

#include <glog/logging.h>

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

// Arc-length table of a curve: per knot span, uniform parameter steps, as
// many as kTableRefinement per h of the span's control polygon (which is at
// least as long as the span); s is the chord sum, which at that density is
// the arc length to a relative (h / 8)^2 k^2 / 24.
void ArcLengthTable(const BSplineCurve& curve, double spacing_mm, std::vector<double>* u,
                    std::vector<double>* s) {
  const std::vector<double> breaks = curve.Breakpoints();
  u->assign(1, breaks.front());
  s->assign(1, 0.0);
  Eigen::Vector3d last = curve.Evaluate(breaks.front());
  for (std::size_t j = 0; j + 1 < breaks.size(); ++j) {
    const int span = FindSpan(curve.knots, curve.degree, 0.5 * (breaks[j] + breaks[j + 1]));
    double polygon_mm = 0.0;
    for (int i = span - curve.degree + 1; i <= span; ++i) {
      polygon_mm += (curve.control_points[i] - curve.control_points[i - 1]).norm();
    }
    const int steps = std::max(2, static_cast<int>(std::ceil(kTableRefinement * polygon_mm / spacing_mm)));
    for (int k = 1; k <= steps; ++k) {
      const double t = k == steps ? breaks[j + 1] : breaks[j] + (breaks[j + 1] - breaks[j]) * k / steps;
      const Eigen::Vector3d p = curve.Evaluate(t);
      u->push_back(t);
      s->push_back(s->back() + (p - last).norm());
      last = p;
    }
  }
}

// Equal arc-length steps along a curve of degree >= 2, as many as make them
// nearest to h (round, not ceil: ceil(L/h) steps are shorter than h by up to
// half, so a spline output had more stations per mm than the G01 input it
// replaced, and a corner between pieces, whose finite-difference curvature
// is 2 sin(phi) over the chord of its neighbours, read up to twice the
// input's at the same corner).
void AddCurve(const BSplineCurve& curve, std::size_t source, bool skip_first,
              const StationRule& rule, Stations* out) {
  std::vector<double> table_u, table_s;
  ArcLengthTable(curve, rule.spacing_mm, &table_u, &table_s);
  const double length = table_s.back();
  const int steps = std::max(1, static_cast<int>(std::lround(length / rule.spacing_mm)));
  std::size_t i = 0;
  for (int k = skip_first ? 1 : 0; k <= steps; ++k) {
    double u = curve.EndParameter();
    if (k < steps) {
      const double s = length * k / steps;
      while (i + 1 < table_s.size() && table_s[i] < s) ++i;  // targets ascend
      if (i == 0) {
        u = table_u.front();
      } else {
        const double ds = table_s[i] - table_s[i - 1];
        const double t = ds > 0.0 ? (s - table_s[i - 1]) / ds : 0.0;
        u = table_u[i - 1] + t * (table_u[i] - table_u[i - 1]);
      }
    }
    Add(curve.Evaluate(u), source, u, out);
  }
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
      AddCurve(curve, c, skip_first, rule, &raw);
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
