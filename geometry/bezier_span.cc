#include "geometry/bezier_span.h"

#include <glog/logging.h>

#include "geometry/bspline_kernel.h"

namespace tpfit {

double Binomial(int n, int k) {
  CHECK(k >= 0 && k <= n && n <= 2 * kMaxBSplineDegree) << n << " over " << k;
  double out = 1.0;
  for (int i = 1; i <= k; ++i) out = out * (n - k + i) / i;
  return out;
}

std::vector<BezierSpan> ToBezierSpans(const BSplineCurve& curve) {
  const int p = curve.degree;
  const std::vector<double> breaks = curve.Breakpoints();
  std::vector<BezierSpan> spans;
  spans.reserve(breaks.size());
  Eigen::Vector3d derivatives[kMaxBSplineDegree + 1];
  for (std::size_t s = 0; s + 1 < breaks.size(); ++s) {
    BezierSpan span;
    span.u0 = breaks[s];
    span.u1 = breaks[s + 1];
    const double h = span.u1 - span.u0;
    curve.EvaluateDerivatives(span.u0, p, derivatives);
    // differences[k] = Delta^k b_0.
    std::vector<Eigen::Vector3d> differences(p + 1);
    double falling = 1.0;  // p! / (p-k)!
    double power = 1.0;    // h^k
    for (int k = 0; k <= p; ++k) {
      differences[k] = derivatives[k] * (power / falling);
      power *= h;
      falling *= (p - k);
    }
    span.points.assign(p + 1, Eigen::Vector3d::Zero());
    for (int j = 0; j <= p; ++j) {
      for (int k = 0; k <= j; ++k) span.points[j] += Binomial(j, k) * differences[k];
    }
    spans.push_back(std::move(span));
  }
  return spans;
}

}  // namespace tpfit
