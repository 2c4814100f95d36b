#include "solvers/blend_g2_defects.h"

#include <glog/logging.h>

#include <algorithm>
#include <cmath>

#include "geometry/frenet.h"

namespace tpfit {

CurveState CurveStateAt(const BSplineCurve& curve, double u) {
  Eigen::Vector3d d[3];
  curve.EvaluateDerivatives(u, 2, d);
  const double speed2 = d[1].squaredNorm();
  CHECK_GT(speed2, 0.0) << "curve not regular at u = " << u;
  CurveState s;
  s.point_mm = d[0];
  s.unit_tangent = d[1] / std::sqrt(speed2);
  s.curvature_per_mm = CurvatureVector<double>(d[1], d[2]);
  return s;
}

double RelativeCurvatureDifference(const Eigen::Vector3d& a_per_mm,
                                   const Eigen::Vector3d& b_per_mm,
                                   double curvature_floor_per_mm) {
  const double scale =
      std::max({a_per_mm.norm(), b_per_mm.norm(), curvature_floor_per_mm});
  return (a_per_mm - b_per_mm).norm() / scale;
}

G2Defect MeasureG2Defect(const CurveState& a, const CurveState& b,
                         double curvature_floor_per_mm) {
  G2Defect defect;
  defect.position_gap_mm = (a.point_mm - b.point_mm).norm();
  // atan2 keeps small angles accurate (acos of a dot product loses them).
  defect.tangent_angle_rad = std::atan2(a.unit_tangent.cross(b.unit_tangent).norm(),
                                        a.unit_tangent.dot(b.unit_tangent));
  defect.curvature_relative = RelativeCurvatureDifference(
      a.curvature_per_mm, b.curvature_per_mm, curvature_floor_per_mm);
  return defect;
}

}  // namespace tpfit
