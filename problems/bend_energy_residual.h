#pragma once
// Bend energy of a cubic B-spline, per span:
//   E_bend = bend_weight * integral |C''(u)|^2 du,   u in [0, 1] chord-length.
// The usual linearised bending energy (it is zero for a straight line at
// constant speed). Discretised by 3-point Gauss-Legendre per span: residual
// r_g = sqrt(w * gl_weight_g * h) C''(u_g) (mm per unit u^2); Ceres squares it.
// See problems/span_energy_residual.h.

#include "problems/span_energy_residual.h"

namespace tpfit {

using BendEnergyResidual = SpanDerivativeEnergyResidual<2>;

inline ceres::CostFunction* CreateBendEnergyResidual(const std::vector<double>& knots, int span,
                                                     double bend_weight) {
  return new BendEnergyResidual(knots, span, bend_weight);
}

}  // namespace tpfit
