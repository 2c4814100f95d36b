#include <cmath>
#include <random>

#include "tests/pipeline/hbp_test_paths.h"

namespace tpfit::testing {

PathWithCorners SampledPolygon(const std::vector<Eigen::Vector3d>& vertices, double step_mm) {
  PathWithCorners out;
  out.points.push_back(vertices[0]);
  for (std::size_t v = 0; v + 1 < vertices.size(); ++v) {
    const Eigen::Vector3d a = vertices[v], b = vertices[v + 1];
    const int steps = std::max(1, static_cast<int>(std::round((b - a).norm() / step_mm)));
    for (int k = 1; k <= steps; ++k) out.points.push_back(a + (b - a) * (double(k) / steps));
    if (v + 2 < vertices.size()) out.corners.push_back(out.points.size() - 1);
  }
  return out;
}

PathWithCorners CurveWithTurns(double curvature_per_mm, double step_mm, double length_mm,
                               const std::vector<double>& turn_at_mm,
                               const std::vector<double>& turns_rad) {
  PathWithCorners out;
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  double heading = 0.0;
  out.points.push_back(p);
  const int steps = static_cast<int>(std::round(length_mm / step_mm));
  std::size_t next_turn = 0;
  for (int k = 1; k <= steps; ++k) {
    const double s = k * step_mm;
    p += step_mm * Eigen::Vector3d(std::cos(heading), std::sin(heading), 0.0);
    out.points.push_back(p);
    heading += curvature_per_mm * step_mm;
    if (next_turn < turn_at_mm.size() && s >= turn_at_mm[next_turn] - 1e-9) {
      heading += turns_rad[next_turn++];
      out.corners.push_back(out.points.size() - 1);
    }
  }
  return out;
}

PathWithCorners RoundedRectangle(double width_mm, double height_mm, double radius_mm,
                                 double step_mm) {
  // Corners' arc centres, counter-clockwise from the bottom right.
  const double w = width_mm / 2 - radius_mm, h = height_mm / 2 - radius_mm;
  const Eigen::Vector3d centres[4] = {{w, -h, 0}, {w, h, 0}, {-w, h, 0}, {-w, -h, 0}};
  PathWithCorners out;
  for (int c = 0; c < 4; ++c) {
    const double a0 = -M_PI / 2 + c * M_PI / 2;
    const Eigen::Vector3d arc_start =
        centres[c] + radius_mm * Eigen::Vector3d(std::cos(a0), std::sin(a0), 0);
    // Straight edge from the previous arc's end (or the start) to this arc.
    const Eigen::Vector3d from = out.points.empty() ? Eigen::Vector3d(-w, -height_mm / 2, 0)
                                                    : out.points.back();
    const int line_steps = std::max(1, int(std::round((arc_start - from).norm() / step_mm)));
    if (out.points.empty()) out.points.push_back(from);
    for (int k = 1; k <= line_steps; ++k) {
      out.points.push_back(from + (arc_start - from) * (double(k) / line_steps));
    }
    const int arc_steps = std::max(1, int(std::round(radius_mm * M_PI / 2 / step_mm)));
    for (int k = 1; k <= arc_steps; ++k) {
      const double a = a0 + (M_PI / 2) * k / arc_steps;
      out.points.push_back(centres[c] + radius_mm * Eigen::Vector3d(std::cos(a), std::sin(a), 0));
    }
  }
  return out;
}

PathWithCorners Helix(double radius_mm, double pitch_mm, double step_rad, int points) {
  PathWithCorners out;
  for (int k = 0; k < points; ++k) {
    const double t = k * step_rad;
    out.points.emplace_back(radius_mm * std::cos(t), radius_mm * std::sin(t),
                            pitch_mm * t / (2 * M_PI));
  }
  return out;
}

void AddNoise(double sigma_mm, std::uint64_t seed, std::vector<Eigen::Vector3d>* points) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma_mm);
  for (std::size_t i = 1; i + 1 < points->size(); ++i) {
    for (int d = 0; d < 3; ++d) (*points)[i][d] += noise(rng);
  }
}

}  // namespace tpfit::testing
