#include "solvers/foot_point_parameters.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>

#include "geometry/point_curve_distance.h"
#include "geometry/test_bspline_curves.h"

namespace tpfit {
namespace {

constexpr double kParameterTolerance = 1e-15;
constexpr double kDistanceTolerance = 1e-9;

TEST(TryChordLengthParameters, NormalisesCumulativeChordLength) {
  const std::vector<Eigen::Vector3d> p = {{0, 0, 0}, {3, 4, 0}, {3, 4, 0}, {3, 4, 5}};
  std::vector<double> u;
  ASSERT_TRUE(TryChordLengthParameters(p, &u));
  ASSERT_EQ(u.size(), 4u);
  EXPECT_NEAR(u[0], 0.0, kParameterTolerance);
  EXPECT_NEAR(u[1], 0.5, kParameterTolerance);
  EXPECT_NEAR(u[2], 0.5, kParameterTolerance);  // repeated point keeps its parameter
  EXPECT_EQ(u[3], 1.0);
}

TEST(TryChordLengthParameters, RejectsCoincidentAndSinglePoints) {
  std::vector<double> u;
  EXPECT_FALSE(TryChordLengthParameters({{1, 2, 3}, {1, 2, 3}, {1, 2, 3}}, &u));
  EXPECT_TRUE(u.empty());
  EXPECT_FALSE(TryChordLengthParameters({{1, 2, 3}}, &u));
}

TEST(ReprojectParameters, ReachesTheIndependentFootPointFromANearbyStart) {
  const BSplineCurve curve = WavyTestCurve();
  std::vector<Eigen::Vector3d> points;
  std::vector<double> u;
  for (int i = 0; i <= 50; ++i) {
    const double t = i / 50.0;
    Eigen::Vector3d d[2];
    curve.EvaluateDerivatives(t, 1, d);
    // Offset 0.05 mm off the curve, perpendicular to the tangent.
    const Eigen::Vector3d normal = d[1].cross(Eigen::Vector3d::UnitZ()).normalized();
    points.push_back(d[0] + 0.05 * normal);
    u.push_back(std::clamp(t + 0.01, 0.0, 1.0));  // perturbed start
  }
  std::vector<double> distances;
  ReprojectParameters(curve, points, NewtonProjectionOptions(), &u, &distances);
  const std::vector<double> exact = DistancesToCurve(curve, points);
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_NEAR(distances[i], exact[i], kDistanceTolerance) << i;
    EXPECT_NEAR((curve.Evaluate(u[i]) - points[i]).norm(), distances[i], 1e-15);
  }
}

TEST(ReprojectParameters, NeverIncreasesTheDistance) {
  const BSplineCurve curve = WavyTestCurve();
  std::vector<Eigen::Vector3d> points = {{30, 30, 30}, {-5, 0, 0}, {8, 8, -8}, {9, 0, 0}};
  std::vector<double> u = {0.0, 0.5, 0.3, 0.99};
  std::vector<double> before;
  for (std::size_t i = 0; i < points.size(); ++i) {
    before.push_back((curve.Evaluate(u[i]) - points[i]).norm());
  }
  std::vector<double> after;
  ReprojectParameters(curve, points, NewtonProjectionOptions(), &u, &after);
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_LE(after[i], before[i] + 1e-15);
    EXPECT_GE(u[i], 0.0);
    EXPECT_LE(u[i], 1.0);
  }
}

}  // namespace
}  // namespace tpfit
