#pragma once
// Synthetic tool paths with known corners for the preprocessing tests
// (local generators; each records what it generates in its comment).

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace tpfit::testing {

struct PathWithCorners {
  std::vector<Eigen::Vector3d> points;  // mm
  std::vector<std::size_t> corners;     // indices of the designed corners (interior)
};

// Polygon through `vertices`, each edge sampled every about `step_mm`; the
// interior vertices are the corners.
PathWithCorners SampledPolygon(const std::vector<Eigen::Vector3d>& vertices, double step_mm);

// Planar curve of constant curvature `curvature_per_mm` (heading grows
// linearly with arc length), sampled every `step_mm` over `length_mm`, with
// heading jumps of `turns_rad[k]` at arc length `turn_at_mm[k]`: those
// samples are the corners.
PathWithCorners CurveWithTurns(double curvature_per_mm, double step_mm, double length_mm,
                               const std::vector<double>& turn_at_mm,
                               const std::vector<double>& turns_rad);

// Rounded rectangle (width x height, corner radius), open at its start,
// sampled every about `step_mm`: tangent-continuous, no corners.
PathWithCorners RoundedRectangle(double width_mm, double height_mm, double radius_mm,
                                 double step_mm);

// Helix x = R cos t, y = R sin t, z = pitch t / (2 pi), `points` samples with
// `step_rad` between them (pitch 0: a circle arc). No corners.
PathWithCorners Helix(double radius_mm, double pitch_mm, double step_rad, int points);

// Adds N(0, sigma^2) noise to every coordinate of the interior points
// (std::mt19937_64 seeded with `seed`).
void AddNoise(double sigma_mm, std::uint64_t seed, std::vector<Eigen::Vector3d>* points);

}  // namespace tpfit::testing
