#include "solvers/knot_vector.h"

#include <algorithm>
#include <cmath>

#include "geometry/bspline_curve.h"
#include "geometry/cubic_degree.h"
#include "glog/logging.h"

namespace tpfit {
namespace {
// Interior knots closer than this (unit of u) count as repeated.
constexpr double kMinKnotGap = 1e-12;
}  // namespace

std::vector<double> UniformCubicKnots(int num_control_points) {
  CHECK_GE(num_control_points, kCubicDegree + 1);
  return ClampedUniformKnots(num_control_points, kCubicDegree);
}

std::vector<double> AveragingCubicKnots(const std::vector<double>& parameters,
                                        int num_control_points) {
  CHECK_GE(num_control_points, kCubicDegree + 1);
  const int spans = num_control_points - kCubicDegree;
  const int m = static_cast<int>(parameters.size());
  if (m < num_control_points) return UniformCubicKnots(num_control_points);
  // Interior knot j sits at fractional data index j*m/spans, interpolated
  // linearly between the neighbouring parameters (Piegl & Tiller's variant of
  // averaging for least squares).
  const double d = static_cast<double>(m) / spans;
  std::vector<double> knots(kCubicDegree + 1, 0.0);
  for (int j = 1; j < spans; ++j) {
    const int i = static_cast<int>(j * d);
    const double alpha = j * d - i;
    const double value = (1.0 - alpha) * parameters[i - 1] + alpha * parameters[i];
    if (!(value > knots.back() + kMinKnotGap) || !(value < 1.0 - kMinKnotGap)) {
      return UniformCubicKnots(num_control_points);
    }
    knots.push_back(value);
  }
  for (int i = 0; i <= kCubicDegree; ++i) knots.push_back(1.0);
  return knots;
}

std::vector<double> DoubleInteriorKnots(const std::vector<double>& knots) {
  CHECK_GE(knots.size(), 2u * (kCubicDegree + 1));
  const double lo = knots.front();
  const double hi = knots.back();
  std::vector<double> out(kCubicDegree + 1, lo);
  for (std::size_t i = kCubicDegree + 1; i + kCubicDegree + 1 < knots.size(); ++i) {
    if (knots[i] > out.back()) {
      out.push_back(knots[i]);
      out.push_back(knots[i]);
    }
  }
  for (int i = 0; i <= kCubicDegree; ++i) out.push_back(hi);
  return out;
}

std::vector<double> InsertKnotValues(const std::vector<double>& knots,
                                     const std::vector<double>& values) {
  std::vector<double> out = knots;
  for (double v : values) {
    if (!(v > knots.front() + kMinKnotGap) || !(v < knots.back() - kMinKnotGap)) continue;
    const auto it = std::lower_bound(out.begin(), out.end(), v);
    const bool near_next = it != out.end() && *it - v < kMinKnotGap;
    const bool near_prev = it != out.begin() && v - *(it - 1) < kMinKnotGap;
    if (near_next || near_prev) continue;
    out.insert(it, v);
  }
  return out;
}

std::vector<double> EquidistributedCubicKnots(const std::vector<double>& breakpoints,
                                              const std::vector<double>& density,
                                              int num_control_points) {
  CHECK_GE(num_control_points, 4);
  CHECK_GE(breakpoints.size(), 2u);
  CHECK_EQ(density.size() + 1, breakpoints.size());
  std::vector<double> cumulative(breakpoints.size(), 0.0);
  for (std::size_t s = 0; s < density.size(); ++s) {
    CHECK_GE(density[s], 0.0);
    cumulative[s + 1] = cumulative[s] + density[s] * (breakpoints[s + 1] - breakpoints[s]);
  }
  const double total = cumulative.back();
  CHECK_GT(total, 0.0);
  std::vector<double> out(4, 0.0);
  const int interior = num_control_points - 4;
  std::size_t s = 0;
  for (int i = 1; i <= interior; ++i) {
    const double target = total * i / (interior + 1);
    while (s + 1 < density.size() && cumulative[s + 1] < target) ++s;
    const double share = density[s] > 0.0 ? (target - cumulative[s]) / density[s] : 0.0;
    const double u = std::clamp(breakpoints[s] + share, breakpoints[s], breakpoints[s + 1]);
    // Knots closer than the fit can tell apart are merged into the next.
    if (u > out.back() + kMinKnotGap && u < 1.0 - kMinKnotGap) out.push_back(u);
  }
  out.insert(out.end(), 4, 1.0);
  return out;
}

std::vector<double> SpanMidpoints(const std::vector<double>& knots, const std::vector<int>& spans) {
  std::vector<double> out;
  out.reserve(spans.size());
  for (int s : spans) out.push_back(0.5 * (knots[s] + knots[s + 1]));
  return out;
}

}  // namespace tpfit
