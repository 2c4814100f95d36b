#include "geometry/curve_operations.h"

#include <gtest/gtest.h>

#include <string>

#include "geometry/arc_length.h"
#include "geometry/knot_insertion.h"
#include "geometry/test_bspline_curves.h"

namespace tpfit {
namespace {

constexpr double kSameCurveMm = 1e-12;
constexpr int kProbes = 997;

// Max |a(u) - b(map(u))| over kProbes parameters of a's range.
template <typename Map>
double MaxDeviation(const BSplineCurve& a, const BSplineCurve& b, double u0, double u1,
                    const Map& map) {
  double worst = 0;
  for (int i = 0; i <= kProbes; ++i) {
    const double u = u0 + (u1 - u0) * i / kProbes;
    worst = std::max(worst, (a.Evaluate(u) - b.Evaluate(map(u))).norm());
  }
  return worst;
}
const auto kIdentity = [](double u) { return u; };

TEST(KnotInsertion, LeavesTheCurveUnchanged) {
  const BSplineCurve curve = WavyTestCurve();
  for (double u : {0.05, 0.3, 0.5, 0.77}) {
    for (int times = 1; times <= 3 - KnotMultiplicity(curve.knots, u); ++times) {
      const BSplineCurve refined = InsertKnot(curve, u, times);
      std::string why;
      ASSERT_TRUE(refined.IsValid(&why)) << why;
      EXPECT_EQ(refined.NumControlPoints(), curve.NumControlPoints() + times);
      EXPECT_EQ(KnotMultiplicity(refined.knots, u), KnotMultiplicity(curve.knots, u) + times);
      EXPECT_LT(MaxDeviation(curve, refined, 0, 1, kIdentity), kSameCurveMm) << "u=" << u;
    }
  }
}

TEST(KnotInsertion, AtFullMultiplicityTheCurvePassesThroughAControlPoint) {
  const BSplineCurve curve = WavyTestCurve();
  const double u = 0.52;
  const BSplineCurve refined = InsertKnot(curve, u, 3);
  const Eigen::Vector3d on_curve = curve.Evaluate(u);
  double nearest = 1e9;
  for (const Eigen::Vector3d& p : refined.control_points) {
    nearest = std::min(nearest, (p - on_curve).norm());
  }
  EXPECT_LT(nearest, kSameCurveMm);
}

TEST(KnotInsertion, RejectsInsertionBeyondTheDegreeOrAtTheEnds) {
  const BSplineCurve curve = WavyTestCurve();
  EXPECT_DEATH(InsertKnot(curve, 0.3, 3), "times");  // 0.3 is already a knot
  EXPECT_DEATH(InsertKnot(curve, 0.0, 1), "");
}

TEST(SplitCurve, HalvesReproduceTheOriginalAndJoin) {
  const BSplineCurve curve = WavyTestCurve();
  for (double u : {0.02, 0.3, 0.61, 0.95}) {
    const auto [left, right] = SplitCurve(curve, u);
    std::string why;
    ASSERT_TRUE(left.IsValid(&why)) << why;
    ASSERT_TRUE(right.IsValid(&why)) << why;
    EXPECT_DOUBLE_EQ(left.StartParameter(), 0.0);
    EXPECT_DOUBLE_EQ(left.EndParameter(), u);
    EXPECT_DOUBLE_EQ(right.StartParameter(), u);
    EXPECT_DOUBLE_EQ(right.EndParameter(), 1.0);
    EXPECT_LT(MaxDeviation(left, curve, 0, u, kIdentity), kSameCurveMm);
    EXPECT_LT(MaxDeviation(right, curve, u, 1, kIdentity), kSameCurveMm);
    EXPECT_LT((left.control_points.back() - right.control_points.front()).norm(), kSameCurveMm);
    EXPECT_LT((left.control_points.back() - curve.Evaluate(u)).norm(), kSameCurveMm);
    const double whole = ArcLength(curve, 0, 1);
    EXPECT_NEAR(ArcLength(left, 0, u) + ArcLength(right, u, 1), whole, 1e-10 * whole);
  }
}

TEST(ReverseCurve, EvaluatesTheMirroredParameter) {
  const BSplineCurve curve = ReparametrizeCurve(WavyTestCurve(), 2.0, 5.0);
  const BSplineCurve reversed = ReverseCurve(curve);
  std::string why;
  ASSERT_TRUE(reversed.IsValid(&why)) << why;
  EXPECT_LT(MaxDeviation(reversed, curve, 2, 5, [](double u) { return 7.0 - u; }), kSameCurveMm);
  // Derivatives flip sign, so curvature is kept.
  Eigen::Vector3d d[2], r[2];
  curve.EvaluateDerivatives(2.9, 1, d);
  reversed.EvaluateDerivatives(7.0 - 2.9, 1, r);
  EXPECT_LT((d[1] + r[1]).norm(), 1e-10);
  EXPECT_LT(MaxDeviation(ReverseCurve(reversed), curve, 2, 5, kIdentity), kSameCurveMm);
}

TEST(ReparametrizeCurve, MapsParametersAffinelyAndScalesDerivatives) {
  const BSplineCurve curve = WavyTestCurve();
  const BSplineCurve moved = ReparametrizeCurve(curve, -1.0, 3.0);
  std::string why;
  ASSERT_TRUE(moved.IsValid(&why)) << why;
  EXPECT_LT(MaxDeviation(curve, moved, 0, 1, [](double u) { return -1.0 + 4.0 * u; }),
            kSameCurveMm);
  Eigen::Vector3d d[2], m[2];
  curve.EvaluateDerivatives(0.4, 1, d);
  moved.EvaluateDerivatives(0.6, 1, m);
  EXPECT_LT((d[1] - 4.0 * m[1]).norm(), 1e-10);
  const BSplineCurve unit = ReparametrizeToUnitInterval(moved);
  EXPECT_EQ(unit.StartParameter(), 0.0);
  EXPECT_EQ(unit.EndParameter(), 1.0);
  EXPECT_LT(MaxDeviation(curve, unit, 0, 1, kIdentity), kSameCurveMm);
}

}  // namespace
}  // namespace tpfit
