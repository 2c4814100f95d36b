#include "geometry/gauss_legendre.h"

#include <glog/logging.h>

#include <array>
#include <cmath>
#include <vector>

namespace tpfit {
namespace {

constexpr int kMaxNewtonIterations = 100;
constexpr double kRootTolerance = 1e-16;

// Legendre P_n(x) and P_n'(x) by the three-term recurrence.
template <typename Real>
void Legendre(int n, Real x, Real* value, Real* derivative) {
  Real p0 = 1.0, p1 = x;
  if (n == 0) {
    *value = 1.0;
    *derivative = 0.0;
    return;
  }
  for (int k = 2; k <= n; ++k) {
    const Real p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
    p0 = p1;
    p1 = p2;
  }
  *value = p1;
  *derivative = n * (x * p1 - p0) / (x * x - 1.0);
}

// Nodes (ascending) and weights on [-1, 1] in the precision of Real.
template <typename Real>
void ComputeRule(int n, std::vector<Real>* nodes, std::vector<Real>* weights) {
  nodes->resize(n);
  weights->resize(n);
  for (int i = 0; i < n; ++i) {
    // Root i (descending in x), initial guess cos(pi (i + 3/4) / (n + 1/2)).
    Real x = std::cos(M_PI * (i + 0.75) / (n + 0.5));
    Real value = 0.0, derivative = 1.0;
    for (int it = 0; it < kMaxNewtonIterations; ++it) {
      Legendre<Real>(n, x, &value, &derivative);
      const Real step = value / derivative;
      x -= step;
      if (std::abs(step) < kRootTolerance) break;
    }
    Legendre<Real>(n, x, &value, &derivative);
    (*nodes)[n - 1 - i] = x;
    (*weights)[n - 1 - i] = 2.0 / ((1.0 - x * x) * derivative * derivative);
  }
}

GaussLegendreRule ComputeSignedRule(int n) {
  GaussLegendreRule rule;
  ComputeRule<double>(n, &rule.nodes, &rule.weights);
  return rule;
}

// The rule on [0, 1] from one computed in extended precision: the weights
// are rounded once (the 3-point rule's are 5/18, 8/18, 5/18 to the last
// bit), a node is 0.5 + x/2 with x rounded first (both steps exact in double
// near 0.5, so 0.5 -+ sqrt(15)/10 is what the closed form gives).
GaussLegendreRule ComputeUnitRule(int n) {
  std::vector<long double> nodes, weights;
  ComputeRule<long double>(n, &nodes, &weights);
  GaussLegendreRule rule;
  for (int i = 0; i < n; ++i) {
    rule.nodes.push_back(0.5 + 0.5 * static_cast<double>(nodes[i]));
    rule.weights.push_back(static_cast<double>(0.5L * weights[i]));
  }
  return rule;
}

// The rules for 1..kMaxGaussLegendrePoints points, computed once (thread-safe).
template <GaussLegendreRule (*Compute)(int)>
const GaussLegendreRule& CachedRule(int n) {
  CHECK(n >= 1 && n <= kMaxGaussLegendrePoints) << "Gauss-Legendre points: " << n;
  static const std::array<GaussLegendreRule, kMaxGaussLegendrePoints + 1> kRules = [] {
    std::array<GaussLegendreRule, kMaxGaussLegendrePoints + 1> rules;
    for (int k = 1; k <= kMaxGaussLegendrePoints; ++k) rules[k] = Compute(k);
    return rules;
  }();
  return kRules[n];
}

}  // namespace

const GaussLegendreRule& GaussLegendre(int n) { return CachedRule<ComputeSignedRule>(n); }

const GaussLegendreRule& GaussLegendreUnit(int n) { return CachedRule<ComputeUnitRule>(n); }

}  // namespace tpfit
