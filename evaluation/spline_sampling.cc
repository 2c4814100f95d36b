#include "evaluation/spline_sampling.h"

#include <glog/logging.h>

#include <algorithm>
#include <cmath>

#include "geometry/arc_length.h"

namespace tpfit {

SplineStations SampleSplineStations(const BSplineCurve& curve, int samples_per_span,
                                    double max_spacing_mm) {
  CHECK_GE(samples_per_span, 1);
  CHECK_GT(max_spacing_mm, 0.0);
  SplineStations out;
  const std::vector<double> breaks = curve.Breakpoints();
  out.span_length_mm = SpanArcLengths(curve);
  CHECK_EQ(out.span_length_mm.size() + 1, breaks.size());
  out.u.push_back(curve.StartParameter());
  out.s_mm.push_back(0.0);
  out.span.push_back(0);
  for (std::size_t j = 0; j + 1 < breaks.size(); ++j) {
    const double length = out.span_length_mm[j];
    const int steps = std::max(samples_per_span, static_cast<int>(std::ceil(length / max_spacing_mm)));
    const double u0 = breaks[j], u1 = breaks[j + 1];
    const double s0 = out.s_mm.back();
    double previous_u = u0;
    double previous_s = s0;
    for (int k = 1; k <= steps; ++k) {
      const double u = k == steps ? u1 : u0 + (u1 - u0) * k / steps;
      const double s = k == steps ? s0 + length : previous_s + ArcLength(curve, previous_u, u);
      out.u.push_back(u);
      out.s_mm.push_back(s);
      out.span.push_back(j);
      previous_u = u;
      previous_s = s;
    }
  }
  return out;
}

}  // namespace tpfit
