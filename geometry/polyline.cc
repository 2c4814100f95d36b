#include "geometry/polyline.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace tpfit {

std::vector<double> CumulativeChordLength(const Polyline& points) {
  std::vector<double> s(points.size(), 0.0);
  for (std::size_t i = 1; i < points.size(); ++i) {
    s[i] = s[i - 1] + (points[i] - points[i - 1]).norm();
  }
  return s;
}

std::vector<double> PowerParameters(const Polyline& points, double alpha) {
  const std::size_t n = points.size();
  std::vector<double> t(n, 0.0);
  if (n < 2) return t;
  for (std::size_t i = 1; i < n; ++i) {
    t[i] = t[i - 1] + std::pow((points[i] - points[i - 1]).norm(), alpha);
  }
  const double total = t.back();
  for (std::size_t i = 0; i < n; ++i) {
    t[i] = total > 0.0 ? t[i] / total : static_cast<double>(i) / (n - 1);
  }
  t.back() = 1.0;
  return t;
}

std::vector<double> ChordLengthParameters(const Polyline& points) {
  return PowerParameters(points, 1.0);
}

std::vector<double> CentripetalParameters(const Polyline& points) {
  return PowerParameters(points, 0.5);
}

std::vector<std::size_t> ReducePoints(const Polyline& points, double merge_distance_mm) {
  std::vector<std::size_t> kept;
  if (points.empty()) return kept;
  kept.push_back(0);
  for (std::size_t i = 1; i + 1 < points.size(); ++i) {
    if ((points[i] - points[kept.back()]).norm() >= merge_distance_mm) kept.push_back(i);
  }
  if (points.size() > 1) {
    const std::size_t last = points.size() - 1;
    if (kept.size() > 1 && (points[last] - points[kept.back()]).norm() < merge_distance_mm) {
      kept.pop_back();  // the end point wins over an interior point next to it
    }
    kept.push_back(last);
  }
  return kept;
}

double PointSegmentDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                            const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 == 0.0) return (p - a).norm();
  const double t = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

std::vector<std::size_t> SimplifyPolyline(const Polyline& points, double tolerance_mm) {
  const std::size_t n = points.size();
  if (n <= 2) {
    std::vector<std::size_t> all(n);
    for (std::size_t i = 0; i < n; ++i) all[i] = i;
    return all;
  }
  std::vector<bool> keep(n, false);
  keep[0] = keep[n - 1] = true;
  // Explicit stack instead of recursion: raster runs have 10^5 points.
  std::vector<std::pair<std::size_t, std::size_t>> stack = {{0, n - 1}};
  while (!stack.empty()) {
    const auto [lo, hi] = stack.back();
    stack.pop_back();
    double worst = -1.0;
    std::size_t worst_index = lo;
    for (std::size_t i = lo + 1; i < hi; ++i) {
      const double d = PointSegmentDistance(points[i], points[lo], points[hi]);
      if (d > worst) {
        worst = d;
        worst_index = i;
      }
    }
    if (worst > tolerance_mm) {
      keep[worst_index] = true;
      stack.push_back({lo, worst_index});
      stack.push_back({worst_index, hi});
    }
  }
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < n; ++i) {
    if (keep[i]) kept.push_back(i);
  }
  return kept;
}

Polyline Gather(const Polyline& points, const std::vector<std::size_t>& indices) {
  Polyline out;
  out.reserve(indices.size());
  for (std::size_t i : indices) out.push_back(points[i]);
  return out;
}

double MedianSegmentLength(const Polyline& points) {
  if (points.size() < 2) return 0.0;
  std::vector<double> lengths(points.size() - 1);
  for (std::size_t i = 0; i + 1 < points.size(); ++i) lengths[i] = (points[i + 1] - points[i]).norm();
  std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 2, lengths.end());
  return lengths[lengths.size() / 2];
}

}  // namespace tpfit
