#include "solvers/occ/occ_curve_conversion.h"

#include <gtest/gtest.h>

#include <AppDef_BSplineCompute.hxx>
#include <AppDef_MultiLine.hxx>
#include <Geom_BSplineCurve.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColgp_Array1OfPnt.hxx>
#include <gp_Pnt.hxx>
#include <gp_Vec.hxx>

#include "tests/occ/occ_fit_support.h"

namespace tpfit {
namespace {

constexpr double kSameGeometryMm = 1e-9;  // converted vs OCC value/derivative agreement
constexpr int kParameterSamples = 997;    // parameters compared per curve

Eigen::Vector3d ToEigen(const gp_XYZ& p) { return Eigen::Vector3d(p.X(), p.Y(), p.Z()); }

// A cubic OCC curve with distinct knots of multiplicity 1 and 2 inside, so
// both the flattening and the span search are exercised.
Handle(Geom_BSplineCurve) MakeOccCubic() {
  TColgp_Array1OfPnt poles(1, 8);
  const double xyz[8][3] = {{0, 0, 0},  {2, 3, 1}, {5, 4, -1}, {8, 1, 0},
                            {10, -2, 2}, {13, 0, 3}, {15, 4, 1}, {18, 2, 0}};
  for (int i = 0; i < 8; ++i) poles(i + 1) = gp_Pnt(xyz[i][0], xyz[i][1], xyz[i][2]);
  const double distinct[5] = {-1.0, 0.5, 2.0, 3.0, 4.0};
  const int multiplicity[5] = {4, 1, 2, 1, 4};  // sums to 8 poles + degree 3 + 1
  TColStd_Array1OfReal knots(1, 5);
  TColStd_Array1OfInteger mults(1, 5);
  for (int i = 0; i < 5; ++i) knots(i + 1) = distinct[i], mults(i + 1) = multiplicity[i];
  return new Geom_BSplineCurve(poles, knots, mults, 3);
}

// Value, first and second derivative of `ours` against OCC's D2 at many
// parameters, ends included.
template <typename D2Fn>
void ExpectSameGeometry(const BSplineCurve& ours, double u0, double u1, const D2Fn& occ_d2) {
  for (int i = 0; i < kParameterSamples; ++i) {
    const double u = u0 + (u1 - u0) * i / (kParameterSamples - 1);
    gp_Pnt p;
    gp_Vec d1, d2;
    occ_d2(u, &p, &d1, &d2);
    Eigen::Vector3d d[3];
    ours.EvaluateDerivatives(u, 2, d);
    EXPECT_LT((d[0] - ToEigen(p.XYZ())).norm(), kSameGeometryMm) << "u=" << u;
    EXPECT_LT((d[1] - ToEigen(d1.XYZ())).norm(), kSameGeometryMm) << "u=" << u;
    EXPECT_LT((d[2] - ToEigen(d2.XYZ())).norm(), kSameGeometryMm) << "u=" << u;
  }
}

TEST(OccCurveConversion, FlattenRepeatsEachKnotByItsMultiplicity) {
  Handle(Geom_BSplineCurve) occ = MakeOccCubic();
  const std::vector<double> flat = FlattenOccKnots(occ->Knots(), occ->Multiplicities());
  const std::vector<double> expected = {-1, -1, -1, -1, 0.5, 2, 2, 3, 4, 4, 4, 4};
  EXPECT_EQ(flat, expected);
}

TEST(OccCurveConversion, GeomCurveEvaluatesLikeOccD0D1D2) {
  Handle(Geom_BSplineCurve) occ = MakeOccCubic();
  BSplineCurve ours;
  std::string why;
  ASSERT_TRUE(TryConvertOccCurve(occ, &ours, &why)) << why;
  EXPECT_EQ(ours.degree, 3);
  EXPECT_EQ(ours.NumControlPoints(), 8);
  EXPECT_DOUBLE_EQ(ours.StartParameter(), occ->FirstParameter());
  EXPECT_DOUBLE_EQ(ours.EndParameter(), occ->LastParameter());
  ExpectSameGeometry(ours, occ->FirstParameter(), occ->LastParameter(),
                     [&occ](double u, gp_Pnt* p, gp_Vec* d1, gp_Vec* d2) {
                       occ->D2(u, *p, *d1, *d2);
                     });
}

TEST(OccCurveConversion, MultiBSpCurveFromBSplineComputeEvaluatesLikeOcc) {
  const std::vector<Eigen::Vector3d> pts = occ_test::SampleCurve(occ_test::ReferenceCubic(), 50);
  AppDef_MultiLine line(ToOccPoints(pts));
  AppDef_BSplineCompute bsc(3, 3, 1e-3, 1e-6, 5, Standard_True, Approx_ChordLength,
                            Standard_False);
  bsc.SetContinuity(2);
  bsc.Perform(line);
  const AppParCurves_MultiBSpCurve& mc = bsc.Value();
  BSplineCurve ours;
  std::string why;
  ASSERT_TRUE(TryConvertMultiBSpCurve(mc, 1, &ours, &why)) << why;
  ASSERT_GT(ours.Breakpoints().size(), 2u) << "want a multi-span result for this test";
  ExpectSameGeometry(ours, ours.StartParameter(), ours.EndParameter(),
                     [&mc](double u, gp_Pnt* p, gp_Vec* d1, gp_Vec* d2) {
                       mc.D2(1, u, *p, *d1, *d2);
                     });
}

TEST(OccCurveConversion, RationalCurveIsRejectedWithAMessage) {
  Handle(Geom_BSplineCurve) occ = MakeOccCubic();
  occ->SetWeight(3, 2.5);
  ASSERT_TRUE(occ->IsRational());
  BSplineCurve ours;
  std::string why;
  EXPECT_FALSE(TryConvertOccCurve(occ, &ours, &why));
  EXPECT_NE(why.find("rational"), std::string::npos) << why;
}

TEST(OccCurveConversion, NullHandleIsRejected) {
  BSplineCurve ours;
  std::string why;
  EXPECT_FALSE(TryConvertOccCurve(Handle(Geom_BSplineCurve)(), &ours, &why));
  EXPECT_FALSE(why.empty());
}

TEST(OccCurveConversion, PointsKeepOrderAndOneBasedIndexing) {
  const std::vector<Eigen::Vector3d> pts = {{1, 2, 3}, {4, 5, 6}, {7, 8, 9}};
  const TColgp_Array1OfPnt occ = ToOccPoints(pts);
  ASSERT_EQ(occ.Lower(), 1);
  ASSERT_EQ(occ.Upper(), 3);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(ToEigen(occ(i + 1).XYZ()), pts[i]);
}

}  // namespace
}  // namespace tpfit
