#pragma once
// Knot vectors for the cubic control-point fit, all clamped on [0, 1]:
// uniform, averaging of the data parameters, double interior knots (the C1
// pre-fit "B-Spline0"), and the insertions used by adaptive refinement.

#include <vector>

namespace tpfit {

// Clamped uniform cubic knots for `num_control_points` (>= 4).
std::vector<double> UniformCubicKnots(int num_control_points);

// Averaging knots for approximation with `num_control_points` (>= 4) of data
// with ascending parameters in [0, 1] (the interior knots interpolate the
// data parameters at evenly spaced indices, so every span holds data, as in
// de Boor's averaging). With fewer data points than control points, or when
// the parameters would give repeated or unordered interior knots, falls back
// to uniform knots.
std::vector<double> AveragingCubicKnots(const std::vector<double>& parameters,
                                        int num_control_points);

// The same breakpoints with every distinct interior knot of multiplicity
// exactly 2: a cubic on it is C1 (not C2) at the breakpoints.
std::vector<double> DoubleInteriorKnots(const std::vector<double>& knots);

// Inserts each value (strictly inside the range, not already a knot) once;
// the result stays sorted.
std::vector<double> InsertKnotValues(const std::vector<double>& knots,
                                     const std::vector<double>& values);

// Clamped cubic knots for `num_control_points` (>= 4) whose interior knots
// split [0, 1] into pieces of equal integral of a piecewise constant
// `density` (density[s] on [breakpoints[s], breakpoints[s+1]]; breakpoints
// ascending from 0 to 1, density >= 0 with a positive integral). With the
// density |f''''|^(1/4) of a curve this is de Boor's knot placement for
// cubic approximation: the error of a cubic piece of length h goes as
// h^4 |f''''|, so equal shares of the integral equalize it.
std::vector<double> EquidistributedCubicKnots(const std::vector<double>& breakpoints,
                                              const std::vector<double>& density,
                                              int num_control_points);

// Midpoints of the given spans (span index s: [knots[s], knots[s+1]]).
std::vector<double> SpanMidpoints(const std::vector<double>& knots, const std::vector<int>& spans);

}  // namespace tpfit
