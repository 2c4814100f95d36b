#pragma once
// The documented sampling rule of B-spline evaluation: knot span j of arc
// length L_j gets n_j >= max(samples_per_span, ceil(L_j / max_spacing_mm))
// equal parameter steps, n_j raised until no step is longer than
// max_spacing_mm of arc; the stations are the span ends and the interior
// steps, each span's start shared with the previous span's end. Step
// lengths use a 16-point Gauss-Legendre rule; each span end gets the span's
// adaptive arc length (SpanArcLengths), so totals are exact.

#include <cstddef>
#include <vector>

#include "geometry/bspline_curve.h"

namespace tpfit {

struct SplineStations {
  std::vector<double> u;               // ascending parameters, first = start, last = end
  std::vector<double> s_mm;            // arc length from the curve start
  std::vector<std::size_t> span;       // span of the step that ends at station i (0 for i = 0)
  std::vector<double> span_length_mm;  // arc length of each knot span
};

SplineStations SampleSplineStations(const BSplineCurve& curve, int samples_per_span,
                                    double max_spacing_mm);

}  // namespace tpfit
