#pragma once
// Gauss-Legendre quadrature rules on [-1, 1]. An n-point rule integrates
// polynomials of degree <= 2n-1 exactly. Used for arc length here and for
// per-span integrals (energies, residual sampling) elsewhere.

#include <vector>

namespace tpfit {

constexpr int kMaxGaussLegendrePoints = 64;

struct GaussLegendreRule {
  std::vector<double> nodes;    // ascending, in (-1, 1)
  std::vector<double> weights;  // positive, summing to 2
};

// The n-point rule, 1 <= n <= kMaxGaussLegendrePoints (CHECKed). Nodes are
// the roots of the Legendre polynomial P_n, found by Newton's method from
// Chebyshev-like initial guesses to machine precision; computed once and
// cached (thread-safe).
const GaussLegendreRule& GaussLegendre(int n);

// The n-point rule mapped to [0, 1]: nodes (1 + x) / 2, weights w / 2
// (summing to 1). The per-span integrals use it: the energies
// (problems/span_energy_residual.h) and the blend's fairing term.
const GaussLegendreRule& GaussLegendreUnit(int n);

// Integral of f over [a, b] with the n-point rule mapped affinely.
template <typename F>
double IntegrateGaussLegendre(const F& f, double a, double b, int n) {
  const GaussLegendreRule& rule = GaussLegendre(n);
  const double half = 0.5 * (b - a);
  const double mid = 0.5 * (a + b);
  double sum = 0.0;
  for (int i = 0; i < n; ++i) sum += rule.weights[i] * f(mid + half * rule.nodes[i]);
  return half * sum;
}

}  // namespace tpfit
