#pragma once
// Step 1a of the blending (paper section 3.4): inflexions of a trimmed piece
// of a neighbour spline, used as the reference points P_r1 / P_r2.
//
// An inflexion is where the curvature vector k N changes direction through
// zero. On [u0, u1] the curve is sampled at `samples` uniform parameters; the
// reference normal is the sampled k N of largest norm, normalised; an
// inflexion is a sign change of k N . n_ref between neighbouring samples,
// located by bisection on that component. A piece whose largest sampled
// curvature is below curvature_floor_per_mm counts as straight: no
// inflexion. Changes between samples closer than the sampling step are
// missed (a documented resolution limit).

#include <vector>

#include "geometry/bspline_curve.h"

namespace tpfit {

// Inflexion parameters in (u0, u1), ascending. u0 < u1 inside the curve range.
std::vector<double> CurvatureSignChanges(const BSplineCurve& curve, double u0, double u1,
                                         int samples, double curvature_floor_per_mm);

}  // namespace tpfit
