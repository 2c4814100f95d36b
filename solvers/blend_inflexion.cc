#include "solvers/blend_inflexion.h"

#include <glog/logging.h>

#include "geometry/frenet.h"

namespace tpfit {
namespace {

constexpr int kBisectionSteps = 40;

Eigen::Vector3d CurvatureVectorAt(const BSplineCurve& curve, double u) {
  Eigen::Vector3d d[3];
  curve.EvaluateDerivatives(u, 2, d);
  return CurvatureVector<double>(d[1], d[2]);
}

}  // namespace

std::vector<double> CurvatureSignChanges(const BSplineCurve& curve, double u0, double u1,
                                         int samples, double curvature_floor_per_mm) {
  CHECK_LT(u0, u1);
  CHECK_GE(samples, 2);
  std::vector<double> u(samples);
  std::vector<Eigen::Vector3d> k(samples);
  int largest = 0;
  for (int i = 0; i < samples; ++i) {
    u[i] = u0 + (u1 - u0) * i / (samples - 1);
    k[i] = CurvatureVectorAt(curve, u[i]);
    if (k[i].norm() > k[largest].norm()) largest = i;
  }
  std::vector<double> changes;
  if (k[largest].norm() < curvature_floor_per_mm) return changes;
  const Eigen::Vector3d normal = k[largest].normalized();
  for (int i = 0; i + 1 < samples; ++i) {
    const double ca = k[i].dot(normal);
    const double cb = k[i + 1].dot(normal);
    if (!(ca * cb < 0.0)) continue;
    double lo = u[i], hi = u[i + 1];
    const bool lo_positive = ca > 0.0;
    for (int step = 0; step < kBisectionSteps; ++step) {
      const double mid = 0.5 * (lo + hi);
      const bool mid_positive = CurvatureVectorAt(curve, mid).dot(normal) > 0.0;
      (mid_positive == lo_positive ? lo : hi) = mid;
    }
    changes.push_back(0.5 * (lo + hi));
  }
  return changes;
}

}  // namespace tpfit
