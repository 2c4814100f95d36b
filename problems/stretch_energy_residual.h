#pragma once
// Stretch energy of a cubic B-spline, per span:
//   E_stretch = stretch_weight * integral |C'(u)|^2 du,   u in [0, 1] chord-length.
// It penalises length (for a fixed parameter interval it is minimised by a
// straight segment at constant speed, where it equals L^2). Discretised by
// 3-point Gauss-Legendre per span: residual r_g = sqrt(w * gl_weight_g * h) C'(u_g)
// (mm per unit u); Ceres squares it. See problems/span_energy_residual.h.

#include "problems/span_energy_residual.h"

namespace tpfit {

using StretchEnergyResidual = SpanDerivativeEnergyResidual<1>;

inline ceres::CostFunction* CreateStretchEnergyResidual(const std::vector<double>& knots,
                                                        int span, double stretch_weight) {
  return new StretchEnergyResidual(knots, span, stretch_weight);
}

}  // namespace tpfit
