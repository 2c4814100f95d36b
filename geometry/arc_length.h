#pragma once
// Arc length of a B-spline curve and its inverse.

#include <vector>

#include "geometry/bspline_curve.h"

namespace tpfit {

// Length in mm of curve(u) for u in [u0, u1]. Each knot span met is integrated
// on its own (|C'| is smooth inside a span) with an adaptive 10-point
// Gauss-Legendre rule: an interval is halved until the rule on the whole and
// the sum over the halves agree to relative_tolerance of the span's length
// (recursion depth at most 40, so cusps where C' = 0 terminate). u0 > u1 gives
// the negative length. u0 and u1 must lie in the curve's parameter range up to
// 1e-9 of its width (CHECKed); they are then limited to it.
double ArcLength(const BSplineCurve& curve, double u0, double u1,
                 double relative_tolerance = 1e-10);

// Lengths in mm of the knot spans, in order (one per Breakpoints() interval).
std::vector<double> SpanArcLengths(const BSplineCurve& curve, double relative_tolerance = 1e-10);

// The parameter u with ArcLength(curve, start, u) = s_mm. s_mm <= 0 gives the
// start parameter and s_mm >= the total length the end parameter (documented
// saturation, not an error). The span is found from the span lengths, then
// Newton's method on g(u) = ArcLength(span start, u) - rest, g' = |C'(u)|, is
// kept inside a shrinking bracket and falls back to bisection when a step
// leaves it or |C'| vanishes. Result accurate to ~1e-12 of the span width.
double ParameterAtArcLength(const BSplineCurve& curve, double s_mm);

// The span lengths of one curve, computed once, for many ParameterAt calls
// (ParameterAtArcLength recomputes them per call). The curve must outlive
// the table.
class ArcLengthTable {
 public:
  explicit ArcLengthTable(const BSplineCurve& curve);
  double TotalLength() const { return cumulative_mm_.back(); }  // mm
  // As ParameterAtArcLength(curve, s_mm).
  double ParameterAt(double s_mm) const;

 private:
  const BSplineCurve& curve_;
  std::vector<double> breaks_;
  std::vector<double> cumulative_mm_;  // length before each breakpoint
};

}  // namespace tpfit
