// The one quadrature: Gauss-Legendre on [-1, 1] and mapped to [0, 1] (the
// per-span rule of the energies and the blend fairing term).

#include "geometry/gauss_legendre.h"

#include <gtest/gtest.h>

#include <cmath>

namespace tpfit {
namespace {

constexpr double kExact = 1e-14;

TEST(GaussLegendreUnit, ThreePointRuleIsTheClosedFormToTheLastBit) {
  const GaussLegendreRule& r = GaussLegendreUnit(3);
  ASSERT_EQ(r.nodes.size(), 3u);
  EXPECT_EQ(r.nodes[0], 0.5 - std::sqrt(15.0) / 10.0);
  EXPECT_EQ(r.nodes[1], 0.5);
  EXPECT_EQ(r.nodes[2], 0.5 + std::sqrt(15.0) / 10.0);
  EXPECT_EQ(r.weights[0], 5.0 / 18.0);
  EXPECT_EQ(r.weights[1], 8.0 / 18.0);
  EXPECT_EQ(r.weights[2], 5.0 / 18.0);
}

TEST(GaussLegendreUnit, IntegratesPolynomialsUpToDegreeTwoNMinusOneOnTheUnitInterval) {
  for (int n = 1; n <= 8; ++n) {
    const GaussLegendreRule& r = GaussLegendreUnit(n);
    for (int k = 0; k <= 2 * n - 1; ++k) {
      double sum = 0.0;
      for (int i = 0; i < n; ++i) sum += r.weights[i] * std::pow(r.nodes[i], k);
      EXPECT_NEAR(sum, 1.0 / (k + 1), kExact) << "n " << n << ", x^" << k;
    }
  }
}

}  // namespace
}  // namespace tpfit
