#include "evaluation/spline_sampling.h"

#include <glog/logging.h>

#include <algorithm>
#include <cmath>

#include "geometry/arc_length.h"
#include "geometry/gauss_legendre.h"

namespace tpfit {
namespace {

// Gauss-Legendre points for one sampling step: a step lies inside one knot
// span, where |C'| is smooth, so a fixed rule is accurate (and O(1), unlike a
// whole-curve ArcLength call per step).
constexpr int kStepQuadraturePoints = 16;

double StepLength(const BSplineCurve& curve, double ua, double ub) {
  return IntegrateGaussLegendre(
      [&](double u) {
        Eigen::Vector3d d[2];
        curve.EvaluateDerivatives(u, 1, d);
        return d[1].norm();
      },
      ua, ub, kStepQuadraturePoints);
}

}  // namespace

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
    const double u0 = breaks[j], u1 = breaks[j + 1];
    const double s0 = out.s_mm.back();
    int steps = std::max(samples_per_span, static_cast<int>(std::ceil(length / max_spacing_mm)));
    std::vector<double> s_steps;
    // The speed |C'| varies inside a span: refine until no step is longer
    // than max_spacing_mm (a few rounds at most; bounded for safety).
    for (int round = 0; round < 30; ++round) {
      s_steps.assign(steps + 1, s0);
      double longest = 0.0;
      for (int k = 1; k <= steps; ++k) {
        const double ua = u0 + (u1 - u0) * (k - 1) / steps;
        const double ub = k == steps ? u1 : u0 + (u1 - u0) * k / steps;
        const double ds = StepLength(curve, ua, ub);
        s_steps[k] = s_steps[k - 1] + ds;
        longest = std::max(longest, ds);
      }
      if (longest <= max_spacing_mm * (1.0 + 1e-12)) break;
      steps = static_cast<int>(std::ceil(steps * longest / max_spacing_mm)) + 1;
    }
    for (int k = 1; k <= steps; ++k) {
      out.u.push_back(k == steps ? u1 : u0 + (u1 - u0) * k / steps);
      out.s_mm.push_back(k == steps ? s0 + length : s_steps[k]);
      out.span.push_back(j);
    }
  }
  return out;
}

}  // namespace tpfit
