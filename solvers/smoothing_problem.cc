#include "solvers/smoothing_problem.h"

#include <cmath>

namespace tpfit {

Eigen::Vector3d Centroid(const SmoothingPoints& points) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) sum += p;
  return points.empty() ? sum : Eigen::Vector3d(sum / static_cast<double>(points.size()));
}

double SpreadAbout(const SmoothingPoints& points, const Eigen::Vector3d& centroid) {
  double s = 0.0;
  for (const Eigen::Vector3d& p : points) s += (p - centroid).squaredNorm();
  return s;
}

double SmoothingObjective(const SmoothingPoints& x, const SmoothingPoints& original,
                          double stretch_weight, double shape_weight) {
  double stretch = 0.0, shape = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (i + 1 < x.size()) stretch += (x[i + 1] - x[i]).squaredNorm();
    shape += (x[i] - original[i]).squaredNorm();
  }
  return stretch_weight * stretch + shape_weight * shape;
}

double RelativeSpreadViolation(const SmoothingPoints& x, const SmoothingPoints& original) {
  const Eigen::Vector3d pm = Centroid(original);
  const double c = SpreadAbout(original, pm);
  if (c <= 0.0) return 0.0;
  return std::abs(SpreadAbout(x, pm) - c) / c;
}

SmoothingResult SmoothPoints(const SmoothingPoints& original, const SmoothingOptions& options) {
  if (!options.enabled) {
    SmoothingResult r;
    r.points = original;
    r.report.usable = true;
    return r;
  }
  switch (options.method) {
    case SmoothingMethod::kPenalty: return SmoothPointsPenalty(original, options);
    case SmoothingMethod::kAugmentedLagrangian:
      return SmoothPointsAugmentedLagrangian(original, options);
    case SmoothingMethod::kExact: return SmoothPointsExact(original, options);
  }
  return SmoothPointsExact(original, options);
}

}  // namespace tpfit
