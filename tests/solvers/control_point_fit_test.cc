#include "solvers/control_point_fit.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/gauss_legendre.h"
#include "geometry/point_curve_distance.h"
#include "geometry/test_bspline_curves.h"
#include "geometry/test_curves.h"
#include "solvers/foot_point_parameters.h"
#include "solvers/knot_vector.h"

namespace tpfit {
namespace {

constexpr double kRecoveryTolerance = 1e-9;   // mm, exact-recovery fits
constexpr double kTangentAngleTolerance = 1e-9;  // rad
constexpr double kSolverAgreement = 1e-8;     // mm, same problem, different linear solver

ControlPointFitInput InputFor(const std::vector<Eigen::Vector3d>& points,
                              const std::vector<double>& knots) {
  ControlPointFitInput in;
  in.points = points;
  EXPECT_TRUE(TryChordLengthParameters(points, &in.parameters));
  in.knots = knots;
  return in;
}

// integral |C''|^2 du over the curve, by 3-point Gauss-Legendre per span
// computed here from BSplineCurve (not from the residuals under test).
double BendIntegral(const BSplineCurve& c) {
  const auto breaks = c.Breakpoints();
  double sum = 0.0;
  for (std::size_t s = 0; s + 1 < breaks.size(); ++s) {
    sum += IntegrateGaussLegendre(
        [&c](double u) {
          Eigen::Vector3d d[3];
          c.EvaluateDerivatives(u, 2, d);
          return d[2].squaredNorm();
        },
        breaks[s], breaks[s + 1], 3);
  }
  return sum;
}

double Angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

TEST(FitControlPoints, RecoversAKnownCubicFromDenseSamplesWithItsKnots) {
  const BSplineCurve truth = WavyTestCurve();
  ControlPointFitInput in;
  for (int i = 0; i <= 400; ++i) {
    const double u = i / 400.0;
    in.parameters.push_back(u);
    in.points.push_back(truth.Evaluate(u));
  }
  in.knots = truth.knots;
  ControlPointFitOptions options;
  options.bend_weight = 0.0;
  options.foot_point_rounds = 0;  // the true parameters are given
  const ControlPointFitOutput out = FitControlPoints(options, in);
  ASSERT_TRUE(out.usable) << out.message;
  ASSERT_EQ(out.curve.NumControlPoints(), truth.NumControlPoints());
  for (int j = 0; j < truth.NumControlPoints(); ++j) {
    EXPECT_NEAR((out.curve.control_points[j] - truth.control_points[j]).norm(), 0.0,
                kRecoveryTolerance)
        << j;
  }
  EXPECT_LT(out.max_residual_mm, kRecoveryTolerance);
}

TEST(FitControlPoints, DoubleInteriorKnotsGiveMultiplicityTwoAndFitTheArc) {
  const AnalyticSamples arc = CircleArc(10.0, 1.5, 60);
  ControlPointFitInput in = InputFor(arc.points, UniformCubicKnots(6));
  in.double_interior_knots = true;
  const ControlPointFitOutput out = FitControlPoints(ControlPointFitOptions(), in);
  ASSERT_TRUE(out.usable) << out.message;
  EXPECT_EQ(out.curve.knots, DoubleInteriorKnots(UniformCubicKnots(6)));
  EXPECT_EQ(out.curve.NumControlPoints(), 8);  // 6 + one more per interior knot
  const auto d = DistancesToCurve(out.curve, arc.points);
  EXPECT_LT(*std::max_element(d.begin(), d.end()), 1e-3);
}

TEST(FitControlPoints, ImposedEndTangentsHoldAndEndPointsAreInterpolated) {
  const AnalyticSamples arc = CircleArc(5.0, 2.0, 40);
  ControlPointFitInput in = InputFor(arc.points, UniformCubicKnots(8));
  // The arc's own end tangents turned by about 0.1 rad, so the constraint has
  // work to do.
  const Eigen::Vector3d t0 = Eigen::Vector3d(0.1, 1.0, 0.05).normalized();
  const Eigen::Vector3d t1 = Eigen::Vector3d(-std::sin(2.0) + 0.05, std::cos(2.0) + 0.1, -0.05).normalized();
  in.start_tangent = t0;
  in.end_tangent = t1;
  for (FootPointMode mode : {FootPointMode::kAlternating, FootPointMode::kFreeParameters}) {
    ControlPointFitOptions options;
    options.foot_point_mode = mode;
    const ControlPointFitOutput out = FitControlPoints(options, in);
    ASSERT_TRUE(out.usable) << out.message;
    Eigen::Vector3d d0[2];
    Eigen::Vector3d d1[2];
    out.curve.EvaluateDerivatives(0.0, 1, d0);
    out.curve.EvaluateDerivatives(1.0, 1, d1);
    EXPECT_LT(Angle(d0[1], t0), kTangentAngleTolerance);
    EXPECT_LT(Angle(d1[1], t1), kTangentAngleTolerance);
    EXPECT_EQ(d0[0], arc.points.front());
    EXPECT_EQ(d1[0], arc.points.back());
  }
}

TEST(FitControlPoints, TangentWithoutFixedEndPointIsRejected) {
  const AnalyticSamples arc = CircleArc(5.0, 1.0, 20);
  ControlPointFitInput in = InputFor(arc.points, UniformCubicKnots(5));
  in.fix_start_point = false;
  in.start_tangent = Eigen::Vector3d::UnitY();
  const ControlPointFitOutput out = FitControlPoints(ControlPointFitOptions(), in);
  EXPECT_FALSE(out.usable);
  EXPECT_NE(out.message.find("start tangent"), std::string::npos) << out.message;
}

TEST(FitControlPoints, RaisingBendWeightLowersTheBendIntegral) {
  const auto noisy = AddGaussianNoise(CircleArc(8.0, 2.5, 80).points, 0.01, 7);
  const ControlPointFitInput in = InputFor(noisy, UniformCubicKnots(14));
  double previous = std::numeric_limits<double>::infinity();
  for (double w : {1e-9, 1e-6, 1e-4, 1e-2}) {
    ControlPointFitOptions options;
    options.bend_weight = w;
    const ControlPointFitOutput out = FitControlPoints(options, in);
    ASSERT_TRUE(out.usable) << out.message;
    const double bend = BendIntegral(out.curve);
    EXPECT_LT(bend, previous) << "bend_weight " << w;
    previous = bend;
  }
}

TEST(FitControlPoints, FreeParametersAndAlternatingGiveComparableDeviation) {
  const auto noisy = AddGaussianNoise(Helix(4.0, 0.8, 4.0, 120).points, 0.003, 11);
  const ControlPointFitInput in = InputFor(noisy, UniformCubicKnots(10));
  ControlPointFitOptions alternating;
  alternating.foot_point_rounds = 5;
  ControlPointFitOptions free = alternating;
  free.foot_point_mode = FootPointMode::kFreeParameters;
  free.foot_point_rounds = 2;
  const ControlPointFitOutput a = FitControlPoints(alternating, in);
  const ControlPointFitOutput f = FitControlPoints(free, in);
  ASSERT_TRUE(a.usable) << a.message;
  ASSERT_TRUE(f.usable) << f.message;
  const auto da = DistancesToCurve(a.curve, noisy);
  const auto df = DistancesToCurve(f.curve, noisy);
  const double max_a = *std::max_element(da.begin(), da.end());
  const double max_f = *std::max_element(df.begin(), df.end());
  EXPECT_LT(max_f, 1.5 * max_a);
  EXPECT_LT(max_a, 1.5 * max_f);
  // Free parameters minimise the true squared distances, so their sum is not
  // larger than after alternating (up to the alternating scheme's residual
  // parameter error).
  double sum_a = 0.0;
  double sum_f = 0.0;
  for (std::size_t i = 0; i < noisy.size(); ++i) {
    sum_a += da[i] * da[i];
    sum_f += df[i] * df[i];
  }
  EXPECT_LE(sum_f, sum_a * (1.0 + 1e-3));
  // At a free-parameter optimum every interior residual is normal to the curve.
  for (std::size_t i = 1; i + 1 < noisy.size(); ++i) {
    Eigen::Vector3d d[2];
    f.curve.EvaluateDerivatives(f.parameters[i], 1, d);
    EXPECT_LT(std::abs((d[0] - noisy[i]).dot(d[1].normalized())), 1e-6) << i;
  }
}

// Sum of squared true point-to-curve distances (geometry/, not the fit's
// own residuals).
double SquaredDistanceSum(const BSplineCurve& c, const std::vector<Eigen::Vector3d>& points) {
  double sum = 0.0;
  for (double d : DistancesToCurve(c, points)) sum += d * d;
  return sum;
}

TEST(FitControlPoints, TangentDistanceGetsNearTheTrueDistanceOptimumWherePointDistanceCreeps) {
  // Chord-length start parameters of CAM-like points are far from the foot
  // points (a long chord on a flat stretch, many short ones at a tip), and
  // the point-distance refits pay for that parameter error round after
  // round: the tangent-distance ones get close to the joint optimum.
  // Ellipse 20 x 2 mm cut where the sagitta reaches 0.005 mm (as CAM
  // output): long chords on the flanks, short ones at the tips.
  const std::vector<Eigen::Vector3d> points = EllipseCamChords(20.0, 2.0, 0.005).points;
  const ControlPointFitInput in = InputFor(points, UniformCubicKnots(16));
  ControlPointFitOptions free;
  free.foot_point_mode = FootPointMode::kFreeParameters;
  free.foot_point_rounds = 4;
  ControlPointFitOptions alternating;
  alternating.foot_point_rounds = 4;
  ControlPointFitOptions tangent = alternating;
  tangent.foot_point_mode = FootPointMode::kTangentDistance;
  const ControlPointFitOutput f = FitControlPoints(free, in);
  const ControlPointFitOutput a = FitControlPoints(alternating, in);
  const ControlPointFitOutput t = FitControlPoints(tangent, in);
  ASSERT_TRUE(f.usable && a.usable && t.usable) << f.message << a.message << t.message;
  const double sf = SquaredDistanceSum(f.curve, points);
  const double sa = SquaredDistanceSum(a.curve, points);
  const double st = SquaredDistanceSum(t.curve, points);
  const auto max_of = [&points](const BSplineCurve& c) {
    const auto d = DistancesToCurve(c, points);
    return *std::max_element(d.begin(), d.end());
  };
  // Measured (35 points): sums 4.8e-7 (free), 0.023 (alternating), 2.4e-4
  // (tangent); largest distances 0.0004, 0.058 and 0.0069 mm.
  EXPECT_LT(st, 0.05 * sa);
  EXPECT_LT(max_of(t.curve), 0.25 * max_of(a.curve));
  EXPECT_LE(sf, st);  // the joint solve stays the better one, at many times the cost
  // Its reported residuals are the true distances' upper bounds, as ever.
  const auto d = DistancesToCurve(t.curve, points);
  for (std::size_t i = 0; i < points.size(); ++i) EXPECT_LE(d[i], t.residuals_mm[i] + 1e-12);
}

TEST(FitControlPoints, LinearSolversAgreeOnTheSameProblem) {
  const auto noisy = AddGaussianNoise(CircleArc(6.0, 2.0, 30).points, 0.002, 3);
  const ControlPointFitInput in = InputFor(noisy, UniformCubicKnots(8));
  ControlPointFitOptions options;
  options.linear_solver = LinearSolverChoice::kDenseQr;
  const ControlPointFitOutput reference = FitControlPoints(options, in);
  ASSERT_TRUE(reference.usable);
  for (LinearSolverChoice choice :
       {LinearSolverChoice::kDenseNormalCholesky, LinearSolverChoice::kSparseNormalCholesky}) {
    options.linear_solver = choice;
    const ControlPointFitOutput out = FitControlPoints(options, in);
    ASSERT_TRUE(out.usable) << out.message;
    for (int j = 0; j < reference.curve.NumControlPoints(); ++j) {
      EXPECT_NEAR((out.curve.control_points[j] - reference.curve.control_points[j]).norm(), 0.0,
                  kSolverAgreement);
    }
  }
}

// Rounds of one noisy arc with target_residual_mm / min_round_improvement
// set; `reference` runs every round.
struct RoundsCase {
  ControlPointFitInput input;
  ControlPointFitOptions all_rounds;
  ControlPointFitOutput reference;
  RoundsCase() {
    input = InputFor(AddGaussianNoise(CircleArc(6.0, 2.0, 40).points, 0.002, 5),
                     UniformCubicKnots(7));
    all_rounds.foot_point_rounds = 6;
    reference = FitControlPoints(all_rounds, input);
  }
};

TEST(FitControlPoints, RoundsEndOnceEveryResidualIsOnTarget) {
  const RoundsCase c;
  ASSERT_TRUE(c.reference.usable) << c.reference.message;
  ControlPointFitOptions options = c.all_rounds;
  // A target the first fit already meets: one solve, no further round.
  options.target_residual_mm = 10.0 * c.reference.max_residual_mm;
  const ControlPointFitOutput early = FitControlPoints(options, c.input);
  ASSERT_TRUE(early.usable) << early.message;
  EXPECT_LT(early.solver_iterations, c.reference.solver_iterations);
  EXPECT_LE(early.max_residual_mm, options.target_residual_mm);
  // The reported residuals are those of the returned curve at its u_i.
  for (std::size_t i = 0; i < c.input.points.size(); ++i) {
    EXPECT_NEAR((early.curve.Evaluate(early.parameters[i]) - c.input.points[i]).norm(),
                early.residuals_mm[i], 1e-12);
  }
  // An unreachable target changes nothing.
  options.target_residual_mm = 1e-9;
  const ControlPointFitOutput all = FitControlPoints(options, c.input);
  EXPECT_EQ(all.solver_iterations, c.reference.solver_iterations);
  EXPECT_DOUBLE_EQ(all.max_residual_mm, c.reference.max_residual_mm);
}

TEST(FitControlPoints, RoundsEndWhenTheLargestResidualStopsFalling) {
  const RoundsCase c;
  ASSERT_TRUE(c.reference.usable) << c.reference.message;
  ControlPointFitOptions options = c.all_rounds;
  options.min_round_improvement = 0.99;  // any round short of a 100x drop has stalled
  const ControlPointFitOutput stalled = FitControlPoints(options, c.input);
  ASSERT_TRUE(stalled.usable) << stalled.message;
  EXPECT_LT(stalled.solver_iterations, c.reference.solver_iterations);
  // Stopping early cannot beat running every round by much: alternating
  // lowers the cost monotonically, so the full run is at least as good up
  // to the max-versus-sum difference.
  EXPECT_GE(stalled.max_residual_mm, 0.5 * c.reference.max_residual_mm);
}

TEST(ResolveLinearSolver, AutoUsesDenseNormalCholeskyForSmallFixedAndSparseOtherwise) {
  ControlPointFitOptions options;
  EXPECT_EQ(ResolveLinearSolver(options, 10, false), ceres::DENSE_NORMAL_CHOLESKY);
  if (ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::SUITE_SPARSE)) {
    EXPECT_EQ(ResolveLinearSolver(options, 61, false), ceres::SPARSE_NORMAL_CHOLESKY);
    EXPECT_EQ(ResolveLinearSolver(options, 10, true), ceres::SPARSE_NORMAL_CHOLESKY);
  }
  options.linear_solver = LinearSolverChoice::kDenseNormalCholesky;
  EXPECT_EQ(ResolveLinearSolver(options, 100, true), ceres::DENSE_NORMAL_CHOLESKY);
}

TEST(ControlPointFitOptions, DefaultsAreValidAndNegativeWeightsAreNamed) {
  ControlPointFitOptions options;
  std::string why;
  EXPECT_TRUE(options.IsValid(&why)) << why;
  options.bend_weight = -1.0;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("bend_weight"), std::string::npos);
}

}  // namespace
}  // namespace tpfit
