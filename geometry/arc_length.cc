#include "geometry/arc_length.h"

#include <glog/logging.h>

#include <algorithm>
#include <cmath>

#include "geometry/gauss_legendre.h"

namespace tpfit {
namespace {

constexpr int kRulePoints = 10;
constexpr int kMaxDepth = 40;
// Relative width of the parameter range by which u0/u1 may stray outside it.
constexpr double kRangeSlack = 1e-9;
constexpr int kMaxRootIterations = 200;
constexpr double kParameterTolerance = 1e-14;  // relative to the span width

double Speed(const BSplineCurve& curve, double u) {
  Eigen::Vector3d d[2];
  curve.EvaluateDerivatives(u, 1, d);
  return d[1].norm();
}

double Adaptive(const BSplineCurve& curve, double a, double b, double whole, double tolerance_mm,
                int depth) {
  const auto speed = [&curve](double u) { return Speed(curve, u); };
  const double m = 0.5 * (a + b);
  const double left = IntegrateGaussLegendre(speed, a, m, kRulePoints);
  const double right = IntegrateGaussLegendre(speed, m, b, kRulePoints);
  if (depth >= kMaxDepth || std::abs(left + right - whole) <= tolerance_mm) return left + right;
  return Adaptive(curve, a, m, left, 0.5 * tolerance_mm, depth + 1) +
         Adaptive(curve, m, b, right, 0.5 * tolerance_mm, depth + 1);
}

// Length over [a, b] inside one span.
double SpanPieceLength(const BSplineCurve& curve, double a, double b, double relative_tolerance) {
  if (!(b > a)) return 0.0;
  const auto speed = [&curve](double u) { return Speed(curve, u); };
  const double whole = IntegrateGaussLegendre(speed, a, b, kRulePoints);
  // A floor of a few ulps keeps tiny tolerances from recursing on round-off.
  const double tolerance_mm = std::max(relative_tolerance, 1e-15) * std::max(whole, 1e-300);
  return Adaptive(curve, a, b, whole, tolerance_mm, 0);
}

double LimitToRange(const BSplineCurve& curve, double u) {
  const double lo = curve.StartParameter(), hi = curve.EndParameter();
  const double slack = kRangeSlack * (hi - lo);
  CHECK(u >= lo - slack && u <= hi + slack)
      << "parameter " << u << " outside [" << lo << ", " << hi << "]";
  return std::clamp(u, lo, hi);
}

}  // namespace

double ArcLength(const BSplineCurve& curve, double u0, double u1, double relative_tolerance) {
  CHECK_GT(relative_tolerance, 0.0);
  if (u0 > u1) return -ArcLength(curve, u1, u0, relative_tolerance);
  u0 = LimitToRange(curve, u0);
  u1 = LimitToRange(curve, u1);
  const std::vector<double> breaks = curve.Breakpoints();
  double total = 0.0;
  for (std::size_t i = 0; i + 1 < breaks.size(); ++i) {
    const double a = std::max(u0, breaks[i]);
    const double b = std::min(u1, breaks[i + 1]);
    total += SpanPieceLength(curve, a, b, relative_tolerance);
  }
  return total;
}

std::vector<double> SpanArcLengths(const BSplineCurve& curve, double relative_tolerance) {
  const std::vector<double> breaks = curve.Breakpoints();
  std::vector<double> lengths;
  for (std::size_t i = 0; i + 1 < breaks.size(); ++i) {
    lengths.push_back(SpanPieceLength(curve, breaks[i], breaks[i + 1], relative_tolerance));
  }
  return lengths;
}

ArcLengthTable::ArcLengthTable(const BSplineCurve& curve) : curve_(curve) {
  breaks_ = curve.Breakpoints();
  cumulative_mm_.push_back(0.0);
  for (double length : SpanArcLengths(curve))
    cumulative_mm_.push_back(cumulative_mm_.back() + length);
}

double ArcLengthTable::ParameterAt(double s_mm) const {
  if (s_mm <= 0.0) return curve_.StartParameter();
  if (s_mm >= cumulative_mm_.back()) return curve_.EndParameter();
  // The span with cumulative[span] <= s < cumulative[span + 1].
  const std::size_t span = static_cast<std::size_t>(
      std::upper_bound(cumulative_mm_.begin(), cumulative_mm_.end(), s_mm) -
      cumulative_mm_.begin() - 1);
  const double span_length = cumulative_mm_[span + 1] - cumulative_mm_[span];
  const double rest = s_mm - cumulative_mm_[span];
  double lo = breaks_[span], hi = breaks_[span + 1];
  const double start = lo;
  const double tolerance = kParameterTolerance * (hi - lo);
  // Initial guess: linear in the span's length.
  double u = lo + (hi - lo) * std::clamp(rest / std::max(span_length, 1e-300), 0.0, 1.0);
  for (int it = 0; it < kMaxRootIterations && hi - lo > tolerance; ++it) {
    const double g = SpanPieceLength(curve_, start, u, 1e-13) - rest;
    if (g == 0) return u;
    if (g > 0)
      hi = u;
    else
      lo = u;
    const double speed = Speed(curve_, u);
    double next = speed > 0 ? u - g / speed : lo - 1.0;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);  // safeguard
    if (std::abs(next - u) <= tolerance) return next;
    u = next;
  }
  return u;
}

double ParameterAtArcLength(const BSplineCurve& curve, double s_mm) {
  return ArcLengthTable(curve).ParameterAt(s_mm);
}

}  // namespace tpfit
