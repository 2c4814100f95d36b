#pragma once
// Whole-curve operations that keep the shape: splitting, reversal and
// affine reparametrisation.

#include <utility>

#include "geometry/bspline_curve.h"

namespace tpfit {

// Splits the curve at u (strictly inside the parameter range; CHECKed) into
// two clamped curves on [start, u] and [u, end] that reproduce the original
// there and share the point C(u). u is raised to multiplicity degree by knot
// insertion; the control point at the joint belongs to both halves.
std::pair<BSplineCurve, BSplineCurve> SplitCurve(const BSplineCurve& curve, double u);

// The curve run backwards on the same range [a, b]: R(u) = C(a + b - u).
// Knots are mirrored (U'_i = a + b - U_{m-i}), control points reversed.
BSplineCurve ReverseCurve(const BSplineCurve& curve);

// The same curve on [new_start, new_end] (new_start < new_end; CHECKed):
// knots mapped affinely, control points unchanged, so
// R(new_start + (u - a) (new_end - new_start) / (b - a)) = C(u) and
// derivatives scale by ((b - a) / (new_end - new_start))^k.
BSplineCurve ReparametrizeCurve(const BSplineCurve& curve, double new_start, double new_end);

// ReparametrizeCurve(curve, 0, 1).
BSplineCurve ReparametrizeToUnitInterval(const BSplineCurve& curve);

}  // namespace tpfit
