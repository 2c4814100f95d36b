#pragma once
// Knots as the Fanuc (K) and Sinumerik (PL) dialects print them.
//
// A B-spline does not change when its knots are mapped by u -> s (u - u0)
// with s > 0. The dialects use that freedom to print knots in program
// length units: the knots are shifted to start at 0 and scaled so that the
// parameter range equals the curve's chord length through its breakpoints
// (in program units). Then one knot unit is about one unit of path, the
// parameter speed |dC/ds| is about 1, and the error a rounded knot causes
// on the path is about the knot rounding itself (knot_decimals), whatever
// parameter range the fitter used. Rounding is monotone, so the printed
// knots stay non-decreasing; spans shorter than 10^-knot_decimals would
// collapse into a repeated knot (not expected for fitted tool paths).

#include <vector>

#include "geometry/bspline_curve.h"
#include "io/dialects/gcode_format.h"

namespace tpfit {

// The curve's knots after the shift and scale above, each rounded to
// format.knot_decimals exactly as it is printed. Same size as curve.knots.
std::vector<double> ProgramKnots(const BSplineCurve& curve, const GcodeFormat& format);

}  // namespace tpfit
