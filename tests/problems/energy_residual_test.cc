#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <memory>

#include "problems/bend_energy_residual.h"
#include "tests/problems/residual_test_support.h"
#include "problems/stretch_energy_residual.h"
#include "problems/torsion_energy_residual.h"

namespace tpfit {
namespace {

constexpr double kEnergyTolerance = 1e-12;
constexpr double kGradientPrecision = 1e-7;

using Factory = ceres::CostFunction* (*)(const std::vector<double>&, int, double);
const Factory kFactories[3] = {&CreateStretchEnergyResidual, &CreateBendEnergyResidual,
                               &CreateTorsionProxyEnergyResidual};

// Sum over the non-empty spans of the squared residuals: the (weighted)
// energy integral.
double Energy(Factory factory, const std::vector<double>& knots,
              const std::vector<Eigen::Vector3d>& cp, double weight) {
  double sum = 0.0;
  for (int s = 3; s < static_cast<int>(cp.size()); ++s) {
    if (!(knots[s + 1] > knots[s])) continue;
    std::unique_ptr<ceres::CostFunction> cost(factory(knots, s, weight));
    const auto r = EvaluateResiduals(
        *cost, {cp[s - 3].data(), cp[s - 2].data(), cp[s - 1].data(), cp[s].data()}, true);
    for (double v : r) sum += v * v;
  }
  return sum;
}

// Control points at the Greville abscissae of a segment: linear precision
// makes C(u) = a + u (b - a) exactly, a constant-speed line.
std::vector<Eigen::Vector3d> LineControlPoints(const std::vector<double>& knots,
                                               const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  std::vector<Eigen::Vector3d> cp;
  for (std::size_t j = 0; j + 4 < knots.size(); ++j) {
    const double xi = (knots[j + 1] + knots[j + 2] + knots[j + 3]) / 3.0;
    cp.push_back(a + xi * (b - a));
  }
  return cp;
}

const std::vector<double> kBezierKnots = {0, 0, 0, 0, 1, 1, 1, 1};
const std::vector<double> kUnevenKnots = {0, 0, 0, 0, 0.1, 0.35, 0.8, 1, 1, 1, 1};

TEST(EnergyResiduals, MatchHandIntegralsOfCubicMonomial) {
  // C(u) = u^3 e_x (Bezier points 0, 0, 0, e_x): C' = 3u^2, C'' = 6u, C''' = 6.
  // integral_0^1 9u^4 = 9/5, 36u^2 = 12, 36 = 36; times weight 2.
  const std::vector<Eigen::Vector3d> cp = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                           Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()};
  EXPECT_NEAR(Energy(kFactories[0], kBezierKnots, cp, 2.0), 2.0 * 9.0 / 5.0, kEnergyTolerance);
  EXPECT_NEAR(Energy(kFactories[1], kBezierKnots, cp, 2.0), 2.0 * 12.0, kEnergyTolerance);
  EXPECT_NEAR(Energy(kFactories[2], kBezierKnots, cp, 2.0), 2.0 * 36.0, kEnergyTolerance);
}

TEST(EnergyResiduals, UniformlyParameterisedLineHasStretchLSquaredAndNoBendOrTorsion) {
  const Eigen::Vector3d a(1, 2, 3);
  const Eigen::Vector3d b(4, -2, 15);  // L = 13
  const auto cp = LineControlPoints(kUnevenKnots, a, b);
  EXPECT_NEAR(Energy(kFactories[0], kUnevenKnots, cp, 1.0), 169.0, 1e-10);
  EXPECT_NEAR(Energy(kFactories[1], kUnevenKnots, cp, 1.0), 0.0, kEnergyTolerance);
  EXPECT_NEAR(Energy(kFactories[2], kUnevenKnots, cp, 1.0), 0.0, kEnergyTolerance);
}

TEST(EnergyResiduals, RepeatedPointsHaveZeroEnergy) {
  const std::vector<Eigen::Vector3d> cp(7, Eigen::Vector3d(5, 5, 5));
  for (Factory f : kFactories) EXPECT_NEAR(Energy(f, kUnevenKnots, cp, 1.0), 0.0, kEnergyTolerance);
}

TEST(EnergyResiduals, RigidMotionLeavesEnergiesUnchanged) {
  std::vector<Eigen::Vector3d> cp;
  for (int j = 0; j < 7; ++j) cp.emplace_back(j, std::cos(j), 0.1 * j * j);
  const Eigen::Matrix3d rotation =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, -1).normalized()).toRotationMatrix();
  std::vector<Eigen::Vector3d> moved;
  for (const auto& p : cp) moved.push_back(rotation * p + Eigen::Vector3d(10, -3, 2));
  for (Factory f : kFactories) {
    const double e = Energy(f, kUnevenKnots, cp, 1.0);
    EXPECT_GT(e, 0.0);
    EXPECT_NEAR(Energy(f, kUnevenKnots, moved, 1.0), e, 1e-9 * e);
  }
}

TEST(EnergyResiduals, ResidualsSameWithAndWithoutJacobiansAndMatchFiniteDifferences) {
  std::vector<Eigen::Vector3d> cp;
  for (int j = 0; j < 7; ++j) cp.emplace_back(j, std::sin(j), -0.3 * j);
  for (Factory f : kFactories) {
    for (int s : {3, 4, 5, 6}) {  // first span .. last span of the range
      std::unique_ptr<ceres::CostFunction> cost(f(kUnevenKnots, s, 0.8));
      const std::vector<const double*> blocks = {cp[s - 3].data(), cp[s - 2].data(),
                                                 cp[s - 1].data(), cp[s].data()};
      EXPECT_EQ(EvaluateResiduals(*cost, blocks, true), EvaluateResiduals(*cost, blocks, false));
      EXPECT_TRUE(JacobiansMatchFiniteDifferences(*cost, blocks, kGradientPrecision));
    }
  }
}

}  // namespace
}  // namespace tpfit
