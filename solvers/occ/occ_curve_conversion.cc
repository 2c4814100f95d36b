#include "solvers/occ/occ_curve_conversion.h"

#include <glog/logging.h>

#include <TColgp_Array1OfPnt.hxx>
#include <gp_Pnt.hxx>

namespace tpfit {
namespace {

bool Fail(const std::string& what, std::string* why) {
  if (why != nullptr) *why = what;
  return false;
}

Eigen::Vector3d FromOcc(const gp_Pnt& p) { return Eigen::Vector3d(p.X(), p.Y(), p.Z()); }

// Assembles and validates the project's curve from OCC's pieces.
bool Assemble(int degree, const TColgp_Array1OfPnt& poles, const TColStd_Array1OfReal& knots,
              const TColStd_Array1OfInteger& multiplicities, BSplineCurve* out,
              std::string* why) {
  BSplineCurve curve;
  curve.degree = degree;
  curve.knots = FlattenOccKnots(knots, multiplicities);
  curve.control_points.reserve(poles.Length());
  for (int i = poles.Lower(); i <= poles.Upper(); ++i) {
    curve.control_points.push_back(FromOcc(poles(i)));
  }
  std::string invalid;
  if (!curve.IsValid(&invalid)) return Fail("converted OCC curve invalid: " + invalid, why);
  *out = std::move(curve);
  return true;
}

}  // namespace

std::vector<double> FlattenOccKnots(const TColStd_Array1OfReal& knots,
                                    const TColStd_Array1OfInteger& multiplicities) {
  CHECK_EQ(knots.Length(), multiplicities.Length());
  std::vector<double> flat;
  for (int i = knots.Lower(); i <= knots.Upper(); ++i) {
    const int m = multiplicities(i - knots.Lower() + multiplicities.Lower());
    for (int k = 0; k < m; ++k) flat.push_back(knots(i));
  }
  return flat;
}

bool TryConvertOccCurve(const Handle(Geom_BSplineCurve)& occ, BSplineCurve* out,
                        std::string* why) {
  CHECK(out != nullptr);
  if (occ.IsNull()) return Fail("null OCC curve", why);
  if (occ->IsRational()) return Fail("rational OCC curve (weights != 1) not supported", why);
  if (occ->IsPeriodic()) return Fail("periodic OCC curve not supported", why);
  return Assemble(occ->Degree(), occ->Poles(), occ->Knots(), occ->Multiplicities(), out, why);
}

bool TryConvertMultiBSpCurve(const AppParCurves_MultiBSpCurve& occ, int curve_index,
                             BSplineCurve* out, std::string* why) {
  CHECK(out != nullptr);
  if (occ.NbCurves() < curve_index || curve_index < 1) return Fail("no such curve", why);
  if (occ.Dimension(curve_index) != 3) return Fail("OCC multi-curve is not 3-D", why);
  TColgp_Array1OfPnt poles(1, occ.NbPoles());
  occ.Curve(curve_index, poles);
  return Assemble(occ.Degree(), poles, occ.Knots(), occ.Multiplicities(), out, why);
}

TColgp_Array1OfPnt ToOccPoints(const std::vector<Eigen::Vector3d>& points) {
  CHECK(!points.empty());
  TColgp_Array1OfPnt out(1, static_cast<int>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) {
    out(static_cast<int>(i) + 1) = gp_Pnt(points[i].x(), points[i].y(), points[i].z());
  }
  return out;
}

}  // namespace tpfit
