#pragma once
// "Torsion" energy of a cubic B-spline, per span. The paper does not define
// it (READING_NOTES.md point 6); the choice made here is the jerk/torsion
// proxy
//   E_torsion = torsion_weight * integral |C'''(u)|^2 du,   u in [0, 1] chord-length,
// i.e. the squared third derivative, NOT the Frenet torsion tau. It needs no
// division by the curvature, so it is smooth where the curve is straight
// (where tau is undefined), and it is quadratic in the control points. For a
// cubic C''' is constant on each span, so it penalises jumps of the second
// derivative across knots. Discretised by 3-point Gauss-Legendre per span
// (exact): residual r_g = sqrt(w * gl_weight_g * h) C'''(u_g) (mm per unit u^3);
// Ceres squares it. See problems/span_energy_residual.h.

#include "problems/span_energy_residual.h"

namespace tpfit {

using TorsionProxyEnergyResidual = SpanDerivativeEnergyResidual<3>;

inline ceres::CostFunction* CreateTorsionProxyEnergyResidual(const std::vector<double>& knots,
                                                             int span, double torsion_weight) {
  return new TorsionProxyEnergyResidual(knots, span, torsion_weight);
}

}  // namespace tpfit
