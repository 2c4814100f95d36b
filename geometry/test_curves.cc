#include "geometry/test_curves.h"

#include <glog/logging.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>

namespace tpfit {
namespace {

void Push(AnalyticSamples* s, const Eigen::Vector3d& p, double kappa, double tau) {
  s->points.push_back(p);
  s->curvature_per_mm.push_back(kappa);
  s->torsion_per_mm.push_back(tau);
}

// Arc of radius r about `centre` in the XY plane from angle a0 through
// sweep; samples i = first..count-1 of `count` equal steps.
void PushArc(AnalyticSamples* s, const Eigen::Vector3d& centre, double r, double a0, double sweep,
             int count, int first) {
  for (int i = first; i < count; ++i) {
    const double a = a0 + sweep * i / (count - 1.0);
    Push(s, centre + Eigen::Vector3d(r * std::cos(a), r * std::sin(a), 0), 1.0 / r, 0.0);
  }
}

void PushSegment(AnalyticSamples* s, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                 double spacing_mm, int first) {
  const int n = PointCountForSpacing((b - a).norm(), spacing_mm);
  for (int i = first; i < n; ++i) Push(s, a + (b - a) * (i / (n - 1.0)), 0.0, 0.0);
}

}  // namespace

int PointCountForSpacing(double length_mm, double spacing_mm) {
  CHECK_GT(spacing_mm, 0.0);
  return std::max(2, static_cast<int>(std::ceil(length_mm / spacing_mm - 1e-9)) + 1);
}

AnalyticSamples CircleArc(double radius_mm, double angle_rad, int count) {
  CHECK_GE(count, 2);
  CHECK_GT(radius_mm, 0.0);
  AnalyticSamples s;
  PushArc(&s, Eigen::Vector3d::Zero(), radius_mm, 0.0, angle_rad, count, 0);
  std::ostringstream g;
  g << "circle_arc(radius_mm=" << radius_mm << ", angle_rad=" << angle_rad << ", count=" << count
    << ")";
  s.generator = g.str();
  return s;
}

AnalyticSamples Helix(double radius_mm, double rise_mm_per_rad, double angle_rad, int count) {
  CHECK_GE(count, 2);
  const double r = radius_mm, c = rise_mm_per_rad, denominator = r * r + c * c;
  CHECK_GT(denominator, 0.0);
  AnalyticSamples s;
  for (int i = 0; i < count; ++i) {
    // Constant speed sqrt(r^2 + c^2): equal steps in t are equal in length.
    const double t = angle_rad * i / (count - 1.0);
    Push(&s, {r * std::cos(t), r * std::sin(t), c * t}, r / denominator, c / denominator);
  }
  std::ostringstream g;
  g << "helix(radius_mm=" << r << ", rise_mm_per_rad=" << c << ", angle_rad=" << angle_rad
    << ", count=" << count << ")";
  s.generator = g.str();
  return s;
}

AnalyticSamples StraightLine(const Eigen::Vector3d& from, const Eigen::Vector3d& to, int count) {
  CHECK_GE(count, 2);
  AnalyticSamples s;
  for (int i = 0; i < count; ++i) Push(&s, from + (to - from) * (i / (count - 1.0)), 0.0, 0.0);
  std::ostringstream g;
  g << "straight_line(from=" << from.transpose() << ", to=" << to.transpose() << ", count=" << count
    << ")";
  s.generator = g.str();
  return s;
}

AnalyticSamples PlaneSine(double amplitude_mm, double x_length_mm, int count) {
  CHECK_GE(count, 2);
  const double a = amplitude_mm;
  AnalyticSamples s;
  for (int i = 0; i < count; ++i) {
    const double x = x_length_mm * i / (count - 1.0);
    const double slope = a * std::cos(x);
    Push(&s, {x, a * std::sin(x), 0.0},
         std::abs(a * std::sin(x)) / std::pow(1.0 + slope * slope, 1.5), 0.0);
  }
  std::ostringstream g;
  g << "plane_sine(amplitude_mm=" << a << ", x_length_mm=" << x_length_mm << ", count=" << count
    << ")";
  s.generator = g.str();
  return s;
}

AnalyticSamples EllipseCamChords(double a_mm, double b_mm, double sagitta_mm) {
  CHECK_GT(a_mm, 0.0);
  CHECK_GT(b_mm, 0.0);
  CHECK_GT(sagitta_mm, 0.0);
  const auto at = [&](double t) {
    return Eigen::Vector3d(a_mm * std::cos(t), b_mm * std::sin(t), 0.0);
  };
  const auto curvature = [&](double t) {
    const double sn = std::sin(t), cs = std::cos(t);
    return a_mm * b_mm / std::pow(a_mm * a_mm * sn * sn + b_mm * b_mm * cs * cs, 1.5);
  };
  AnalyticSamples s;
  double t = 0.0;
  Push(&s, at(t), curvature(t), 0.0);
  while (t < M_PI) {
    double step = 1e-3;
    while (t + 1.05 * step <= M_PI) {
      const double longer = 1.05 * step;
      const Eigen::Vector3d p = at(t), q = at(t + longer), m = at(t + longer / 2);
      if ((m - p).cross(q - p).norm() / (q - p).norm() > sagitta_mm) break;
      step = longer;
    }
    t = std::min(M_PI, t + step);
    Push(&s, at(t), curvature(t), 0.0);
  }
  std::ostringstream g;
  g << "ellipse_cam_chords(a_mm=" << a_mm << ", b_mm=" << b_mm << ", sagitta_mm=" << sagitta_mm
    << ")";
  s.generator = g.str();
  return s;
}

AnalyticSamples LineThenArc(double line_length_mm, double radius_mm, double arc_angle_rad,
                            double spacing_mm) {
  CHECK_GT(radius_mm, 0.0);
  CHECK_GT(arc_angle_rad, 0.0);
  AnalyticSamples s;
  PushSegment(&s, {-line_length_mm, 0, 0}, Eigen::Vector3d::Zero(), spacing_mm, 0);
  s.curvature_per_mm.back() = 1.0 / radius_mm;  // the junction belongs to the arc
  // Centre above the origin: the arc starts at the origin heading +X.
  const int n = PointCountForSpacing(radius_mm * arc_angle_rad, spacing_mm);
  PushArc(&s, {0, radius_mm, 0}, radius_mm, -M_PI / 2, arc_angle_rad, n, 1);
  std::ostringstream g;
  g << "line_then_arc(line_length_mm=" << line_length_mm << ", radius_mm=" << radius_mm
    << ", arc_angle_rad=" << arc_angle_rad << ", spacing_mm=" << spacing_mm << ")";
  s.generator = g.str();
  return s;
}

AnalyticSamples Polygon(const std::vector<Eigen::Vector3d>& vertices, double spacing_mm) {
  CHECK_GE(vertices.size(), 2u);
  AnalyticSamples s;
  const std::size_t n = vertices.size();
  for (std::size_t i = 0; i < n; ++i) {
    PushSegment(&s, vertices[i], vertices[(i + 1) % n], spacing_mm, i == 0 ? 0 : 1);
    s.curvature_per_mm.back() = std::numeric_limits<double>::infinity();  // next vertex
  }
  s.curvature_per_mm.front() = std::numeric_limits<double>::infinity();
  std::ostringstream g;
  g << "polygon(vertices=" << n << ", spacing_mm=" << spacing_mm << ")";
  s.generator = g.str();
  return s;
}

AnalyticSamples RoundedRectangle(double width_mm, double height_mm, double corner_radius_mm,
                                 double spacing_mm) {
  const double w = width_mm, h = height_mm, r = corner_radius_mm;
  CHECK(r > 0 && 2 * r < w && 2 * r < h) << "corner radius " << r;
  AnalyticSamples s;
  const int arc_n = PointCountForSpacing(r * M_PI / 2, spacing_mm);
  // Bottom edge from its middle, then corners and edges counter-clockwise.
  PushSegment(&s, {w / 2, 0, 0}, {w - r, 0, 0}, spacing_mm, 0);
  s.curvature_per_mm.back() = 1.0 / r;  // tangency point
  PushArc(&s, {w - r, r, 0}, r, -M_PI / 2, M_PI / 2, arc_n, 1);
  PushSegment(&s, {w, r, 0}, {w, h - r, 0}, spacing_mm, 1);
  s.curvature_per_mm.back() = 1.0 / r;  // tangency point
  PushArc(&s, {w - r, h - r, 0}, r, 0, M_PI / 2, arc_n, 1);
  PushSegment(&s, {w - r, h, 0}, {r, h, 0}, spacing_mm, 1);
  s.curvature_per_mm.back() = 1.0 / r;  // tangency point
  PushArc(&s, {r, h - r, 0}, r, M_PI / 2, M_PI / 2, arc_n, 1);
  PushSegment(&s, {0, h - r, 0}, {0, r, 0}, spacing_mm, 1);
  s.curvature_per_mm.back() = 1.0 / r;  // tangency point
  PushArc(&s, {r, r, 0}, r, M_PI, M_PI / 2, arc_n, 1);
  PushSegment(&s, {r, 0, 0}, {w / 2, 0, 0}, spacing_mm, 1);
  std::ostringstream g;
  g << "rounded_rectangle(width_mm=" << w << ", height_mm=" << h << ", corner_radius_mm=" << r
    << ", spacing_mm=" << spacing_mm << ")";
  s.generator = g.str();
  return s;
}

std::vector<Eigen::Vector3d> AddGaussianNoise(const std::vector<Eigen::Vector3d>& points,
                                              double sigma_mm, std::uint64_t seed, bool planar_xy) {
  CHECK_GE(sigma_mm, 0.0);
  if (sigma_mm == 0.0) return points;  // normal_distribution needs sigma > 0
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma_mm);
  std::vector<Eigen::Vector3d> out = points;
  for (Eigen::Vector3d& p : out) {
    p.x() += noise(rng);
    p.y() += noise(rng);
    if (!planar_xy) p.z() += noise(rng);
  }
  return out;
}

}  // namespace tpfit
