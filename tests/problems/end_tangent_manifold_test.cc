#include "problems/end_tangent_manifold.h"

#include <ceres/manifold_test_utils.h>
#include <gtest/gtest.h>

namespace tpfit {
namespace {

constexpr double kManifoldTolerance = 1e-12;

TEST(FixedDirectionManifold, SatisfiesCeresManifoldInvariants) {
  using namespace ceres;  // the invariant macro names its matchers unqualified
  const FixedDirectionManifold manifold(Eigen::Vector3d(1, 2, 2).normalized());
  const Eigen::Vector3d x(1, 0, -1);
  Eigen::VectorXd delta(1);
  delta << 0.37;
  Eigen::Vector3d y;
  manifold.Plus(x.data(), delta.data(), y.data());
  EXPECT_THAT_MANIFOLD_INVARIANTS_HOLD(manifold, x, delta, y, kManifoldTolerance);
}

TEST(FixedDirectionManifold, StepsStayOnTheLine) {
  const Eigen::Vector3d t = Eigen::Vector3d(0.3, -0.4, 1.2).normalized();
  const FixedDirectionManifold manifold(t);
  Eigen::Vector3d x(2, 2, 2);
  const Eigen::Vector3d origin = x;
  for (double delta : {1.5, -0.2, 7.0}) {
    Eigen::Vector3d y;
    manifold.Plus(x.data(), &delta, y.data());
    x = y;
  }
  EXPECT_NEAR((x - origin).cross(t).norm(), 0.0, kManifoldTolerance);
  EXPECT_NEAR((x - origin).dot(t), 8.3, kManifoldTolerance);
}

}  // namespace
}  // namespace tpfit
