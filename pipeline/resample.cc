#include "pipeline/resample.h"

#include <algorithm>
#include <Eigen/Geometry>
#include <cmath>

namespace tpfit {

int ResampleCount(int num_points, const ResampleOptions& options) {
  return std::max(options.min_samples,
                  static_cast<int>(std::lround(num_points * options.samples_per_point)));
}

std::vector<Eigen::Vector3d> ResampleByChordDeviation(const BSplineCurve& curve, int count,
                                                      const ResampleOptions& options) {
  // Stations: a fixed number per span; between stations the density is
  // integrated by the trapezoid rule on arc length (chords of the stations).
  const std::vector<double> breaks = curve.Breakpoints();
  std::vector<double> u;
  for (std::size_t b = 0; b + 1 < breaks.size(); ++b) {
    for (int j = 0; j < options.density_stations_per_span; ++j) {
      u.push_back(breaks[b] + (breaks[b + 1] - breaks[b]) * j / options.density_stations_per_span);
    }
  }
  u.push_back(breaks.back());
  const std::size_t m = u.size();
  std::vector<Eigen::Vector3d> pos(m);
  std::vector<double> curvature(m), s(m, 0.0);
  for (std::size_t i = 0; i < m; ++i) {
    Eigen::Vector3d d[3];
    curve.EvaluateDerivatives(u[i], 2, d);
    pos[i] = d[0];
    const double speed = d[1].norm();
    curvature[i] = speed > 0.0 ? d[1].cross(d[2]).norm() / (speed * speed * speed) : 0.0;
    if (i > 0) s[i] = s[i - 1] + (pos[i] - pos[i - 1]).norm();
  }
  const double length = s.back();
  std::vector<Eigen::Vector3d> out;
  out.push_back(pos.front());
  if (count > 2 && length > 0.0) {
    const double k0 = options.flat_curvature_factor / length;
    std::vector<double> measure(m, 0.0);
    for (std::size_t i = 1; i < m; ++i) {
      const double w0 = std::cbrt(curvature[i - 1] + k0);
      const double w1 = std::cbrt(curvature[i] + k0);
      measure[i] = measure[i - 1] + 0.5 * (w0 + w1) * (s[i] - s[i - 1]);
    }
    std::size_t j = 1;
    for (int k = 1; k + 1 < count; ++k) {
      const double target = measure.back() * k / (count - 1);
      while (j + 1 < m && measure[j] < target) ++j;
      // Interpolate the parameter linearly inside the station interval.
      const double span = measure[j] - measure[j - 1];
      const double f = span > 0.0 ? (target - measure[j - 1]) / span : 0.0;
      out.push_back(curve.Evaluate(u[j - 1] + f * (u[j] - u[j - 1])));
    }
  }
  out.push_back(pos.back());
  return out;
}

}  // namespace tpfit
