#include "solvers/occ/occ_multiline.h"

#include <glog/logging.h>

#include <AppDef_MultiPointConstraint.hxx>
#include <TColgp_Array1OfPnt.hxx>
#include <TColgp_Array1OfVec.hxx>
#include <gp_Pnt.hxx>
#include <gp_Vec.hxx>

namespace tpfit {
namespace {

constexpr double kMinTangentNorm = 1e-12;  // shorter tangents carry no direction

AppParCurves_Constraint EndConstraint(bool fixed, const std::optional<Eigen::Vector3d>& tangent,
                                      const char* end_name, std::string* note) {
  const bool has_tangent = tangent.has_value() && tangent->norm() > kMinTangentNorm;
  if (tangent.has_value() && !has_tangent) {
    *note += std::string(*note == "" ? "" : "; ") + end_name + " tangent is zero: ignored";
  }
  if (!fixed) {
    if (has_tangent) {
      *note += std::string(*note == "" ? "" : "; ") + end_name +
               " tangent ignored: OCC imposes tangents only at a fixed end";
    }
    return AppParCurves_NoConstraint;
  }
  return has_tangent ? AppParCurves_TangencyPoint : AppParCurves_PassPoint;
}

gp_Pnt ToPnt(const Eigen::Vector3d& p) { return gp_Pnt(p.x(), p.y(), p.z()); }

AppDef_MultiPointConstraint PointOnly(const Eigen::Vector3d& p) {
  AppDef_MultiPointConstraint m(1, 0);
  m.SetPoint(1, ToPnt(p));
  return m;
}

AppDef_MultiPointConstraint PointWithTangent(const Eigen::Vector3d& p,
                                             const Eigen::Vector3d& tangent) {
  TColgp_Array1OfPnt pts(1, 1);
  pts(1) = ToPnt(p);
  const Eigen::Vector3d t = tangent.normalized();
  TColgp_Array1OfVec tangents(1, 1);
  tangents(1) = gp_Vec(t.x(), t.y(), t.z());
  return AppDef_MultiPointConstraint(pts, tangents);
}

}  // namespace

OccEndConstraints OccEndConstraintsFor(const FitRequest& request) {
  OccEndConstraints ends;
  ends.first = EndConstraint(request.fix_start_point, request.start_tangent, "start", &ends.note);
  ends.last = EndConstraint(request.fix_end_point, request.end_tangent, "end", &ends.note);
  return ends;
}

AppDef_MultiLine BuildOccMultiLine(const FitRequest& request, const OccEndConstraints& ends) {
  const int n = static_cast<int>(request.points.size());
  CHECK_GE(n, 2);
  AppDef_MultiLine line(n);
  for (int i = 0; i < n; ++i) line.SetValue(i + 1, PointOnly(request.points[i]));
  if (ends.first == AppParCurves_TangencyPoint) {
    line.SetValue(1, PointWithTangent(request.points.front(), *request.start_tangent));
  }
  if (ends.last == AppParCurves_TangencyPoint) {
    line.SetValue(n, PointWithTangent(request.points.back(), *request.end_tangent));
  }
  return line;
}

}  // namespace tpfit
