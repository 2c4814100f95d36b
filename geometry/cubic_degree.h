#pragma once
// The one degree constant of the project's own splines: every fitted piece,
// blend and energy is a cubic (paper section 3). Code whose degree is fixed
// uses these; code that takes any degree reads BSplineCurve::degree.

namespace tpfit {

constexpr int kCubicDegree = 3;
constexpr int kCubicOrder = kCubicDegree + 1;  // control points per span

}  // namespace tpfit
