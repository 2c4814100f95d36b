#include "geometry/gauss_legendre.h"

#include <glog/logging.h>

#include <array>
#include <cmath>

namespace tpfit {
namespace {

constexpr int kMaxNewtonIterations = 100;
constexpr double kRootTolerance = 1e-16;

// Legendre P_n(x) and P_n'(x) by the three-term recurrence.
void Legendre(int n, double x, double* value, double* derivative) {
  double p0 = 1.0, p1 = x;
  if (n == 0) {
    *value = 1.0;
    *derivative = 0.0;
    return;
  }
  for (int k = 2; k <= n; ++k) {
    const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
    p0 = p1;
    p1 = p2;
  }
  *value = p1;
  *derivative = n * (x * p1 - p0) / (x * x - 1.0);
}

GaussLegendreRule ComputeRule(int n) {
  GaussLegendreRule rule;
  rule.nodes.resize(n);
  rule.weights.resize(n);
  for (int i = 0; i < n; ++i) {
    // Root i (descending in x), initial guess cos(pi (i + 3/4) / (n + 1/2)).
    double x = std::cos(M_PI * (i + 0.75) / (n + 0.5));
    double value = 0.0, derivative = 1.0;
    for (int it = 0; it < kMaxNewtonIterations; ++it) {
      Legendre(n, x, &value, &derivative);
      const double step = value / derivative;
      x -= step;
      if (std::abs(step) < kRootTolerance) break;
    }
    Legendre(n, x, &value, &derivative);
    rule.nodes[n - 1 - i] = x;
    rule.weights[n - 1 - i] = 2.0 / ((1.0 - x * x) * derivative * derivative);
  }
  return rule;
}

}  // namespace

const GaussLegendreRule& GaussLegendre(int n) {
  CHECK(n >= 1 && n <= kMaxGaussLegendrePoints) << "Gauss-Legendre points: " << n;
  static const std::array<GaussLegendreRule, kMaxGaussLegendrePoints + 1> kRules = [] {
    std::array<GaussLegendreRule, kMaxGaussLegendrePoints + 1> rules;
    for (int k = 1; k <= kMaxGaussLegendrePoints; ++k) rules[k] = ComputeRule(k);
    return rules;
  }();
  return kRules[n];
}

}  // namespace tpfit
