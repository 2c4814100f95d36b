#include "solvers/knot_vector.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "geometry/bspline_curve.h"

namespace tpfit {
namespace {

bool IsValidCubicKnotVector(const std::vector<double>& knots) {
  BSplineCurve c;
  c.knots = knots;
  c.control_points.assign(knots.size() - 4, Eigen::Vector3d::Zero());
  return c.IsValid(nullptr) && knots.front() == 0.0 && knots.back() == 1.0;
}

TEST(UniformCubicKnots, IsClampedWithEqualSpans) {
  const auto k = UniformCubicKnots(7);
  ASSERT_EQ(k.size(), 11u);
  EXPECT_TRUE(IsValidCubicKnotVector(k));
  for (int s = 3; s < 7; ++s) EXPECT_NEAR(k[s + 1] - k[s], 0.25, 1e-15);
}

TEST(AveragingCubicKnots, EverySpanHoldsDataWhenParametersAreUneven) {
  // Data crowded near 0: uniform knots would leave spans empty.
  std::vector<double> u;
  for (int i = 0; i <= 40; ++i) u.push_back(std::pow(i / 40.0, 3.0));
  for (int n : {4, 6, 10, 20}) {
    const auto k = AveragingCubicKnots(u, n);
    ASSERT_EQ(static_cast<int>(k.size()), n + 4);
    EXPECT_TRUE(IsValidCubicKnotVector(k));
    for (int s = 3; s < n; ++s) {
      const bool has_data = std::any_of(u.begin(), u.end(), [&](double v) {
        return v >= k[s] && v <= k[s + 1];
      });
      EXPECT_TRUE(has_data) << "n=" << n << " span " << s;
    }
  }
}

TEST(AveragingCubicKnots, FallsBackToUniformWithFewerPointsThanControlPoints) {
  const std::vector<double> u = {0.0, 0.1, 1.0};
  EXPECT_EQ(AveragingCubicKnots(u, 6), UniformCubicKnots(6));
}

TEST(DoubleInteriorKnots, GivesEveryInteriorBreakpointMultiplicityTwo) {
  const std::vector<double> k = {0, 0, 0, 0, 0.2, 0.5, 0.5, 0.7, 1, 1, 1, 1};
  const std::vector<double> expected = {0,   0,   0,   0,   0.2, 0.2, 0.5, 0.5,
                                        0.7, 0.7, 1,   1,   1,   1};
  EXPECT_EQ(DoubleInteriorKnots(k), expected);
  EXPECT_TRUE(IsValidCubicKnotVector(DoubleInteriorKnots(k)));
  EXPECT_EQ(DoubleInteriorKnots(UniformCubicKnots(4)), UniformCubicKnots(4));
}

TEST(InsertKnotValues, KeepsOrderAndSkipsEndsAndExistingKnots) {
  const auto k = UniformCubicKnots(5);  // interior knot 0.5
  const auto out = InsertKnotValues(k, {0.75, 0.5, 0.0, 1.0, 0.25, -3.0});
  const std::vector<double> expected = {0, 0, 0, 0, 0.25, 0.5, 0.75, 1, 1, 1, 1};
  EXPECT_EQ(out, expected);
}

TEST(SpanMidpoints, AreHalfwayBetweenSpanEnds) {
  const std::vector<double> k = {0, 0, 0, 0, 0.2, 1, 1, 1, 1};
  const auto mid = SpanMidpoints(k, {3, 4});
  ASSERT_EQ(mid.size(), 2u);
  EXPECT_DOUBLE_EQ(mid[0], 0.1);
  EXPECT_DOUBLE_EQ(mid[1], 0.6);
}

TEST(EquidistributedCubicKnots, UniformDensityGivesUniformKnots) {
  const std::vector<double> k = EquidistributedCubicKnots({0.0, 0.3, 1.0}, {2.0, 2.0}, 9);
  const std::vector<double> uniform = UniformCubicKnots(9);
  ASSERT_EQ(k.size(), uniform.size());
  for (std::size_t i = 0; i < k.size(); ++i) EXPECT_NEAR(k[i], uniform[i], 1e-12) << i;
}

TEST(EquidistributedCubicKnots, EachPieceHoldsAnEqualShareOfTheDensity) {
  // Density 3 on [0, 0.5], 1 on [0.5, 1]: three quarters of the integral,
  // and so of the pieces, on the first half.
  const std::vector<double> k = EquidistributedCubicKnots({0.0, 0.5, 1.0}, {3.0, 1.0}, 11);
  ASSERT_EQ(k.size(), 15u);  // 7 interior knots, 8 pieces
  for (int i = 0; i < 4; ++i) EXPECT_EQ(k[i], 0.0);
  for (int i = 11; i < 15; ++i) EXPECT_EQ(k[i], 1.0);
  for (int i = 1; i <= 7; ++i) {
    const double share = i / 8.0 * 2.0;  // of the integral 2
    const double expected = share <= 1.5 ? share / 3.0 : 0.5 + (share - 1.5);
    EXPECT_NEAR(k[3 + i], expected, 1e-12) << i;
  }
}

}  // namespace
}  // namespace tpfit
