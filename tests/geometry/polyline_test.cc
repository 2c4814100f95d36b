#include "geometry/polyline.h"

#include <gtest/gtest.h>

#include <cmath>

namespace tpfit {
namespace {

TEST(Polyline, ChordLengthParametersAreProportionalToArcLength) {
  const Polyline p = {{0, 0, 0}, {1, 0, 0}, {1, 3, 0}};
  const std::vector<double> t = ChordLengthParameters(p);
  ASSERT_EQ(t.size(), 3u);
  EXPECT_DOUBLE_EQ(t[0], 0.0);
  EXPECT_DOUBLE_EQ(t[1], 0.25);
  EXPECT_DOUBLE_EQ(t[2], 1.0);
  const std::vector<double> c = CentripetalParameters(p);
  EXPECT_NEAR(c[1], 1.0 / (1.0 + std::sqrt(3.0)), 1e-15);
}

TEST(Polyline, DegenerateParametersAreUniform) {
  const Polyline p(4, Eigen::Vector3d(1, 2, 3));
  const std::vector<double> t = ChordLengthParameters(p);
  EXPECT_DOUBLE_EQ(t[1], 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(t[3], 1.0);
}

TEST(Polyline, ReducePointsMergesClustersAndKeepsEnds) {
  const Polyline p = {{0, 0, 0}, {0.0001, 0, 0}, {1, 0, 0}, {1.00001, 0, 0},
                      {2, 0, 0}, {2.00001, 0, 0}};
  const std::vector<std::size_t> kept = ReducePoints(p, 0.001);
  EXPECT_EQ(kept, (std::vector<std::size_t>{0, 2, 5}));
}

TEST(Polyline, SimplifyCollapsesCollinearRunsAndKeepsCorners) {
  Polyline p;
  for (int i = 0; i <= 10; ++i) p.push_back({double(i), 0, 0});
  for (int i = 1; i <= 10; ++i) p.push_back({10, double(i), 0});
  const std::vector<std::size_t> kept = SimplifyPolyline(p, 1e-6);
  EXPECT_EQ(kept, (std::vector<std::size_t>{0, 10, 20}));
}

TEST(Polyline, SimplifyKeepsEveryDroppedPointWithinTolerance) {
  Polyline p;
  for (int i = 0; i <= 200; ++i) {
    const double a = i * 0.01;
    p.push_back({std::cos(a) * 10, std::sin(a) * 10, 0.1 * a});
  }
  const double tol = 0.005;
  const std::vector<std::size_t> kept = SimplifyPolyline(p, tol);
  EXPECT_LT(kept.size(), p.size());
  for (std::size_t k = 0; k + 1 < kept.size(); ++k) {
    for (std::size_t i = kept[k]; i <= kept[k + 1]; ++i) {
      EXPECT_LE(PointSegmentDistance(p[i], p[kept[k]], p[kept[k + 1]]), tol + 1e-12);
    }
  }
}

}  // namespace
}  // namespace tpfit
