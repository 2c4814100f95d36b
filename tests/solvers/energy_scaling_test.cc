// The energy weight scalings of solvers/energy_weight_scaling.h: with the
// similarity scaling, points and tolerance scaled by lambda give the same
// fit scaled by lambda; the paper method's length powers do not (bend is
// 1/L^2 too strong, so a weight that matters at one scale vanishes at
// another).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "geometry/point_curve_distance.h"
#include "solvers/ceres_curve_fitter.h"

namespace tpfit {
namespace {

// A noisy arc: 60 points, radius 8 mm, noise 0.02 mm.
std::vector<Eigen::Vector3d> NoisyArc(double scale) {
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, 0.02);
  std::vector<Eigen::Vector3d> p;
  for (int i = 0; i < 60; ++i) {
    const double a = 1.5 * i / 59.0;
    p.emplace_back(8 * std::cos(a) + noise(rng), 8 * std::sin(a) + noise(rng), 0.3 * a);
  }
  for (Eigen::Vector3d& q : p) q *= scale;
  return p;
}

CeresCurveFitterOptions Options(EnergyWeightScaling scaling, double bend) {
  CeresCurveFitterOptions o;
  o.scale_energy_weights = true;
  o.weight_scaling = scaling;
  o.fit.bend_weight = bend;
  o.fit.stretch_weight = 0.01;
  // A fixed knot vector (no refinement decisions that could flip on round-off).
  o.knot_strategy = KnotStrategy::kUniform;
  o.initial_control_points = 12;
  o.max_control_points = 12;
  o.max_rounds = 1;
  return o;
}

BSplineCurve FitAt(double scale, const CeresCurveFitterOptions& o) {
  FitRequest r;
  r.points = NoisyArc(scale);
  r.tolerance_mm = 0.05 * scale;
  const FitResult f = CeresCurveFitter(o).Fit(r);
  // One round at 12 control points may stay above the tolerance: the curve
  // is what is compared.
  EXPECT_EQ(f.curve.NumControlPoints(), 12) << f.message;
  return f.curve;
}

double MaxControlPointGap(const BSplineCurve& a, const BSplineCurve& b, double scale_b) {
  double worst = 0.0;
  for (int i = 0; i < a.NumControlPoints(); ++i) {
    worst = std::max(worst, (a.control_points[i] - b.control_points[i] / scale_b).norm());
  }
  return worst;
}

// Points and tolerance scaled by lambda give the same fit scaled by lambda,
// and the weight matters: without it the fit differs.
void ExpectTheSameFitScaled(EnergyWeightScaling scaling, double bend) {
  const CeresCurveFitterOptions o = Options(scaling, bend);
  const BSplineCurve base = FitAt(1.0, o);
  for (double lambda : {0.1, 10.0}) {
    const BSplineCurve scaled = FitAt(lambda, o);
    EXPECT_LT(MaxControlPointGap(base, scaled, lambda), 1e-6) << "lambda " << lambda;
  }
  const BSplineCurve unfaired = FitAt(1.0, Options(scaling, 0.0));
  EXPECT_GT(MaxControlPointGap(base, unfaired, 1.0), 1e-3);
}

TEST(EnergyWeightScaling, SimilarityScalingGivesTheSameFitScaled) {
  ExpectTheSameFitScaled(EnergyWeightScaling::kSimilarity, 1.0);
}

TEST(EnergyWeightScaling, LengthPowersAreNotScaleInvariant) {
  const CeresCurveFitterOptions o = Options(EnergyWeightScaling::kLengthPowers, 1.0);
  const BSplineCurve base = FitAt(1.0, o);
  const BSplineCurve scaled = FitAt(10.0, o);
  EXPECT_GT(MaxControlPointGap(base, scaled, 10.0), 1e-3);
}

TEST(EnergyWeightScaling, PerPointScalingGivesTheSameFitScaled) {
  ExpectTheSameFitScaled(EnergyWeightScaling::kPerPoint, 1e3);
}

// `periods` periods of a sine (amplitude 1 mm, period 4 mm), 40 points and 10
// uniform knot spans per period: a longer piece is the same shape repeated.
double FairingDeviationOfSine(int periods, EnergyWeightScaling scaling, double bend) {
  std::vector<Eigen::Vector3d> p;
  const int n = 40 * periods;
  for (int i = 0; i <= n; ++i) {
    const double x = 4.0 * periods * i / n;
    p.emplace_back(x, std::sin(x * M_PI / 2.0), 0.0);
  }
  CeresCurveFitterOptions o = Options(scaling, bend);
  o.fit.stretch_weight = 0.0;
  o.initial_control_points = 10 * periods + 3;
  o.max_control_points = o.initial_control_points;
  FitRequest r;
  r.points = p;
  r.tolerance_mm = 0.05;
  const FitResult f = CeresCurveFitter(o).Fit(r);
  EXPECT_EQ(f.curve.NumControlPoints(), o.initial_control_points) << f.message;
  const std::vector<double> d = DistancesToCurve(f.curve, p);
  return *std::max_element(d.begin(), d.end());
}

// The similarity factor is scale free but not length free: against a mean
// data term its local fairing grows with the square of the point count, so
// the same weight flattens a long piece of a repeated shape far more than a
// short one. The per-point factor fairs both alike.
TEST(EnergyWeightScaling, PerPointScalingFairsAShortAndALongPieceAlike) {
  const double short_pp = FairingDeviationOfSine(2, EnergyWeightScaling::kPerPoint, 1e3);
  const double long_pp = FairingDeviationOfSine(8, EnergyWeightScaling::kPerPoint, 1e3);
  EXPECT_GT(short_pp, 1e-3);  // the weight does fair
  EXPECT_NEAR(long_pp / short_pp, 1.0, 0.25);
  const double short_sim = FairingDeviationOfSine(2, EnergyWeightScaling::kSimilarity, 0.1);
  const double long_sim = FairingDeviationOfSine(8, EnergyWeightScaling::kSimilarity, 0.1);
  EXPECT_GT(long_sim / short_sim, 3.0);
}

}  // namespace
}  // namespace tpfit
