#pragma once
// Geometric state of a curve at a parameter (position, unit tangent,
// curvature vector k N) and the G2 defect between two such states: what the
// blend tests and BlendResult report at P_t1 and P_t2.

#include <Eigen/Core>

#include "geometry/bspline_curve.h"

namespace tpfit {

struct CurveState {
  Eigen::Vector3d point_mm = Eigen::Vector3d::Zero();
  Eigen::Vector3d unit_tangent = Eigen::Vector3d::UnitX();
  // k N = (C' x C'') x C' / |C'|^4, 1/mm; zero on a straight piece.
  Eigen::Vector3d curvature_per_mm = Eigen::Vector3d::Zero();
};

// CHECKs that |C'(u)| > 0 (a regular point).
CurveState CurveStateAt(const BSplineCurve& curve, double u);

struct G2Defect {
  double position_gap_mm = 0.0;
  double tangent_angle_rad = 0.0;
  // |kN_a - kN_b| / max(|kN_a|, |kN_b|, curvature_floor_per_mm).
  double curvature_relative = 0.0;
};

G2Defect MeasureG2Defect(const CurveState& a, const CurveState& b,
                         double curvature_floor_per_mm);

// Relative curvature-vector difference alone (as in G2Defect).
double RelativeCurvatureDifference(const Eigen::Vector3d& a_per_mm,
                                   const Eigen::Vector3d& b_per_mm,
                                   double curvature_floor_per_mm);

}  // namespace tpfit
