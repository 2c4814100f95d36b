#include "solvers/occ/occ_deviation_estimate.h"

#include <glog/logging.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace tpfit {

bool DeviationEstimateOptions::IsValid(std::string* why) const {
  if (samples_per_span < 1 || min_samples < 2 || newton_steps < 0) {
    if (why != nullptr) *why = "samples_per_span >= 1, min_samples >= 2, newton_steps >= 0";
    return false;
  }
  return true;
}

double EstimateMaxDeviationMm(const BSplineCurve& curve,
                              const std::vector<Eigen::Vector3d>& points,
                              const DeviationEstimateOptions& options) {
  std::string why;
  CHECK(options.IsValid(&why)) << why;
  CHECK(curve.IsValid(&why)) << why;
  const double u0 = curve.StartParameter();
  const double u1 = curve.EndParameter();
  const int spans = static_cast<int>(curve.Breakpoints().size()) - 1;
  const int n = std::max(options.min_samples, spans * options.samples_per_span + 1);
  std::vector<double> us(n);
  std::vector<Eigen::Vector3d> samples(n);
  for (int i = 0; i < n; ++i) {
    us[i] = u0 + (u1 - u0) * i / (n - 1);
    samples[i] = curve.Evaluate(us[i]);
  }
  double worst = 0.0;
  for (const Eigen::Vector3d& p : points) {
    int best = 0;
    double best_d2 = std::numeric_limits<double>::infinity();
    for (int i = 0; i < n; ++i) {
      const double d2 = (samples[i] - p).squaredNorm();
      if (d2 < best_d2) {
        best_d2 = d2;
        best = i;
      }
    }
    // Newton on f(u) = (C(u) - p) . C'(u) = 0; keep the best distance seen so
    // a diverging step can only leave the sampled estimate unchanged.
    double u = us[best];
    Eigen::Vector3d d[3];
    for (int step = 0; step < options.newton_steps; ++step) {
      curve.EvaluateDerivatives(u, 2, d);
      const Eigen::Vector3d r = d[0] - p;
      best_d2 = std::min(best_d2, r.squaredNorm());
      const double f = r.dot(d[1]);
      const double df = d[1].squaredNorm() + r.dot(d[2]);
      if (!(df > 0.0)) break;
      u = std::clamp(u - f / df, u0, u1);
    }
    best_d2 = std::min(best_d2, (curve.Evaluate(u) - p).squaredNorm());
    worst = std::max(worst, std::sqrt(best_d2));
  }
  return worst;
}

}  // namespace tpfit
