#include "solvers/occ/occ_deviation_estimate.h"

#include <glog/logging.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

namespace tpfit {
namespace {

// Length of the control polygon of knot span `span` (its degree+1 control
// points, span-degree..span), which bounds the arc length of that span.
double LocalPolygonLengthMm(const BSplineCurve& curve, int span) {
  double length = 0.0;
  for (int i = span - curve.degree + 1; i <= span; ++i) {
    length += (curve.control_points[i] - curve.control_points[i - 1]).norm();
  }
  return length;
}

// Samples each non-empty knot span densely enough for the coarse search.
void SampleCurve(const BSplineCurve& curve, const DeviationEstimateOptions& options,
                 std::vector<double>* us, std::vector<Eigen::Vector3d>* samples) {
  std::vector<std::pair<int, int>> spans;  // (span index, sample count)
  long long total = 1;
  for (int span = curve.degree; span < curve.NumControlPoints(); ++span) {
    if (!(curve.knots[span + 1] > curve.knots[span])) continue;
    const double wanted = std::ceil(LocalPolygonLengthMm(curve, span) /
                                    options.max_sample_spacing_mm);
    const int count = static_cast<int>(std::clamp<double>(
        wanted, options.min_samples_per_span, options.max_samples));
    spans.emplace_back(span, count);
    total += count;
  }
  const double shrink = std::min(1.0, static_cast<double>(options.max_samples) / total);
  for (const auto& [span, wanted] : spans) {
    const int count = std::max(1, static_cast<int>(wanted * shrink));
    const double a = curve.knots[span];
    const double b = curve.knots[span + 1];
    for (int i = 0; i < count; ++i) us->push_back(a + (b - a) * i / count);
  }
  us->push_back(curve.EndParameter());
  samples->reserve(us->size());
  for (double u : *us) samples->push_back(curve.Evaluate(u));
}

// Newton on f(u) = (C(u) - p) . C'(u) = 0 from u, clamped to the parameter
// range. Returns the smallest squared distance seen, so a diverging step can
// never make the estimate worse than the starting point.
double RefineFootPoint(const BSplineCurve& curve, const Eigen::Vector3d& p, double u,
                       int steps) {
  const double u0 = curve.StartParameter();
  const double u1 = curve.EndParameter();
  double best_d2 = std::numeric_limits<double>::infinity();
  Eigen::Vector3d d[3];
  for (int step = 0; step <= steps; ++step) {
    curve.EvaluateDerivatives(u, 2, d);
    const Eigen::Vector3d r = d[0] - p;
    best_d2 = std::min(best_d2, r.squaredNorm());
    const double f = r.dot(d[1]);
    const double df = d[1].squaredNorm() + r.dot(d[2]);
    if (step == steps || !(df > 0.0)) break;
    u = std::clamp(u - f / df, u0, u1);
  }
  return best_d2;
}

}  // namespace

bool DeviationEstimateOptions::IsValid(std::string* why) const {
  if (!(max_sample_spacing_mm > 0.0) || min_samples_per_span < 1 || max_samples < 2 ||
      newton_steps < 0) {
    if (why != nullptr) {
      *why = "need max_sample_spacing_mm > 0, min_samples_per_span >= 1, max_samples >= 2, "
             "newton_steps >= 0";
    }
    return false;
  }
  return true;
}

double EstimateMaxDeviationMm(const BSplineCurve& curve,
                              const std::vector<Eigen::Vector3d>& points,
                              const std::vector<double>& parameter_hints,
                              const DeviationEstimateOptions& options) {
  std::string why;
  CHECK(options.IsValid(&why)) << why;
  CHECK(curve.IsValid(&why)) << why;
  CHECK(parameter_hints.empty() || parameter_hints.size() == points.size());
  const double u0 = curve.StartParameter();
  const double u1 = curve.EndParameter();
  std::vector<double> us;
  std::vector<Eigen::Vector3d> samples;
  SampleCurve(curve, options, &us, &samples);
  double worst = 0.0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const Eigen::Vector3d& p = points[k];
    std::size_t best = 0;
    double best_d2 = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const double d2 = (samples[i] - p).squaredNorm();
      if (d2 < best_d2) {
        best_d2 = d2;
        best = i;
      }
    }
    best_d2 = std::min(best_d2, RefineFootPoint(curve, p, us[best], options.newton_steps));
    if (!parameter_hints.empty()) {
      const double hint = std::clamp(parameter_hints[k], u0, u1);
      best_d2 = std::min(best_d2, RefineFootPoint(curve, p, hint, options.newton_steps));
    }
    worst = std::max(worst, std::sqrt(best_d2));
  }
  return worst;
}

}  // namespace tpfit
